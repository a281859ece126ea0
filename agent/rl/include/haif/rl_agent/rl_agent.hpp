#pragma once
// The trained RL baselines as agents: rl:count, rl:rnd, rl:icm, rl:cbet, rl:noveld and rl:e3b play the policy of
// weights/rl/<method>.pt (or the option "weights": a shipped file or a run's final.pt) on the
// symbolic view alone, greedily (the C-BET code's evaluation) unless the option "greedy" is
// false. With the option "sha256" the file must have that hash. The LSTM state carries over a
// task change (goal-with-prior keeps its memory).
#include <string>

#include "haif/agent/factory.hpp"

namespace haif::rl_agent {

// weights/rl/<method>.pt of the source tree.
std::string default_weights(const std::string& method);
void add_rl_agents(agent::AgentFactory& factory);

}  // namespace haif::rl_agent
