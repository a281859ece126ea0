// `haif export ego`: turn a finished training run into shipped weights and their model card
// (weights/ego.pt + weights/ego.json): config, data, training time, metrics, sha256.

#include "../command_registry.hpp"
#include "model_card.hpp"
#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/models/checkpoint.hpp"

namespace haif::tools {
namespace {

struct ExportOptions {
  std::string run;
  std::string eval_json;
  std::string out;
  std::string command = "tools/train_ego_weights.sh";
};

void run(const ExportOptions& options) {
  const std::string final_path = options.run + "/final.pt";
  const models::EgoCheckpoint checkpoint = models::load_ego_checkpoint(final_path);  // checks it is one
  const nlohmann::json metrics = load_json_file(options.eval_json);
  if (!metrics.contains("collision_balanced_accuracy_1")) throw FormatError(options.eval_json + ": not the output of `haif eval ego --out`");
  ship_weights({final_path, "egocentric", static_cast<long long>(checkpoint.step), checkpoint.run}, metrics,
               {"collision_balanced_accuracy_1", "collision_balanced_accuracy_5", "mse_ratio_1", "mse_ratio_5"}, options.out,
               options.command,
               "haif export ego --run " + portable_path(options.run) + " --eval " + portable_path(options.eval_json) + " --out " + portable_path(options.out));
}

void setup(CLI::App& app) {
  auto options = std::make_shared<ExportOptions>();
  app.add_option("--run", options->run, "finished run folder (holds final.pt)")->required();
  app.add_option("--eval", options->eval_json, "metrics written by `haif eval ego --out`")->required();
  app.add_option("--out", options->out, "weights file to write; the card goes beside it as .json")->required();
  app.add_option("--command", options->command, "the command that reproduces these weights, recorded in the card")
      ->capture_default_str();
  app.callback([options] { run(*options); });
}

const bool group = register_group("export", "Ship a trained run as weights with a model card");
HAIF_REGISTER_COMMAND({{"export", "ego"}, "Copy a run's final egocentric weights to weights/ and write the model card", setup});

}  // namespace
}  // namespace haif::tools
