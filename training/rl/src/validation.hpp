#pragma once
// Validation during training: the policy plays one goal episode on each validation maze (seeds
// below the held-out boundary), all mazes stepped together as one batch. Reports goal success,
// return, steps and how much of each maze it saw.
#include <cstdint>

#include <nlohmann/json.hpp>

#include "haif/rl/rl_config.hpp"
#include "policy_net.hpp"

namespace haif::rl {

// Keys: episodes, goal_success, return, steps, coverage, explored_90 (fraction of episodes that
// saw >= 90 % of the observable maze).
nlohmann::json validate_policy(PolicyNet& policy, PolicyNet* explorer, const ValidationConfig& config, std::uint64_t seed);

}  // namespace haif::rl
