#pragma once
// Agents by name. Each library that provides agents adds them to a factory with a function of
// its own (baselines: add_baseline_agents), so that the linker never drops a registration and
// the set of agents a binary offers is explicit.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/agent/agent.hpp"

namespace haif::env {
class Environment;
}

namespace haif::agent {

// What a factory may hand to an agent it builds.
struct AgentContext {
  // Only for agents registered as privileged (the oracle): the live environment, from which it
  // reads the true maze and pose. Null for every other agent.
  const env::Environment* privileged_environment = nullptr;
  // Agent-specific options, e.g. {"checkpoint_ego": path, "checkpoint_allo": path} for haif.
  nlohmann::json options = nlohmann::json::object();
};

using AgentCreator = std::function<std::unique_ptr<Agent>(const AgentContext&)>;
// Validates an agent's options without building it (ConfigError naming the bad key), so that a
// sweep rejects a bad knob before anything runs.
using OptionsCheck = std::function<void(const nlohmann::json&)>;

class AgentFactory {
 public:
  // Throws Error when the name is taken. Without `check`, the agent takes no options.
  void add(const std::string& name, const std::string& description, bool privileged, AgentCreator creator,
           OptionsCheck check = nullptr);
  bool has(const std::string& name) const { return entries_.count(name) != 0; }
  bool privileged(const std::string& name) const;
  std::vector<std::string> names() const;  // sorted
  std::string description(const std::string& name) const;
  // Throws UsageError naming the known agents for an unknown name.
  std::unique_ptr<Agent> create(const std::string& name, const AgentContext& context) const;
  // Throws UsageError for an unknown name, ConfigError for options the agent does not take.
  void check_options(const std::string& name, const nlohmann::json& options) const;

 private:
  struct Entry {
    std::string description;
    bool privileged = false;
    AgentCreator creator;
    OptionsCheck check;
  };
  const Entry& entry(const std::string& name) const;
  std::map<std::string, Entry> entries_;
};

}  // namespace haif::agent
