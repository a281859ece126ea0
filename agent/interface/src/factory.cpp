#include "haif/agent/factory.hpp"

#include "haif/core/error.hpp"

namespace haif::agent {

void AgentFactory::add(const std::string& name, const std::string& description, bool privileged, AgentCreator creator,
                       OptionsCheck check) {
  if (!entries_.emplace(name, Entry{description, privileged, std::move(creator), std::move(check)}).second) {
    throw Error("agent factory: the name '" + name + "' is registered twice");
  }
}

const AgentFactory::Entry& AgentFactory::entry(const std::string& name) const {
  const auto it = entries_.find(name);
  if (it == entries_.end()) {
    std::string known;
    for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
    throw UsageError("unknown agent '" + name + "' (known: " + known + ")");
  }
  return it->second;
}

bool AgentFactory::privileged(const std::string& name) const { return entry(name).privileged; }

std::string AgentFactory::description(const std::string& name) const { return entry(name).description; }

std::vector<std::string> AgentFactory::names() const {
  std::vector<std::string> out;
  for (const auto& [name, entry] : entries_) out.push_back(name);
  return out;
}

std::unique_ptr<Agent> AgentFactory::create(const std::string& name, const AgentContext& context) const {
  return entry(name).creator(context);
}

void AgentFactory::check_options(const std::string& name, const nlohmann::json& options) const {
  const Entry& e = entry(name);
  if (e.check) {
    e.check(options);
    return;
  }
  if (!options.is_object()) throw ConfigError(name + ": agent options must be a JSON object");
  if (!options.empty()) throw ConfigError(name + "." + options.begin().key() + ": unknown option (the " + name + " agent takes none)");
}

}  // namespace haif::agent
