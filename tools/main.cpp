// The `haif` command line: builds the sub-command tree from the registry, parses, runs, and turns
// every failure into one line on stderr with a non-zero exit code (2 for usage, 1 otherwise, and
// 128 + the signal for a command stopped cleanly by SIGTERM or SIGINT).
#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include <CLI/CLI.hpp>

#include "command_registry.hpp"
#include "learning_module.hpp"
#include "haif/core/error.hpp"
#include "haif/core/logging.hpp"
#include "haif/core/stop.hpp"

namespace {

std::string first_line(std::string text) {
  const auto newline = text.find('\n');
  if (newline != std::string::npos) text.resize(newline);
  return text;
}

// A command the module registers that learning_command_paths() does not name would be reached
// only through a listing; say so at once, in the test suite, not to a user.
void check_learning_commands(std::size_t light_commands) {
  const auto& commands = haif::tools::registered_commands();
  for (std::size_t i = light_commands; i < commands.size(); ++i) {
    const auto& path = commands[i].path;
    const bool listed = haif::tools::is_learning_command(path);
    if (!listed) throw haif::Error("internal: the learning command '" + path.front() + (path.size() > 1 ? " " + path[1] : "") + "' is missing from learning_command_paths()");
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Training frees and reallocates tensors of a few MB every step. Served by mmap, each one
  // page-faults afresh, which on this kind of VM made training 4x slower; from the heap, pages
  // are reused. (32 MB is glibc's ceiling for the threshold.)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  CLI::App app{"haif: hierarchical active-inference navigation in MiniGrid room mazes", "haif"};
  haif::init_logging("info");
  app.add_option_function<std::string>("--log-level", [](const std::string& level) { haif::init_logging(level); },
                                       "trace, debug, info, warn, error or off (default info)");
  app.set_version_flag("--version", std::string("haif 0.1.0"));

  // LibTorch only for the command lines that need it (learning_module.hpp).
  try {
    const std::size_t light_commands = haif::tools::registered_commands().size();
    if (haif::tools::needs_learning_module({argv + 1, argv + argc}) && haif::tools::load_learning_module()) {
      check_learning_commands(light_commands);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "haif: error: %s\n", first_line(e.what()).c_str());
    return 1;
  }
  auto commands = haif::tools::registered_commands();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
  std::map<std::string, CLI::App*> nodes;
  std::set<const CLI::App*> pure_groups{&app};  // nodes that only hold sub-commands, no action of their own
  for (const auto& spec : commands) {
    CLI::App* parent = &app;
    std::string key;
    for (std::size_t i = 0; i + 1 < spec.path.size(); ++i) {
      key += "/" + spec.path[i];
      auto it = nodes.find(key);
      if (it == nodes.end()) {
        CLI::App* group = parent->add_subcommand(spec.path[i], haif::tools::group_description(spec.path[i]));
        it = nodes.emplace(key, group).first;
        pure_groups.insert(group);
      }
      parent = it->second;
    }
    key += "/" + spec.path.back();
    auto existing = nodes.find(key);
    CLI::App* node = existing != nodes.end() ? existing->second : parent->add_subcommand(spec.path.back(), spec.description);
    if (existing != nodes.end()) node->description(spec.description);
    pure_groups.erase(node);
    nodes[key] = node;
    spec.setup(*node);
  }

  try {
    app.parse(argc, argv);
    // Requiring sub-commands in CLI11 would hide a misspelt command behind "a subcommand is
    // required"; without it, an unknown name is reported as an unexpected argument instead.
    CLI::App* deepest = &app;
    while (!deepest->get_subcommands().empty()) deepest = deepest->get_subcommands().front();
    if (pure_groups.count(deepest) != 0) {
      std::string names;
      for (const CLI::App* sub : deepest->get_subcommands({})) names += (names.empty() ? "" : ", ") + sub->get_name();
      std::fprintf(stderr, "haif: error: name a command: %s (see --help)\n", names.c_str());
      return 2;
    }
    return 0;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "haif: error: %s (see --help)\n", first_line(e.what()).c_str());
    return 2;
  } catch (const haif::Stopped& e) {
    std::fprintf(stderr, "haif: stopped by %s: %s\n", haif::signal_name(e.signal_number()).c_str(), first_line(e.what()).c_str());
    return 128 + e.signal_number();
  } catch (const haif::UsageError& e) {
    std::fprintf(stderr, "haif: error: %s\n", first_line(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "haif: error: %s\n", first_line(e.what()).c_str());
    return 1;
  }
}
