#pragma once
// The loop both trainers share: a wall-clock budget that survives resumes, a progress bar,
// averaged training records and scheduled validation and checkpoints in RUN/metrics.jsonl.
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "haif/core/output_lock.hpp"

#include <nlohmann/json.hpp>

namespace haif::training {

void append_metrics_line(const std::string& path, const nlohmann::json& record);
// Drops the records after `step` (and a torn last line) from a metrics file: what a killed run
// wrote after its last checkpoint, which the resumed run writes again. With
// `validations_at_step` >= 0, also the validation records at `step` beyond that many.
void keep_metrics_through(const std::string& path, std::int64_t step, int validations_at_step = -1);
// Tags averaged validation terms with the step and appends them as a "validation" record.
void append_validation(const std::string& path, nlohmann::json& terms, std::int64_t step);

// One writer per run folder (RUN/haif.lock). The lock is taken at once where the folder exists,
// so a second process is refused before it loads anything, else by take(), once the data is
// known good, so that bad data leaves no folder behind.
class RunFolderClaim {
 public:
  // Throws UsageError for a fresh run (not `resume`) in a folder that holds a checkpoint.
  RunFolderClaim(std::string run_dir, bool resume);
  // Locks (creating the folder) if not yet, removes stale temporaries, and clears what a killed
  // run wrote after its last checkpoint: the metrics after `step` when resuming, all of them
  // for a fresh run (one killed before its first checkpoint starts over).
  void take(std::int64_t step);

 private:
  std::string run_dir_;
  bool resume_;
  std::optional<OutputLock> lock_;
};

struct LoopSchedule {
  std::int64_t steps = 0;
  double minutes = 0.0;  // 0 = no budget
  int rows_per_step = 0;  // for the rate
  int log_every = 1, validate_every = 1, checkpoint_every = 1;
  std::string label;      // progress bar
  std::string rate_key;   // e.g. "windows_per_s"
  std::string metrics_path;
  bool progress = true;
};

// The schedule of a trainer config (EgoTrainConfig, AlloTrainConfig: the same field names).
template <typename TrainConfig>
LoopSchedule schedule_of(const TrainConfig& config, std::string label, std::string rate_key, std::string metrics_path, bool progress) {
  LoopSchedule s;
  s.steps = config.steps;
  s.minutes = config.minutes;
  s.rows_per_step = config.batch;
  s.log_every = config.log_every;
  s.validate_every = config.validate_every;
  s.checkpoint_every = config.checkpoint_every;
  s.label = std::move(label);
  s.rate_key = std::move(rate_key);
  s.metrics_path = std::move(metrics_path);
  s.progress = progress;
  return s;
}

// Runs `train_step(step)` (which returns the step's loss terms) until `step` reaches
// schedule.steps or `trained_seconds` the budget; validates and checkpoints on schedule, and once
// more at the end when anything ran (or when no checkpoint exists yet, or the run is not
// `closed`: its final weights were never written). On a stop request
// (SIGTERM/SIGINT) it stops after the next step that ends a training record, checkpoints and
// throws Stopped, naming the command that resumes it.
void run_training_loop(const LoopSchedule& schedule, std::int64_t& step, double& trained_seconds,
                       const std::function<nlohmann::json(std::int64_t)>& train_step, const std::function<void(std::int64_t)>& validate,
                       const std::function<void()>& checkpoint, bool checkpoint_exists, bool closed);

}  // namespace haif::training
