#pragma once
// Hand-written imaginations for the tests of what the agent makes of its egocentric model's
// predictions (the predicted floor, the rooms read from it).
#include <algorithm>
#include <vector>

#include "haif/models/ego_imagination.hpp"

namespace haif::test {

// An imagination of some policies whose collision probabilities are `p[policy][t]`.
inline models::Imagination imagined(const std::vector<std::vector<float>>& p) {
  models::Imagination im;
  im.policies = static_cast<int>(p.size());
  for (const auto& row : p) im.steps = std::max(im.steps, static_cast<int>(row.size()));
  im.collision_probability.assign(static_cast<std::size_t>(im.policies * im.steps), 0.0f);
  for (std::size_t k = 0; k < p.size(); ++k) {
    for (std::size_t t = 0; t < p[k].size(); ++t) im.collision_probability[k * static_cast<std::size_t>(im.steps) + t] = p[k][t];
  }
  return im;
}

}  // namespace haif::test
