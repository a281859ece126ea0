#pragma once
// The flags every `haif train` command shares (run folder, resume, budget, threads) and what it
// prints at the end.
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace haif::tools {

struct TrainFlags {
  std::string config_path;
  std::string data;
  std::string out;
  std::string resume;
  int threads = 0;
  int steps = 0;          // 0: the config's
  double minutes = -1.0;  // < 0: the config's
  bool quiet = false;
};

struct RunFolder {
  std::string dir;
  bool resume = false;
  int threads = 1;
  bool progress = true;
};

// Adds --out, --resume, --config, --steps, --minutes, --threads and --quiet (not --data).
void add_train_flags(CLI::App& app, TrainFlags& flags, const std::string& config_help);
// Throws UsageError when no run folder is named or --out and --resume disagree.
RunFolder resolve_run_folder(const TrainFlags& flags);
void print_run_summary(const RunFolder& run, std::int64_t step, double seconds, const nlohmann::json& validation);

}  // namespace haif::tools
