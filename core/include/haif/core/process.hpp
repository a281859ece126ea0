#pragma once
// Running another program: the one shell runner of haif (gnuplot for the reports, the haif binary
// in the tests).
#include <string>

namespace haif {

struct CommandOutput {
  int exit_code = -1;  // -1: it could not start, or a signal ended it
  std::string output;  // stdout and stderr together
};

// Runs `command` with /bin/sh and waits for it.
CommandOutput run_shell(const std::string& command);

}  // namespace haif
