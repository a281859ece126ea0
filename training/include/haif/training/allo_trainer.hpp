#pragma once
// `haif train allo`: the allocentric model on place sequences, with the context/query split of
// REFERENCE.md §2.3 (one draw per batch: the first `context` views are fused, views drawn from
// the whole sequence are predicted), atomic checkpoints, metrics.jsonl, resume and a progress bar,
// as `haif train ego`.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "haif/models/allo_config.hpp"
#include "haif/training/place_stream_config.hpp"
#include "haif/training/run_options.hpp"
#include "haif/training/session_config.hpp"

namespace haif::training {

struct AlloTrainConfig : SessionConfig {
  int views = 40;         // sequence length (REFERENCE: 40)
  // Context size drawn from [min_context, views - min_query]. The reference's min_context is 15;
  // 1 also trains the few-view beliefs that place recognition relies on.
  int min_context = 1;
  // "uniform" (REFERENCE) or "log_uniform": P(context <= k) grows as log k, so that beliefs of a
  // few views, the hardest to imagine from, are trained as often as the long ones.
  std::string context_distribution = "uniform";
  int min_query = 5;
  int max_query = 14;
  double kl_weight = 1.0;

  AlloTrainConfig() : SessionConfig(/*steps=*/20000, /*checkpoint_every=*/250) {}
  void validate() const;
  static AlloTrainConfig from_json(const nlohmann::json& object, const std::string& where = "train");
  nlohmann::json to_json() const;
};

// Reads {"model", "train", "places"} (all optional); unknown keys are errors.
void read_allo_run_config(const nlohmann::json& file, const std::string& where, models::AlloModelConfig& model,
                          AlloTrainConfig& train, PlaceStreamConfig& places);

RunResult train_allo(const models::AlloModelConfig& model, const AlloTrainConfig& train, const PlaceStreamConfig& places,
                     const RunOptions& options);
// `haif train allo`: the request's config file and overrides, then train_allo.
RunResult train_allo(const TrainRequest& request);

}  // namespace haif::training
