#pragma once
// `haif train allo`: the allocentric model on place sequences, with the context/query split of
// REFERENCE.md §2.3 (one draw per batch: the first `context` views are fused, views drawn from
// the whole sequence are predicted), atomic checkpoints, metrics.jsonl, resume and a progress bar,
// as `haif train ego`.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "haif/models/allo_config.hpp"
#include "haif/training/place_data.hpp"

namespace haif::training {

struct AlloTrainConfig {
  int steps = 20000;      // the run stops at steps or minutes, first reached
  double minutes = 0.0;   // wall-clock budget; 0 = none
  int batch = 32;
  int views = 40;         // sequence length (REFERENCE: 40)
  // Context size drawn from [min_context, views - min_query]. The reference's min_context is 15;
  // 1 also trains the few-view beliefs that place recognition relies on.
  int min_context = 1;
  // "uniform" (REFERENCE) or "log_uniform": P(context <= k) grows as log k, so that beliefs of a
  // few views, the hardest to imagine from, are trained as often as the long ones.
  std::string context_distribution = "uniform";
  int min_query = 5;
  int max_query = 14;
  double learning_rate = 1e-3;
  bool amsgrad = true;
  double kl_weight = 1.0;
  int validation_batches = 4;
  int validate_every = 250;
  int checkpoint_every = 250;
  int log_every = 25;
  std::uint64_t seed = 0;

  void validate() const;
  static AlloTrainConfig from_json(const nlohmann::json& object, const std::string& where = "train");
  nlohmann::json to_json() const;
};

struct AlloRunOptions {
  std::string data_dir;  // a collected place dataset; empty = generate (the "places" section)
  std::string run_dir;
  bool resume = false;
  int threads = 1;
  bool progress = true;
};

struct AlloRunResult {
  std::int64_t step = 0;
  double seconds = 0.0;
  nlohmann::json last_validation;
};

// Reads {"model", "train", "places"} (all optional); unknown keys are errors.
void read_allo_run_config(const nlohmann::json& file, const std::string& where, models::AlloModelConfig& model,
                          AlloTrainConfig& train, PlaceStreamConfig& places);

AlloRunResult train_allo(const models::AlloModelConfig& model, const AlloTrainConfig& train, const PlaceStreamConfig& places,
                         const AlloRunOptions& options);

}  // namespace haif::training
