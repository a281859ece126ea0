#include "command_registry.hpp"

#include <map>
#include <thread>

namespace haif::tools {
namespace {

std::vector<CommandSpec>& commands() {
  static std::vector<CommandSpec> registry;
  return registry;
}

std::map<std::string, std::string>& groups() {
  static std::map<std::string, std::string> registry;
  return registry;
}

}  // namespace

bool register_command(CommandSpec spec) {
  commands().push_back(std::move(spec));
  return true;
}

const std::vector<CommandSpec>& registered_commands() { return commands(); }

bool register_group(const std::string& name, const std::string& description) {
  groups()[name] = description;
  return true;
}

std::string group_description(const std::string& name) {
  auto it = groups().find(name);
  return it == groups().end() ? std::string() : it->second;
}

int default_thread_count() {
  const unsigned cores = std::thread::hardware_concurrency();
  return cores == 0 ? 1 : static_cast<int>(cores);
}

}  // namespace haif::tools
