#pragma once
// The LibTorch half of the command line (tools/learning/: the learning commands, the haif and
// rl:* agents) is a module, libhaif_learning.so beside the binary, loaded only by the command
// lines that need it. LibTorch and the ~300 libraries Debian's build pulls in cost ~0.35 s of
// start-up per process, three times what everything else costs; `haif render`, `eval` of the
// baselines, `sweep status` or a one-line error should not pay it. A binary built without
// LibTorch has no module, and the learning commands and agents simply do not exist there.
#include <string>
#include <vector>

namespace haif::tools {

// Loads the module once. False where this binary was built without one; throws Error (one line)
// where it was built with one that is missing or does not load.
bool load_learning_module();
bool learning_module_loaded();

// Whether this command line (argv without the program name) names a learning command, or asks
// for a listing that includes them (`haif`, `haif --help`, `haif bench`, `haif eval --help`).
bool needs_learning_module(const std::vector<std::string>& arguments);

// The command paths the module registers, so that a command line can be sorted before LibTorch is
// loaded. main checks every command the module registers against it.
const std::vector<std::vector<std::string>>& learning_command_paths();
// Whether a command path lies under one of learning_command_paths().
bool is_learning_command(const std::vector<std::string>& path);

}  // namespace haif::tools
