#include "learning_module.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>

#include "command_registry.hpp"
#include "haif/core/error.hpp"

namespace haif::tools {
namespace {

bool& loaded() {
  static bool flag = false;
  return flag;
}

#ifdef HAIF_LEARNING_MODULE
std::string module_path() {
  std::error_code error;
  const auto binary = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw Error("cannot find this binary's folder (/proc/self/exe: " + error.message() + ")");
  return (binary.parent_path() / HAIF_LEARNING_MODULE).string();
}
#endif

bool is_prefix(const std::vector<std::string>& prefix, const std::vector<std::string>& path) {
  return prefix.size() <= path.size() && std::equal(prefix.begin(), prefix.end(), path.begin());
}

}  // namespace

const std::vector<std::vector<std::string>>& learning_command_paths() {
  static const std::vector<std::vector<std::string>> paths = {
      {"collect"}, {"train"}, {"run"}, {"export"}, {"bench", "agent"}, {"bench", "ego"}, {"bench", "allo"}, {"eval", "ego"}, {"eval", "place"}, {"eval", "view"}};
  return paths;
}

bool is_learning_command(const std::vector<std::string>& path) {
  const auto& paths = learning_command_paths();
  return std::any_of(paths.begin(), paths.end(), [&](const std::vector<std::string>& prefix) { return is_prefix(prefix, path); });
}

bool learning_module_loaded() { return loaded(); }

bool load_learning_module() {
#ifdef HAIF_LEARNING_MODULE
  if (loaded()) return true;
  const std::string path = module_path();
  if (!std::filesystem::exists(path)) {
    throw Error(path + " is missing: this haif was built with LibTorch, and its learning commands and agents live there (rebuild, or copy it beside the binary)");
  }
  // RTLD_NOW: an unresolved symbol fails here, in one line, not in the middle of a command.
  if (dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL) == nullptr) throw Error(std::string("cannot load ") + dlerror());
  loaded() = true;
  return true;
#else
  return false;
#endif
}

bool needs_learning_module(const std::vector<std::string>& arguments) {
  // The command path is the words before the first option; only the main app's --log-level (and
  // its value) may come before it.
  std::vector<std::string> path;
  bool help = false;
  bool in_path = true;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& argument = arguments[i];
    if (argument == "--help" || argument == "-h" || argument == "--help-all") help = true;
    if (argument == "--log-level" && path.empty()) {
      ++i;
      continue;
    }
    if (argument.rfind("--log-level=", 0) == 0 && path.empty()) continue;
    if (argument.empty() || argument[0] == '-') in_path = false;
    if (in_path) path.push_back(argument);
  }
  if (is_learning_command(path)) return true;
  // A listing that includes learning commands: the whole tree, or a group that holds some. A
  // group with a command of its own (`eval`) lists its sub-commands only under --help.
  if (path.empty()) return help || arguments.empty();
  if (path.size() == 1) {
    const auto& commands = registered_commands();
    const bool is_command = std::any_of(commands.begin(), commands.end(), [&](const CommandSpec& c) { return c.path == path; });
    for (const auto& learning : learning_command_paths()) {
      if (learning.size() == 2 && learning[0] == path[0]) return help || !is_command;
    }
  }
  return false;
}

}  // namespace haif::tools
