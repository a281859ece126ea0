#pragma once
// The skeleton every trainer runs on (the world models' and the RL baselines'): threads, the run
// folder's claim, resume-or-fresh, the loop's schedule with its validations and checkpoints, and
// RUN/final.pt. A trainer supplies what one run trains, as a TrainingSession.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "haif/training/run_options.hpp"
#include "train_loop.hpp"

namespace haif::training {

struct SessionPaths {
  std::string run_dir;
  std::string checkpoint;  // RUN/checkpoint.pt: what a resume reads
  std::string metrics;     // RUN/metrics.jsonl
};

class TrainingSession {
 public:
  virtual ~TrainingSession() = default;
  // The loop's budget, intervals and names; the skeleton adds the metrics path and the progress flag.
  virtual LoopSchedule schedule() const = 0;
  // Trains step `step` and returns its loss terms.
  virtual nlohmann::json train_step(std::int64_t step) = 0;
  // Scores the model at `step`, appends the record to RUN/metrics.jsonl and keeps it in last_validation.
  virtual void validate(std::int64_t step) = 0;
  // RUN/checkpoint.pt (with_optimizer: all a resume needs) or RUN/final.pt.
  virtual void save(const std::string& path, bool with_optimizer) = 0;
  // What the run folder gets after final.pt.
  virtual void finish(const SessionPaths&) {}

  std::int64_t step = 0;         // steps done; the loop advances it
  double trained_seconds = 0.0;  // over all sessions of the run
  nlohmann::json last_validation;
};

// Loads the run from paths.checkpoint when resuming, else starts it fresh. Called before the
// folder is claimed (RunFolderClaim::take), so that a bad config or bad data leaves nothing behind.
using OpenSession = std::function<std::unique_ptr<TrainingSession>(const SessionPaths& paths)>;

RunResult run_training_session(const RunOptions& options, const OpenSession& open);

}  // namespace haif::training
