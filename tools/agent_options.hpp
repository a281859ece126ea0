#pragma once
// What `haif eval`, `haif run` and `haif bench agent` share about agents: the factory of every
// agent this binary offers, and the haif agent's flags (checkpoints, --agent-config, --set).
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "haif/agent/factory.hpp"
#include "haif/sweep/spec.hpp"

namespace haif::tools {

// Every agent this binary offers (the baselines, and with the learning module the haif and rl:*
// agents); loads the module.
agent::AgentFactory make_agent_factory();
// The agents a command will use: loads the learning module only when one of them is not a
// baseline, so that an evaluation of the baselines never starts LibTorch.
agent::AgentFactory make_agent_factory(const std::vector<std::string>& agents);

struct HaifAgentFlags {
  std::string checkpoint_ego;
  std::string checkpoint_allo;
  std::string checkpoint_view;
  std::string agent_config;
  std::vector<std::string> overrides;  // --set key=value

  // UsageError naming a flag whose file does not exist.
  void check_paths() const;
  bool any() const { return !checkpoint_ego.empty() || !checkpoint_allo.empty() || !checkpoint_view.empty() || !agent_config.empty() || !overrides.empty(); }
  // The haif agent's options: checkpoints that exist and the fully resolved config. Throws
  // UsageError / ConfigError / FormatError with one line for bad input.
  nlohmann::json resolve() const;
};

void add_haif_agent_flags(CLI::App& app, HaifAgentFlags& flags);

// How a sweep resolves each agent's settings: the haif agent through HaifAgentFlags (checkpoints
// made absolute, identified by their sha256), the baselines through their options check.
sweep::AgentResolver make_sweep_resolver(const agent::AgentFactory& factory);

// LibTorch's thread count (models::set_torch_threads), or nothing where no model was loaded.
void set_model_threads(int threads);

// What the learning module (learning_module.hpp) lends the commands above when it loads: its
// agents, the haif agent's options, LibTorch's thread count.
struct LearningAgentHooks {
  std::function<void(agent::AgentFactory&)> add_agents;
  std::function<nlohmann::json(const HaifAgentFlags&)> resolve_haif_options;  // HaifAgentFlags::resolve
  std::function<sweep::ResolvedAgent(const sweep::AgentSettings&)> resolve_sweep_haif;
  std::function<void(int)> set_model_threads;
};
LearningAgentHooks& learning_agent_hooks();

}  // namespace haif::tools
