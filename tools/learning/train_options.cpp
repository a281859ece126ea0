#include "train_options.hpp"

#include "../command_registry.hpp"

#include <cstdio>

#include "haif/core/error.hpp"
#include "haif/core/progress.hpp"

namespace haif::tools {

void add_train_flags(CLI::App& app, TrainFlags& flags, const std::string& config_help) {
  app.add_option("--out", flags.out, "run folder to create (checkpoints, metrics.jsonl)");
  app.add_option("--resume", flags.resume, "run folder to continue from its checkpoint.pt");
  app.add_option("--config", flags.config_path, config_help);
  app.add_option("--steps", flags.steps, "override train.steps")->check(CLI::Range(1, 100000000));
  app.add_option("--minutes", flags.minutes, "override train.minutes (wall-clock budget, 0 = none)")->check(CLI::Range(0.0, 1e6));
  app.add_option("--threads", flags.threads, "LibTorch threads (default: all cores)")->check(CLI::Range(1, 256));
  app.add_flag("--quiet", flags.quiet, "no progress bar");
}

RunFolder resolve_run_folder(const TrainFlags& flags) {
  RunFolder run;
  run.resume = !flags.resume.empty();
  run.dir = run.resume ? flags.resume : flags.out;
  if (run.dir.empty()) throw UsageError("name the run folder with --out RUN (or --resume RUN)");
  if (run.resume && !flags.out.empty() && flags.out != flags.resume) throw UsageError("--out and --resume name different runs");
  run.threads = flags.threads > 0 ? flags.threads : default_thread_count();
  run.progress = !flags.quiet;
  return run;
}

void print_run_summary(const RunFolder& run, std::int64_t step, double seconds, const nlohmann::json& validation) {
  std::printf("run:        %s (step %lld, %s this session, %d threads)\n", run.dir.c_str(), static_cast<long long>(step),
              format_duration(seconds).c_str(), run.threads);
  std::printf("checkpoint: %s/checkpoint.pt (with optimizer), %s/final.pt (weights only)\n", run.dir.c_str(), run.dir.c_str());
  if (validation.contains("loss")) std::printf("validation: %s\n", validation.dump().c_str());
}

}  // namespace haif::tools
