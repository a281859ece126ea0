// `haif train ego`: train the egocentric model on a collected dataset (training/ego_trainer.hpp).
#include <cstdio>

#include "../command_registry.hpp"
#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/progress.hpp"
#include "haif/training/ego_trainer.hpp"

namespace haif::tools {
namespace {

struct TrainOptions {
  std::string config_path;
  std::string data;
  std::string out;
  std::string resume;
  int threads = 0;
  int steps = 0;
  double minutes = -1.0;
  bool quiet = false;
};

void run(const TrainOptions& options) {
  models::EgoModelConfig model;
  training::EgoTrainConfig train;
  if (!options.config_path.empty()) training::read_ego_run_config(load_json_file(options.config_path), options.config_path, model, train);
  if (options.steps > 0) train.steps = options.steps;
  if (options.minutes >= 0.0) train.minutes = options.minutes;
  train.validate();
  training::EgoRunOptions run_options;
  run_options.data_dir = options.data;
  run_options.resume = !options.resume.empty();
  run_options.run_dir = run_options.resume ? options.resume : options.out;
  if (run_options.run_dir.empty()) throw UsageError("name the run folder with --out RUN (or --resume RUN)");
  if (run_options.resume && !options.out.empty() && options.out != options.resume) throw UsageError("--out and --resume name different runs");
  run_options.threads = options.threads > 0 ? options.threads : default_thread_count();
  run_options.progress = !options.quiet;
  const auto result = training::train_ego(model, train, run_options);
  std::printf("run:        %s (step %lld, %s this session, %d threads)\n", run_options.run_dir.c_str(),
              static_cast<long long>(result.step), format_duration(result.seconds).c_str(), run_options.threads);
  std::printf("checkpoint: %s/checkpoint.pt (with optimizer), %s/final.pt (weights only)\n", run_options.run_dir.c_str(),
              run_options.run_dir.c_str());
  if (result.last_validation.contains("loss")) std::printf("validation: %s\n", result.last_validation.dump().c_str());
}

void setup(CLI::App& app) {
  auto options = std::make_shared<TrainOptions>();
  app.add_option("--data", options->data, "dataset folder written by `haif collect`")->required();
  app.add_option("--out", options->out, "run folder to create (checkpoints, metrics.jsonl)");
  app.add_option("--resume", options->resume, "run folder to continue from its checkpoint.pt");
  app.add_option("--config", options->config_path, "JSON file with optional \"model\" and \"train\" sections (docs/EGOCENTRIC_MODEL.md)");
  app.add_option("--steps", options->steps, "override train.steps")->check(CLI::Range(1, 100000000));
  app.add_option("--minutes", options->minutes, "override train.minutes (wall-clock budget, 0 = none)")->check(CLI::Range(0.0, 1e6));
  app.add_option("--threads", options->threads, "LibTorch threads (default: all cores)")->check(CLI::Range(1, 256));
  app.add_flag("--quiet", options->quiet, "no progress bar");
  app.callback([options] { run(*options); });
}

const bool group = register_group("train", "Train the neural models");
HAIF_REGISTER_COMMAND({{"train", "ego"}, "Train the egocentric model on a collected dataset", setup});

}  // namespace
}  // namespace haif::tools
