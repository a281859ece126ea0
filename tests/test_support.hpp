#pragma once
// Helpers shared by the test suites.
#include <cstdlib>
#include <string>

#include "haif/core/process.hpp"

namespace haif::test {

// The checkout and the haif binary under test. Compiled into catch_main.cpp alone: no other
// test file carries an absolute path, so that ccache serves a second clone's tests from the
// first's (CMakeLists.txt, "ccache").
std::string source_dir();
std::string haif_binary();

// Folder of reference fixtures: $HAIF_REFERENCE_FIXTURES, else ../shared/fixtures/reference_env
// beside the checkout.
inline std::string reference_fixture_dir() {
  if (const char* dir = std::getenv("HAIF_REFERENCE_FIXTURES"); dir != nullptr && *dir != '\0') return dir;
  return source_dir() + "/../shared/fixtures/reference_env";
}

// CI sets CI=true (and lays shared/ beside the clone): there, what a test would skip on a
// laptop (reference fixtures, gnuplot) must be present, so a skip would hide a broken check.
inline bool missing_input_is_failure() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

// Reports an input a test needs as missing: a failure under CI=true, else a visible skip.
#define HAIF_SKIP_OR_FAIL(message)                                   \
  do {                                                               \
    if (::haif::test::missing_input_is_failure()) {                  \
      FAIL("CI=true, so this is a failure: " << message);            \
    } else {                                                         \
      WARN("SKIPPED: " << message);                                  \
    }                                                                \
  } while (false)

// Scratch space private to this test process (ctest runs test cases as parallel processes, so
// no two of them may share a folder): <build>/test_scratch/<pid>/<name>, removed at exit unless
// HAIF_KEEP_TEST_SCRATCH is set. scratch_path removes `name` and creates its parent only (for
// commands that create their output folder); scratch_dir hands back an empty folder.
std::string scratch_path(const std::string& name);
std::string scratch_dir(const std::string& name);

// Runs a shell command line, capturing its output (stdout and stderr together).
using CommandResult = CommandOutput;
inline CommandResult run_command(const std::string& command) { return run_shell(command); }

}  // namespace haif::test
