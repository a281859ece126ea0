#pragma once
// What the agent does when no policy is left (REFERENCE.md §6.4): the fallbacks, tried in the
// config's order, the first that acts deciding the step.
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace haif::active {

enum class Fallback { GrowLookahead, LeastRecentPlace, EgoPush };

class Fallbacks {
 public:
  // `names` as the config holds them ("grow_lookahead", "least_recent_place", "ego_push");
  // ConfigError names an unknown one.
  explicit Fallbacks(const std::vector<std::string>& names);

  // The first fallback in order for which `attempt` acts, and what it did.
  template <class Decision>
  std::optional<Decision> first(const std::function<std::optional<Decision>(Fallback)>& attempt) const {
    for (const Fallback f : order_) {
      if (std::optional<Decision> d = attempt(f)) return d;
    }
    return std::nullopt;
  }
  const std::vector<Fallback>& order() const { return order_; }

 private:
  std::vector<Fallback> order_;
};

}  // namespace haif::active
