#pragma once
// What `haif eval`, `haif run` and `haif bench agent` share about agents: the factory of every
// agent this binary offers, and the haif agent's flags (checkpoints, --agent-config, --set).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "haif/agent/factory.hpp"
#include "haif/sweep/spec.hpp"

namespace haif::tools {

agent::AgentFactory make_agent_factory();

struct HaifAgentFlags {
  std::string checkpoint_ego;
  std::string checkpoint_allo;
  std::string agent_config;
  std::vector<std::string> overrides;  // --set key=value

  // UsageError naming a flag whose file does not exist.
  void check_paths() const;
  bool any() const { return !checkpoint_ego.empty() || !checkpoint_allo.empty() || !agent_config.empty() || !overrides.empty(); }
  // The haif agent's options: checkpoints that exist and the fully resolved config. Throws
  // UsageError / ConfigError / FormatError with one line for bad input.
  nlohmann::json resolve() const;
};

void add_haif_agent_flags(CLI::App& app, HaifAgentFlags& flags);

// How a sweep resolves each agent's settings: the haif agent through HaifAgentFlags (checkpoints
// made absolute, identified by their sha256), the baselines through their options check.
sweep::AgentResolver make_sweep_resolver(const agent::AgentFactory& factory);

// LibTorch's thread count (models::set_torch_threads), or nothing without the LibTorch layer.
void set_model_threads(int threads);

}  // namespace haif::tools
