#pragma once
// The loop both trainers share: a wall-clock budget that survives resumes, a progress bar,
// averaged training records and scheduled validation and checkpoints in RUN/metrics.jsonl.
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

namespace haif::training {

void append_metrics_line(const std::string& path, const nlohmann::json& record);
// Tags averaged validation terms with the step and appends them as a "validation" record.
void append_validation(const std::string& path, nlohmann::json& terms, std::int64_t step);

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
// more at the end when anything ran (or when no checkpoint exists yet).
void run_training_loop(const LoopSchedule& schedule, std::int64_t& step, double& trained_seconds,
                       const std::function<nlohmann::json(std::int64_t)>& train_step, const std::function<void(std::int64_t)>& validate,
                       const std::function<void()>& checkpoint, bool checkpoint_exists);

}  // namespace haif::training
