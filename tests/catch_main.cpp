#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <malloc.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>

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

}  // namespace

CommandResult run_command(const std::string& command) {
  CommandResult result;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) {
    result.exit_code = -1;
    return result;
  }
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace haif::test
