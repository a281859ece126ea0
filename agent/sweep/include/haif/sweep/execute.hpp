#pragma once
// Running the runs of a sweep in this process (through the evaluation harness, or the trainer
// for a training sweep): the local executor, and what each Slurm array task does with its chunk.
#include <functional>
#include <string>
#include <vector>

#include "haif/agent/factory.hpp"
#include "haif/sweep/spec.hpp"

namespace haif::sweep {

struct ExecuteOptions {
  int jobs = 1;  // episodes in parallel within a run
  const agent::AgentFactory* factory = nullptr;
  std::function<void(int)> set_model_threads;  // see eval::EvalOptions
  bool progress = true;
  // Runs one training run of a training sweep in `folder` (resuming what an earlier attempt
  // left there) and returns its last validation's metrics. Empty in a binary without the trainer.
  std::function<nlohmann::json(const nlohmann::json& execution, const std::string& folder, bool progress)> train;
};

struct BatchResult {
  int already_done = 0;
  int ran = 0;
  int busy = 0;  // held by another process (a Slurm task, another sweep)
  std::vector<std::string> failures;  // "ID: message"
};

// Runs each run of `runs` that is not done and that no other process holds, one after another,
// each resumable (an interrupted run keeps its recorded episodes). A run that fails records its
// message in failed.txt and the batch goes on. Results do not depend on `jobs`.
BatchResult execute_runs(const std::string& dir, const std::vector<Run>& runs, const ExecuteOptions& options);

}  // namespace haif::sweep
