#include "training_session.hpp"

#include <chrono>
#include <filesystem>

#include <torch/torch.h>

#include "haif/core/error.hpp"

namespace haif::training {

RunResult run_training_session(const RunOptions& options, const OpenSession& open) {
  using Clock = std::chrono::steady_clock;
  if (options.threads < 1) throw UsageError("--threads must be >= 1");
  torch::set_num_threads(options.threads);
  // Views are mostly black: without flushing, gradients decay into denormal floats that run
  // several times slower on x86.
  at::globalContext().setFlushDenormal(true);
  const auto begin = Clock::now();
  const SessionPaths paths{options.run_dir, options.run_dir + "/checkpoint.pt", options.run_dir + "/metrics.jsonl"};
  const std::string final_path = options.run_dir + "/final.pt";
  RunFolderClaim claim(options.run_dir, options.resume);
  const std::unique_ptr<TrainingSession> session = open(paths);
  claim.take(session->step);

  LoopSchedule schedule = session->schedule();
  schedule.metrics_path = paths.metrics;
  schedule.progress = options.progress;
  run_training_loop(
      schedule, session->step, session->trained_seconds, [&](std::int64_t at) { return session->train_step(at); },
      [&](std::int64_t at) { session->validate(at); }, [&] { session->save(paths.checkpoint, true); },
      std::filesystem::exists(paths.checkpoint), std::filesystem::exists(final_path));
  session->save(final_path, false);
  session->finish(paths);
  RunResult result;
  result.step = session->step;
  result.last_validation = session->last_validation;
  result.seconds = std::chrono::duration<double>(Clock::now() - begin).count();
  return result;
}

}  // namespace haif::training
