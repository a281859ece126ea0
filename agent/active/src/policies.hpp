#pragma once
// Candidate policies (REFERENCE.md §6.2): L-shaped cell paths to the corners of quadrants around
// the agent, turned into actions with the shortest rotation (a 180 degree turn as two lefts).
// Quadrants are relative to the agent's heading, so the set is the same in every frame.
#include <string>
#include <vector>

#include "haif/env/types.hpp"

namespace haif::active {

using Policy = std::vector<env::Action>;

// Distinct policies of lookahead `lookahead`; the two quadrants behind too when `backward`.
std::vector<Policy> l_shaped_policies(int lookahead, bool backward);

// The pose after `action` when nothing blocks it.
env::Pose advance(const env::Pose& pose, env::Action action);

// The poses a policy visits after each of its actions.
std::vector<env::Pose> policy_poses(const env::Pose& start, const Policy& policy);

// F, L and R for its actions ('.' for any other), as steps.jsonl records a policy.
std::string policy_text(const Policy& policy);

}  // namespace haif::active
