// `haif train ego`: train the egocentric model on a collected dataset (training/ego_trainer.hpp).
#include "../command_registry.hpp"
#include "haif/core/config.hpp"
#include "haif/training/ego_trainer.hpp"
#include "train_options.hpp"

namespace haif::tools {
namespace {

void run(const TrainFlags& flags) {
  models::EgoModelConfig model;
  training::EgoTrainConfig train;
  if (!flags.config_path.empty()) training::read_ego_run_config(load_json_file(flags.config_path), flags.config_path, model, train);
  if (flags.steps > 0) train.steps = flags.steps;
  if (flags.minutes >= 0.0) train.minutes = flags.minutes;
  train.validate();
  const RunFolder folder = resolve_run_folder(flags);
  training::EgoRunOptions options;
  options.data_dir = flags.data;
  options.run_dir = folder.dir;
  options.resume = folder.resume;
  options.threads = folder.threads;
  options.progress = folder.progress;
  const auto result = training::train_ego(model, train, options);
  print_run_summary(folder, result.step, result.seconds, result.last_validation);
}

void setup(CLI::App& app) {
  auto flags = std::make_shared<TrainFlags>();
  app.add_option("--data", flags->data, "dataset folder written by `haif collect`")->required();
  add_train_flags(app, *flags, "JSON file with optional \"model\" and \"train\" sections (docs/EGOCENTRIC_MODEL.md)");
  app.callback([flags] { run(*flags); });
}

const bool group = register_group("train", "Train the neural models");
HAIF_REGISTER_COMMAND({{"train", "ego"}, "Train the egocentric model on a collected dataset", setup});

}  // namespace
}  // namespace haif::tools
