// The pieces of fault tolerance in core: the one-writer lock of an output folder, the cleanup of
// temporaries a killed writer left, and the stop flag that SIGTERM and SIGINT raise.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/output_lock.hpp"
#include "haif/core/stop.hpp"
#include "test_support.hpp"

using namespace haif;
namespace fs = std::filesystem;

namespace {

// The pid of a process that has exited (and been reaped), so it runs no more.
pid_t finished_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

}  // namespace

TEST_CASE("an output folder has one writer: the second is refused with the holder's pid", "[core][faults]") {
  const std::string dir = haif::test::scratch_path("lock/out");
  {
    const OutputLock first(dir);  // creates the folder
    CHECK(fs::is_directory(dir));
    CHECK(read_file(dir + "/haif.lock") == std::to_string(::getpid()) + "\n");
    // A second open of the lock file conflicts even within one process (flock is per open file).
    CHECK_THROWS_WITH(OutputLock(dir), Catch::Contains(dir + " is being written by another haif process (pid " + std::to_string(::getpid()) + ")"));
    // Another process, likewise.
    const pid_t child = ::fork();
    if (child == 0) {
      try {
        const OutputLock second(dir);
        ::_exit(0);
      } catch (const Error&) {
        ::_exit(3);
      }
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    CHECK(WEXITSTATUS(status) == 3);
  }
  // Released, and emptied: a finished folder's lock file does not depend on who wrote it.
  CHECK(read_file(dir + "/haif.lock").empty());
  CHECK_NOTHROW(OutputLock(dir));
}

TEST_CASE("a killed holder's lock is free at once", "[core][faults]") {
  const std::string dir = haif::test::scratch_path("lock/killed");
  int ready[2];
  REQUIRE(::pipe(ready) == 0);
  const pid_t child = ::fork();
  if (child == 0) {
    const OutputLock held(dir);
    const char byte = 1;
    if (::write(ready[1], &byte, 1) != 1) ::_exit(1);
    ::pause();
    ::_exit(0);
  }
  char byte = 0;
  REQUIRE(::read(ready[0], &byte, 1) == 1);
  CHECK_THROWS_WITH(OutputLock(dir), Catch::Contains("(pid " + std::to_string(child) + ")"));
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  CHECK_NOTHROW(OutputLock(dir));
  ::close(ready[0]);
  ::close(ready[1]);
}

TEST_CASE("the temporaries of a dead writer are removed, a live writer's are kept", "[core][faults]") {
  const std::string dir = haif::test::scratch_dir("stale");
  fs::create_directories(dir + "/sub");
  const std::string dead = std::to_string(finished_pid()), live = std::to_string(::getpid());
  for (const std::string& name : std::vector<std::string>{"a.json.tmp." + dead + ".0", "sub/b.jsonl.tmp." + dead + ".7", "c.json.tmp." + live + ".1", "d.json", "e.tmp.x.1"}) {
    write_file_atomic(dir + "/" + name, "x");
  }
  CHECK(remove_stale_temporaries(dir, false) == 1);
  CHECK_FALSE(fs::exists(dir + "/a.json.tmp." + dead + ".0"));
  CHECK(fs::exists(dir + "/sub/b.jsonl.tmp." + dead + ".7"));
  CHECK(remove_stale_temporaries(dir, true) == 1);
  CHECK_FALSE(fs::exists(dir + "/sub/b.jsonl.tmp." + dead + ".7"));
  for (const char* kept : {"d.json", "e.tmp.x.1"}) CHECK(fs::exists(dir + "/" + kept));
  CHECK(fs::exists(dir + "/c.json.tmp." + live + ".1"));
}

TEST_CASE("SIGTERM and SIGINT only ask to stop, and the command says so at its next safe point", "[core][faults]") {
  CHECK_FALSE(stop_requested());
  CHECK_NOTHROW(throw_if_stop_requested("not now"));
  install_stop_handlers();
  ::raise(SIGTERM);  // the process goes on: the handler only records it
  CHECK(stop_requested());
  CHECK(stop_signal() == SIGTERM);
  CHECK(signal_name(SIGTERM) == "SIGTERM");
  CHECK(signal_name(SIGINT) == "SIGINT");
  try {
    throw_if_stop_requested("3 of 5 done");
    FAIL("no Stopped thrown");
  } catch (const Stopped& e) {
    CHECK(e.signal_number() == SIGTERM);
    CHECK(std::string(e.what()) == "3 of 5 done");
  }
  // A second signal ends the process at once with the signal's default action.
  const pid_t child = ::fork();
  if (child == 0) {
    ::raise(SIGINT);
    ::_exit(0);  // not reached: SIGTERM came first, so SIGINT is the second
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGINT);
}
