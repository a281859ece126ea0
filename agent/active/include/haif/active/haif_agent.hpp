#pragma once
// The haif agent, by name "haif" in an AgentFactory. It reads from AgentContext::options:
//   "checkpoint_ego", "checkpoint_allo", "checkpoint_view": model files (default weights/ego.pt,
//   weights/allo.pt, weights/view.pt; the last read only under cell_reader "learned");
//   "agent_config": a JSON object of AgentConfig keys (agent_config.hpp), read strictly.
// Model files and the config are checked when the agent is built, so a bad one fails the first
// episode with a one-line FormatError or ConfigError.
#include <string>

#include "haif/agent/factory.hpp"

namespace haif::active {

// The shipped weights, beside the sources.
std::string default_ego_checkpoint();
std::string default_allo_checkpoint();
std::string default_view_checkpoint();

void add_haif_agent(agent::AgentFactory& factory);

// Throws what building the agent would throw for these options, without running an episode,
// so that commands reject bad input before starting work.
void check_agent_options(const nlohmann::json& options);

}  // namespace haif::active
