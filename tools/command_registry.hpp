#pragma once
// Sub-commands register themselves at static-initialisation time with a path such as
// {"bench", "env"}; main.cpp builds the CLI11 tree from the registry. A command's setup function
// adds its flags to the CLI11 app it is given and sets its callback; the callback throws
// haif::Error (or a subclass) for bad input, and main prints it as one line.
// Each command file keeps its internals in a namespace named after the file (haif::tools::
// cmd_render, ...), not an anonymous one: the unity build compiles several files as one unit,
// where two anonymous `run` or `setup` functions would clash.
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace haif::tools {

struct CommandSpec {
  std::vector<std::string> path;  // {"render"} or {"bench", "env"}
  std::string description;
  std::function<void(CLI::App&)> setup;
};

bool register_command(CommandSpec spec);
const std::vector<CommandSpec>& registered_commands();
// Descriptions of group commands ("bench", "eval") that have sub-commands of their own.
bool register_group(const std::string& name, const std::string& description);
std::string group_description(const std::string& name);

// Number of threads a command should use when --threads is 0 (the default): every core.
int default_thread_count();

}  // namespace haif::tools

#define HAIF_CONCAT_INNER(a, b) a##b
#define HAIF_CONCAT(a, b) HAIF_CONCAT_INNER(a, b)
#define HAIF_REGISTER_COMMAND(...) \
  static const bool HAIF_CONCAT(haif_command_registered_, __LINE__) = ::haif::tools::register_command(__VA_ARGS__)
