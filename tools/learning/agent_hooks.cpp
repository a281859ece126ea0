// The learning module's side of agent_options.hpp: the haif and rl:* agents and the haif agent's
// options, lent to the binary when the module loads (learning_module.hpp).
#include <filesystem>

#include "../agent_options.hpp"
#include "haif/active/agent_config.hpp"
#include "haif/active/haif_agent.hpp"
#include "haif/core/error.hpp"
#include "haif/core/hash.hpp"
#include "haif/models/threads.hpp"
#include "haif/rl_agent/rl_agent.hpp"

namespace haif::tools::agent_hooks {

nlohmann::json resolve_haif_options(const HaifAgentFlags& flags) {
  nlohmann::json options = nlohmann::json::object();
  if (!flags.checkpoint_ego.empty()) options["checkpoint_ego"] = flags.checkpoint_ego;
  if (!flags.checkpoint_allo.empty()) options["checkpoint_allo"] = flags.checkpoint_allo;
  if (!flags.checkpoint_view.empty()) options["checkpoint_view"] = flags.checkpoint_view;
  // Always the whole resolved config, so that the episode keys change whenever it does.
  options["agent_config"] = active::load_agent_config(flags.agent_config, flags.overrides).to_json();
  active::check_agent_options(options);
  return options;
}

sweep::ResolvedAgent resolve_sweep_haif(const sweep::AgentSettings& settings) {
  HaifAgentFlags flags;
  flags.checkpoint_ego = settings.checkpoints ? settings.checkpoints->ego : active::default_ego_checkpoint();
  flags.checkpoint_allo = settings.checkpoints ? settings.checkpoints->allo : active::default_allo_checkpoint();
  flags.agent_config = settings.agent_config;
  for (const auto& item : settings.overrides.items()) flags.overrides.push_back(item.key() + "=" + item.value().dump());
  sweep::ResolvedAgent out;
  out.options = flags.resolve();
  out.identity = {{"agent_config", out.options["agent_config"]}};
  // The view reader's weights are part of a run only where the config reads them.
  if (out.options["agent_config"].value("cell_reader", "tiles") == "learned") out.options["checkpoint_view"] = active::default_view_checkpoint();
  for (const char* key : {"checkpoint_ego", "checkpoint_allo", "checkpoint_view"}) {
    if (!out.options.contains(key)) continue;
    const std::string path = std::filesystem::absolute(out.options[key].get<std::string>()).lexically_normal().string();
    out.options[key] = path;
    out.identity[std::string(key) + "_sha256"] = sha256_file_hex(path);
  }
  return out;
}

const bool lent = [] {
  LearningAgentHooks& hooks = learning_agent_hooks();
  hooks.add_agents = [](agent::AgentFactory& factory) {
    active::add_haif_agent(factory);
    rl_agent::add_rl_agents(factory);
  };
  hooks.resolve_haif_options = resolve_haif_options;
  hooks.resolve_sweep_haif = resolve_sweep_haif;
  hooks.set_model_threads = models::set_torch_threads;
  return true;
}();

}  // namespace haif::tools::agent_hooks
