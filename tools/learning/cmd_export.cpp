// `haif export ego|allo|view`: turn a finished training run into shipped weights and their model card
// (weights/ego.pt + weights/ego.json, weights/allo.pt + .json, weights/view.pt + .json): config, data,
// training time, metrics, sha256. One table row per model.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "../command_registry.hpp"
#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/models/checkpoint_info.hpp"
#include "model_card.hpp"

namespace haif::tools {
namespace cmd_export {

struct Exporter {
  const char* name;
  const char* description;
  models::ModelKind kind;
  const char* card_kind;
  const char* evaluation;  // the command whose --out the card's metrics come from
  const char* default_command;
  std::vector<std::string> headline;  // the first names the evaluation: its absence means another file
};

const std::vector<Exporter>& exporters() {
  static const std::vector<Exporter> table = {
      {"ego", "Copy a run's final egocentric weights to weights/ and write the model card", models::ModelKind::egocentric,
       "egocentric", "haif eval ego", "tools/train_ego_weights.sh",
       {"collision_balanced_accuracy_1", "collision_balanced_accuracy_5", "mse_ratio_1", "mse_ratio_5"}},
      {"allo", "Copy a run's final allocentric weights to weights/ and write the model card", models::ModelKind::allocentric,
       "allocentric", "haif eval place", "tools/train_allo_weights.sh",
       {"mse_unvisited_after_3", "mse_unvisited_after_15", "views_to_plateau", "room_confusion_colour", "room_confusion_shape",
        "room_confusion_white_tile"}},
      {"view", "Copy a run's final view-reader weights to weights/ and write the model card", models::ModelKind::view_reader,
       "view_reader", "haif eval view", "tools/train_view_weights.sh",
       {"accuracy_none", "shown_accuracy_none", "wall_read_open_none", "accuracy_moderate", "shown_accuracy_moderate",
        "wall_read_open_moderate", "accuracy_severe", "shown_accuracy_severe"}},
  };
  return table;
}

struct ExportOptions {
  std::string run;
  std::string eval_json;
  std::string out;
  std::string command;
};

// final.pt holds no wall time and no data folder (so that its bytes can be rebuilt); the card
// takes them from the run's last checkpoint.pt, written with final.pt.
nlohmann::json with_machine_facts(nlohmann::json run, const std::string& run_dir, const Exporter& exporter) {
  const std::string checkpoint_path = run_dir + "/checkpoint.pt";
  if (!std::filesystem::exists(checkpoint_path)) return run;
  const nlohmann::json last = models::check_checkpoint(checkpoint_path, exporter.kind).run;
  if (last.contains("trained_seconds")) run["trained_seconds"] = last["trained_seconds"];
  if (run["data"].is_object() && last.contains("data") && last["data"].contains("dir")) run["data"]["dir"] = last["data"]["dir"];
  return run;
}

void run(const Exporter& exporter, const ExportOptions& options) {
  const std::string final_path = options.run + "/final.pt";
  const models::CheckpointInfo checkpoint = models::check_checkpoint(final_path, exporter.kind);
  const nlohmann::json metrics = load_json_file(options.eval_json);
  if (!metrics.contains(exporter.headline.front())) {
    throw FormatError(options.eval_json + ": not the output of `" + exporter.evaluation + " --out`");
  }
  ship_weights({final_path, exporter.card_kind, static_cast<long long>(checkpoint.step), with_machine_facts(checkpoint.run, options.run, exporter)},
               metrics, exporter.headline,
               options.out, options.command,
               std::string("haif export ") + exporter.name + " --run " + portable_path(options.run) + " --eval " +
                   portable_path(options.eval_json) + " --out " + portable_path(options.out));
}

const bool registered = [] {
  register_group("export", "Ship a trained run as weights with a model card");
  for (const Exporter& exporter : exporters()) {
    register_command({{"export", exporter.name}, exporter.description, [&exporter](CLI::App& app) {
                        auto options = std::make_shared<ExportOptions>();
                        options->command = exporter.default_command;
                        app.add_option("--run", options->run, "finished run folder (holds final.pt)")->required();
                        app.add_option("--eval", options->eval_json, std::string("metrics written by `") + exporter.evaluation + " --out`")
                            ->required();
                        app.add_option("--out", options->out, "weights file to write; the card goes beside it as .json")->required();
                        app.add_option("--command", options->command, "the command that reproduces these weights, recorded in the card")
                            ->capture_default_str();
                        app.callback([&exporter, options] { run(exporter, *options); });
                      }});
  }
  return true;
}();

}  // namespace cmd_export
}  // namespace haif::tools
