// `haif train ego|allo|view`: train a model (training/ego_trainer.hpp, allo_trainer.hpp, view_trainer.hpp).
// One table row per model; the flags and the closing summary are the same for all.
#include "../command_registry.hpp"
#include "haif/core/stop.hpp"
#include "haif/training/allo_trainer.hpp"
#include "haif/training/ego_trainer.hpp"
#include "haif/training/view_trainer.hpp"
#include "train_options.hpp"

namespace haif::tools {
namespace cmd_train {

struct Trainer {
  const char* name;
  const char* description;
  const char* data_help;  // nullptr: the trainer reads no dataset
  bool data_required;
  const char* config_help;
  training::RunResult (*train)(const training::TrainRequest&);
};

const Trainer kTrainers[] = {
    {"ego", "Train the egocentric model on a collected dataset", "dataset folder written by `haif collect`", true,
     "JSON file with optional \"model\" and \"train\" sections (docs/EGOCENTRIC_MODEL.md)", training::train_ego},
    {"allo", "Train the allocentric (place) model",
     "place dataset written by `haif collect` (default: generate place sequences on the fly)", false,
     "JSON file with optional \"model\", \"train\" and \"places\" sections (docs/ALLOCENTRIC_MODEL.md)", training::train_allo},
    {"view", "Train the view reader (the cells of a view, perturbed views as augmentation)", nullptr, false,
     "JSON file with optional \"model\" and \"train\" sections (docs/VIEW_READER.md)", training::train_view},
};

void run(const Trainer& trainer, const TrainFlags& flags) {
  const RunFolder folder = resolve_run_folder(flags);
  training::TrainRequest request;
  request.config_path = flags.config_path;
  request.steps = flags.steps;
  request.minutes = flags.minutes;
  request.run.data_dir = flags.data;
  request.run.run_dir = folder.dir;
  request.run.resume = folder.resume;
  request.run.threads = folder.threads;
  request.run.progress = folder.progress;
  install_stop_handlers();
  const training::RunResult result = trainer.train(request);
  print_run_summary(folder, result.step, result.seconds, result.last_validation);
}

const bool registered = [] {
  register_group("train", "Train the neural models");
  for (const Trainer& trainer : kTrainers) {
    register_command({{"train", trainer.name}, trainer.description, [&trainer](CLI::App& app) {
                        auto flags = std::make_shared<TrainFlags>();
                        // The view reader draws its views as it trains: it takes no --data.
                        if (trainer.data_help != nullptr) {
                          auto* data = app.add_option("--data", flags->data, trainer.data_help);
                          if (trainer.data_required) data->required();
                        }
                        add_train_flags(app, *flags, trainer.config_help);
                        app.callback([&trainer, flags] { run(trainer, *flags); });
                      }});
  }
  return true;
}();

}  // namespace cmd_train
}  // namespace haif::tools
