// `haif train allo`: train the allocentric model on place sequences (training/allo_trainer.hpp).
#include "../command_registry.hpp"
#include "haif/core/config.hpp"
#include "haif/training/allo_trainer.hpp"
#include "train_options.hpp"

namespace haif::tools {
namespace {

void run(const TrainFlags& flags) {
  models::AlloModelConfig model;
  training::AlloTrainConfig train;
  training::PlaceStreamConfig places;
  if (!flags.config_path.empty()) training::read_allo_run_config(load_json_file(flags.config_path), flags.config_path, model, train, places);
  if (flags.steps > 0) train.steps = flags.steps;
  if (flags.minutes >= 0.0) train.minutes = flags.minutes;
  train.validate();
  const RunFolder folder = resolve_run_folder(flags);
  training::AlloRunOptions options;
  options.data_dir = flags.data;
  options.run_dir = folder.dir;
  options.resume = folder.resume;
  options.threads = folder.threads;
  options.progress = folder.progress;
  const auto result = training::train_allo(model, train, places, options);
  print_run_summary(folder, result.step, result.seconds, result.last_validation);
}

void setup(CLI::App& app) {
  auto flags = std::make_shared<TrainFlags>();
  app.add_option("--data", flags->data, "place dataset written by `haif collect` (default: generate place sequences on the fly)");
  add_train_flags(app, *flags, "JSON file with optional \"model\", \"train\" and \"places\" sections (docs/ALLOCENTRIC_MODEL.md)");
  app.callback([flags] { run(*flags); });
}

HAIF_REGISTER_COMMAND({{"train", "allo"}, "Train the allocentric (place) model", setup});

}  // namespace
}  // namespace haif::tools
