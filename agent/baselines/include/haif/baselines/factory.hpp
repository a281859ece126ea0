#pragma once
// Adds the baselines to an agent factory: oracle (privileged), frontier, bounce, random, count.
#include "haif/agent/factory.hpp"

namespace haif::baselines {

void add_baseline_agents(agent::AgentFactory& factory);

}  // namespace haif::baselines
