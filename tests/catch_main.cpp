#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <malloc.h>

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "test_support.hpp"

namespace haif::test {
namespace {

// The same allocator setting as tools/main.cpp: without it the models run 5-6x slower here
// (model tensors served by mmap page-fault afresh on every call).
const bool kMallocTuned = [] {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  return true;
}();

namespace fs = std::filesystem;

// HAIF_TEST_INDUCE_HANG=<test case name> makes that test case hang, so that anyone can check that
// CTest's TIMEOUT kills a hung test instead of hanging CI (docs/TESTING.md shows the run).
struct InducedHang : Catch::TestEventListenerBase {
  using TestEventListenerBase::TestEventListenerBase;
  void testCaseStarting(const Catch::TestCaseInfo& info) override {
    const char* name = std::getenv("HAIF_TEST_INDUCE_HANG");
    if (name == nullptr || info.name != name) return;
    for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
  }
};
CATCH_REGISTER_LISTENER(InducedHang)

class ScratchRoot {
 public:
  ScratchRoot() : path_(fs::path(HAIF_BINARY).parent_path() / "test_scratch" / std::to_string(::getpid())) {}
  ~ScratchRoot() {
    std::error_code ignored;
    if (std::getenv("HAIF_KEEP_TEST_SCRATCH") == nullptr) fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

const ScratchRoot& scratch_root() {
  static const ScratchRoot root;
  return root;
}

}  // namespace

std::string source_dir() { return HAIF_SOURCE_DIR; }
std::string haif_binary() { return HAIF_BINARY; }

std::string scratch_path(const std::string& name) {
  const fs::path p = scratch_root().path() / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p.string();
}

std::string scratch_dir(const std::string& name) {
  const std::string p = scratch_path(name);
  fs::create_directories(p);
  return p;
}

}  // namespace haif::test
