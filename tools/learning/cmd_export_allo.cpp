// `haif export allo`: turn a finished allocentric run into shipped weights and their model card
// (weights/allo.pt + weights/allo.json): config, data, training time, metrics, sha256.

#include "../command_registry.hpp"
#include "model_card.hpp"
#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/models/allo_checkpoint.hpp"

namespace haif::tools {
namespace {

struct ExportOptions {
  std::string run;
  std::string eval_json;
  std::string out;
  std::string command = "tools/train_allo_weights.sh";
};

void run(const ExportOptions& options) {
  const std::string final_path = options.run + "/final.pt";
  const models::AlloCheckpoint checkpoint = models::load_allo_checkpoint(final_path);  // checks it is one
  const nlohmann::json metrics = load_json_file(options.eval_json);
  if (!metrics.contains("mse_unvisited_after_3")) throw FormatError(options.eval_json + ": not the output of `haif eval place --out`");
  ship_weights({final_path, "allocentric", static_cast<long long>(checkpoint.step), checkpoint.run}, metrics,
               {"mse_unvisited_after_3", "mse_unvisited_after_15", "views_to_plateau", "room_confusion_colour", "room_confusion_shape",
                "room_confusion_white_tile"},
               options.out,
               options.command,
               "haif export allo --run " + portable_path(options.run) + " --eval " + portable_path(options.eval_json) + " --out " + portable_path(options.out));
}

void setup(CLI::App& app) {
  auto options = std::make_shared<ExportOptions>();
  app.add_option("--run", options->run, "finished run folder (holds final.pt)")->required();
  app.add_option("--eval", options->eval_json, "metrics written by `haif eval place --out`")->required();
  app.add_option("--out", options->out, "weights file to write; the card goes beside it as .json")->required();
  app.add_option("--command", options->command, "the command that reproduces these weights, recorded in the card")
      ->capture_default_str();
  app.callback([options] { run(*options); });
}

HAIF_REGISTER_COMMAND({{"export", "allo"}, "Copy a run's final allocentric weights to weights/ and write the model card", setup});

}  // namespace
}  // namespace haif::tools
