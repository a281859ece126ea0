// A results folder's episodes.jsonl as the harness resumes it (ResultsFile), as the summary and
// the report read it (read_episodes, summarise, timing_summary), and as a sweep collects it.
#include <unistd.h>

#include <filesystem>

#include "fuzz_support.hpp"
#include "haif/core/files.hpp"
#include "haif/eval/results_file.hpp"
#include "haif/eval/summary.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string dir = [] {
    const std::string d = std::filesystem::temp_directory_path().string() + "/haif-fuzz-results-" + std::to_string(::getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  const std::string path = dir + "/episodes.jsonl";
  haif::write_file_atomic(path, haif::fuzz::text_of(data, size));
  return haif::fuzz::run_reader("results file", [&] {
    const auto episodes = haif::eval::read_episodes(path);
    for (const auto suite : {haif::eval::Suite::Exploration, haif::eval::Suite::Goal, haif::eval::Suite::Aliasing}) {
      haif::eval::summarise(episodes, suite);
    }
    haif::eval::timing_summary(episodes);
    haif::eval::ResultsFile file(path);  // drops a partial last line, rewriting the file
  });
}
