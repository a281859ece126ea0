#pragma once
// `haif train ego`: Adam on batches of windows, validation on held-apart mazes, atomic
// checkpoints (RUN/checkpoint.pt, then RUN/final.pt), RUN/metrics.jsonl, resume.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "haif/models/ego_config.hpp"
#include "haif/training/run_options.hpp"
#include "haif/training/session_config.hpp"

namespace haif::training {

struct EgoTrainConfig : SessionConfig {
  int window = 20;
  double kl_weight = 1.0;
  double image_weight = 1.0;
  double collision_weight = 1.0;
  // Open-loop training: after `open_loop_context` filtered frames, the rest of each window is
  // also predicted from the prior alone and scored; 0 = the reference's loss only.
  int open_loop_context = 10;
  double open_loop_weight = 1.0;
  int validation_percent = 10;

  EgoTrainConfig() : SessionConfig(/*steps=*/6000, /*checkpoint_every=*/500) {}
  void validate() const;
  static EgoTrainConfig from_json(const nlohmann::json& object, const std::string& where = "train");
  nlohmann::json to_json() const;
};

// Reads {"model": {...}, "train": {...}} (both optional); unknown keys are errors.
void read_ego_run_config(const nlohmann::json& file, const std::string& where, models::EgoModelConfig& model, EgoTrainConfig& train);

RunResult train_ego(const models::EgoModelConfig& model_config, const EgoTrainConfig& config, const RunOptions& options);
// `haif train ego`: the request's config file and overrides, then train_ego.
RunResult train_ego(const TrainRequest& request);

}  // namespace haif::training
