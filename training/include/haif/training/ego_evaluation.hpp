#pragma once
// `haif eval ego`: filter `context` real frames, then imagine `horizon` steps from the prior under
// the real actions, and score the imagined views against the real ones (and against copying the
// last real frame) and the predicted collisions against the real ones, per step ahead.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "haif/core/image.hpp"
#include "haif/models/egocentric_model.hpp"
#include "haif/training/ego_dataset.hpp"

namespace haif::training {

struct EgoEvalOptions {
  int context = 10;
  int horizon = 10;
  int windows_per_sequence = 0;  // 0 = as many non-overlapping windows as fit
  int batch = 64;
  std::uint64_t seed = 0;
};

struct EgoEvaluation {
  nlohmann::json metrics;  // collision_balanced_accuracy_k, mse_ratio_k, ... for k = 1..horizon
  ImageRGB strip;          // real (top) and imagined (bottom) frames of the first window
};

EgoEvaluation evaluate_ego(models::EgocentricModel& model, const SequenceDataset& data, const EgoEvalOptions& options);

}  // namespace haif::training
