#pragma once
// What the agent does when no policy is left (REFERENCE.md §6.4): the fallbacks, tried in the
// config's order, the first that acts deciding the step.
#include <functional>
#include <optional>
#include <vector>

#include "haif/active/agent_config.hpp"

namespace haif::active {

class Fallbacks {
 public:
  explicit Fallbacks(std::vector<Fallback> order) : order_(std::move(order)) {}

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
