#pragma once
// Helpers shared by the test suites.
#include <cstdlib>
#include <string>

namespace haif::test {

inline std::string source_dir() { return HAIF_SOURCE_DIR; }
inline std::string haif_binary() { return HAIF_BINARY; }

// Folder of reference fixtures: $HAIF_REFERENCE_FIXTURES, else ../shared/fixtures/reference_env
// beside the checkout.
inline std::string reference_fixture_dir() {
  if (const char* dir = std::getenv("HAIF_REFERENCE_FIXTURES"); dir != nullptr && *dir != '\0') return dir;
  return source_dir() + "/../shared/fixtures/reference_env";
}

struct CommandResult {
  int exit_code = 0;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line, capturing its output.
CommandResult run_command(const std::string& command);

}  // namespace haif::test
