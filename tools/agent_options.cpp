#include "agent_options.hpp"

#include <algorithm>
#include <filesystem>

#include "haif/baselines/factory.hpp"
#include "haif/core/error.hpp"
#include "learning_module.hpp"
#include "sweep_training.hpp"

namespace haif::tools {

LearningAgentHooks& learning_agent_hooks() {
  static LearningAgentHooks hooks;
  return hooks;
}

namespace agent_options {

agent::AgentFactory factory_of(const std::vector<std::string>& agents, bool every_agent) {
  agent::AgentFactory factory;
  baselines::add_baseline_agents(factory);
  const bool beyond_baselines = std::any_of(agents.begin(), agents.end(), [&](const std::string& a) { return !factory.has(a); });
  if ((every_agent || beyond_baselines || learning_module_loaded()) && load_learning_module()) learning_agent_hooks().add_agents(factory);
  return factory;
}

}  // namespace agent_options

agent::AgentFactory make_agent_factory() { return agent_options::factory_of({}, true); }

agent::AgentFactory make_agent_factory(const std::vector<std::string>& agents) { return agent_options::factory_of(agents, false); }

void add_haif_agent_flags(CLI::App& app, HaifAgentFlags& flags) {
  app.add_option("--checkpoint-ego", flags.checkpoint_ego, "egocentric-model checkpoint for the haif agent (default weights/ego.pt)");
  app.add_option("--checkpoint-allo", flags.checkpoint_allo, "allocentric-model checkpoint for the haif agent (default weights/allo.pt)");
  app.add_option("--checkpoint-view", flags.checkpoint_view,
                 "view-reader checkpoint for the haif agent under --set cell_reader=learned (default weights/view.pt)");
  app.add_option("--agent-config", flags.agent_config, "haif agent config (JSON; its \"agent\" section or the whole object)");
  app.add_option("--set", flags.overrides, "override one haif agent config key, key=value (repeatable)");
}

void HaifAgentFlags::check_paths() const {
  for (const auto& [flag, path] : {std::pair<const char*, const std::string&>{"--checkpoint-ego", checkpoint_ego},
                                   std::pair<const char*, const std::string&>{"--checkpoint-allo", checkpoint_allo},
                                   std::pair<const char*, const std::string&>{"--checkpoint-view", checkpoint_view},
                                   std::pair<const char*, const std::string&>{"--agent-config", agent_config}}) {
    if (!path.empty() && !std::filesystem::is_regular_file(path)) throw UsageError(std::string(flag) + ": no such file: " + path);
  }
}

nlohmann::json HaifAgentFlags::resolve() const {
  check_paths();
  if (load_learning_module()) return learning_agent_hooks().resolve_haif_options(*this);
  if (any()) throw UsageError("this haif was built without LibTorch: the haif agent and its flags are unavailable");
  return nlohmann::json::object();
}

sweep::AgentResolver make_sweep_resolver(const agent::AgentFactory& factory) {
  sweep::AgentResolver resolver;
  resolver.check_name = [&factory](const std::string& agent) { factory.description(agent); };
  resolver.uses_models = [](const std::string& agent) { return agent == "haif"; };
  resolver.resolve = [&factory](const std::string& agent, const sweep::AgentSettings& settings) {
    if (agent == "haif") {
      if (!load_learning_module()) throw UsageError("this haif was built without LibTorch: the haif agent is unavailable");
      return learning_agent_hooks().resolve_sweep_haif(settings);
    }
    sweep::ResolvedAgent out;
    factory.check_options(agent, settings.overrides);
    out.options = settings.overrides;
    out.identity = settings.overrides;
    return out;
  };
  resolver.resolve_training = [](const sweep::TrainSpec& train, const std::string& method, std::uint64_t seed) {
    if (!load_learning_module() || !sweep_trainer().resolve) throw ConfigError("train: this haif was built without the RL trainer (LibTorch)");
    return sweep_trainer().resolve(train, method, seed);
  };
  return resolver;
}

void set_model_threads(int threads) {
  if (learning_module_loaded()) learning_agent_hooks().set_model_threads(threads);
}

}  // namespace haif::tools
