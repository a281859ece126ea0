#pragma once
// `haif train ego`: Adam on batches of windows, validation on held-apart mazes, atomic
// checkpoints (RUN/checkpoint.pt, then RUN/final.pt), RUN/metrics.jsonl, resume.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "haif/models/ego_config.hpp"

namespace haif::training {

struct EgoTrainConfig {
  int steps = 6000;            // optimiser steps (the run stops at steps or minutes, first reached)
  double minutes = 0.0;        // wall-clock budget; 0 = none
  int batch = 32;
  int window = 20;
  double learning_rate = 1e-3;
  bool amsgrad = true;
  double kl_weight = 1.0;
  double image_weight = 1.0;
  double collision_weight = 1.0;
  // Open-loop training: after `open_loop_context` filtered frames, the rest of each window is
  // also predicted from the prior alone and scored; 0 = the reference's loss only.
  int open_loop_context = 10;
  double open_loop_weight = 1.0;
  int validation_percent = 10;
  int validation_batches = 4;
  int validate_every = 250;
  int checkpoint_every = 500;
  int log_every = 25;
  std::uint64_t seed = 0;

  void validate() const;
  static EgoTrainConfig from_json(const nlohmann::json& object, const std::string& where = "train");
  nlohmann::json to_json() const;
};

struct EgoRunOptions {
  std::string data_dir;
  std::string run_dir;
  bool resume = false;
  int threads = 1;
  bool progress = true;
};

struct EgoRunResult {
  std::int64_t step = 0;
  double seconds = 0.0;  // of this invocation
  nlohmann::json last_validation;
};

// Reads {"model": {...}, "train": {...}} (both optional); unknown keys are errors.
void read_ego_run_config(const nlohmann::json& file, const std::string& where, models::EgoModelConfig& model, EgoTrainConfig& train);

EgoRunResult train_ego(const models::EgoModelConfig& model_config, const EgoTrainConfig& config, const EgoRunOptions& options);

}  // namespace haif::training
