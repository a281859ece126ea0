// `haif export ego`: turn a finished training run into shipped weights and their model card
// (weights/ego.pt + weights/ego.json): config, data, training time, metrics, sha256.
#include <cstdio>
#include <filesystem>

#include "../command_registry.hpp"
#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/hash.hpp"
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
  const std::string bytes = read_file(final_path);
  if (bytes.size() > 20u * 1024u * 1024u) throw Error(final_path + ": " + std::to_string(bytes.size()) + " bytes, over the 20 MB limit for shipped weights");
  write_file_atomic(options.out, bytes);
  nlohmann::json card = {
      {"name", std::filesystem::path(options.out).filename().string()},
      {"kind", "egocentric"},
      {"sha256", sha256_hex(bytes)},
      {"bytes", bytes.size()},
      {"step", checkpoint.step},
      {"model", checkpoint.run.value("model", nlohmann::json::object())},
      {"train", checkpoint.run.value("train", nlohmann::json::object())},
      {"data", checkpoint.run.value("data", nlohmann::json::object())},
      {"threads", checkpoint.run.value("threads", 0)},
      {"training_seconds", checkpoint.run.value("trained_seconds", 0.0)},
      {"validation", checkpoint.run.value("validation", nlohmann::json::object())},
      {"evaluation", metrics},
      {"reproduce", options.command},
  };
  // The headline figures at the top level, as `haif eval ego --json` prints them.
  for (const char* key : {"collision_balanced_accuracy_1", "collision_balanced_accuracy_5", "mse_ratio_1", "mse_ratio_5"}) card[key] = metrics.at(key);
  std::string card_path = options.out;
  const auto dot = card_path.rfind('.');
  card_path = (dot == std::string::npos ? card_path : card_path.substr(0, dot)) + ".json";
  write_file_atomic(card_path, card.dump(2) + "\n");
  std::printf("weights: %s (%zu bytes, sha256 %s)\ncard:    %s\n", options.out.c_str(), bytes.size(), card["sha256"].get<std::string>().c_str(),
              card_path.c_str());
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
