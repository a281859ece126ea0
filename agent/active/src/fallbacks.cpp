#include "fallbacks.hpp"

#include "haif/core/error.hpp"

namespace haif::active {

Fallbacks::Fallbacks(const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    if (name == "grow_lookahead") {
      order_.push_back(Fallback::GrowLookahead);
    } else if (name == "least_recent_place") {
      order_.push_back(Fallback::LeastRecentPlace);
    } else if (name == "ego_push") {
      order_.push_back(Fallback::EgoPush);
    } else {
      throw ConfigError("agent.fallbacks: unknown fallback \"" + name + "\" (known: grow_lookahead, least_recent_place, ego_push)");
    }
  }
}

}  // namespace haif::active
