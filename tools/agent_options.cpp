#include "agent_options.hpp"

#include <filesystem>

#include "haif/baselines/factory.hpp"
#include "haif/core/error.hpp"
#include "haif/core/hash.hpp"
#include "sweep_training.hpp"
#ifdef HAIF_HAS_AGENT
#include "haif/active/agent_config.hpp"
#include "haif/active/haif_agent.hpp"
#include "haif/models/threads.hpp"
#endif
#ifdef HAIF_HAS_RL_AGENT
#include "haif/rl_agent/rl_agent.hpp"
#endif

namespace haif::tools {

agent::AgentFactory make_agent_factory() {
  agent::AgentFactory factory;
  baselines::add_baseline_agents(factory);
#ifdef HAIF_HAS_AGENT
  active::add_haif_agent(factory);
#endif
#ifdef HAIF_HAS_RL_AGENT
  rl_agent::add_rl_agents(factory);
#endif
  return factory;
}

void add_haif_agent_flags(CLI::App& app, HaifAgentFlags& flags) {
  app.add_option("--checkpoint-ego", flags.checkpoint_ego, "egocentric-model checkpoint for the haif agent (default weights/ego.pt)");
  app.add_option("--checkpoint-allo", flags.checkpoint_allo, "allocentric-model checkpoint for the haif agent (default weights/allo.pt)");
  app.add_option("--agent-config", flags.agent_config, "haif agent config (JSON; its \"agent\" section or the whole object)");
  app.add_option("--set", flags.overrides, "override one haif agent config key, key=value (repeatable)");
}

void HaifAgentFlags::check_paths() const {
  for (const auto& [flag, path] : {std::pair<const char*, const std::string&>{"--checkpoint-ego", checkpoint_ego},
                                   std::pair<const char*, const std::string&>{"--checkpoint-allo", checkpoint_allo},
                                   std::pair<const char*, const std::string&>{"--agent-config", agent_config}}) {
    if (!path.empty() && !std::filesystem::is_regular_file(path)) throw UsageError(std::string(flag) + ": no such file: " + path);
  }
}

nlohmann::json HaifAgentFlags::resolve() const {
  check_paths();
#ifdef HAIF_HAS_AGENT
  nlohmann::json options = nlohmann::json::object();
  for (const auto& [key, path] : {std::pair<const char*, const std::string&>{"checkpoint_ego", checkpoint_ego},
                                  std::pair<const char*, const std::string&>{"checkpoint_allo", checkpoint_allo}}) {
    if (path.empty()) continue;
    if (!std::filesystem::is_regular_file(path)) throw UsageError(std::string("--") + (key[11] == 'e' ? "checkpoint-ego" : "checkpoint-allo") + ": no such file: " + path);
    options[key] = path;
  }
  if (!agent_config.empty() && !std::filesystem::is_regular_file(agent_config)) throw UsageError("--agent-config: no such file: " + agent_config);
  // Always the whole resolved config, so that the episode keys change whenever it does.
  options["agent_config"] = active::load_agent_config(agent_config, overrides).to_json();
  active::check_agent_options(options);
  return options;
#else
  if (any()) throw UsageError("this haif was built without LibTorch: the haif agent and its flags are unavailable");
  return nlohmann::json::object();
#endif
}

sweep::AgentResolver make_sweep_resolver(const agent::AgentFactory& factory) {
  sweep::AgentResolver resolver;
  resolver.check_name = [&factory](const std::string& agent) { factory.description(agent); };
  resolver.uses_models = [](const std::string& agent) { return agent == "haif"; };
  resolver.resolve = [&factory](const std::string& agent, const sweep::AgentSettings& settings) {
    sweep::ResolvedAgent out;
    if (agent != "haif") {
      factory.check_options(agent, settings.overrides);
      out.options = settings.overrides;
      out.identity = settings.overrides;
      return out;
    }
#ifdef HAIF_HAS_AGENT
    HaifAgentFlags flags;
    flags.checkpoint_ego = settings.checkpoints ? settings.checkpoints->ego : active::default_ego_checkpoint();
    flags.checkpoint_allo = settings.checkpoints ? settings.checkpoints->allo : active::default_allo_checkpoint();
    flags.agent_config = settings.agent_config;
    for (const auto& item : settings.overrides.items()) flags.overrides.push_back(item.key() + "=" + item.value().dump());
    out.options = flags.resolve();
    out.identity = {{"agent_config", out.options["agent_config"]}};
    for (const char* key : {"checkpoint_ego", "checkpoint_allo"}) {
      const std::string path = std::filesystem::absolute(out.options[key].get<std::string>()).lexically_normal().string();
      out.options[key] = path;
      out.identity[std::string(key) + "_sha256"] = sha256_file_hex(path);
    }
    return out;
#else
    throw UsageError("this haif was built without LibTorch: the haif agent is unavailable");
#endif
  };
  resolver.resolve_training = sweep_trainer().resolve;
  return resolver;
}

void set_model_threads(int threads) {
#ifdef HAIF_HAS_AGENT
  models::set_torch_threads(threads);
#else
  (void)threads;
#endif
}

}  // namespace haif::tools
