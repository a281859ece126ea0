#pragma once
// The allocentric training objective: fuse the context views, predict the query views,
// L = sum over queries of the squared pixel error + kl_weight * KL(belief || prior), per sequence
// (REFERENCE.md §2.3, without the pose decoder's term).
#include <vector>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "haif/core/rng.hpp"
#include "haif/models/allocentric_model.hpp"
#include "haif/training/allo_trainer.hpp"
#include "haif/training/place_data.hpp"

namespace haif::training {

struct QuerySplit {
  int context = 0;            // views [0, context) are fused
  std::vector<int64_t> queries;  // views predicted, drawn without replacement from the whole sequence
};
QuerySplit draw_split(const AlloTrainConfig& config, Rng& rng);

// Beliefs after fusing views [0, count) of every row, in order.
models::PlaceBelief fuse_views(models::AllocentricModel& model, const torch::Tensor& images, const torch::Tensor& poses, int count);

struct AlloLoss {
  torch::Tensor total;
  nlohmann::json terms = nlohmann::json::object();  // loss, image (SSE per sequence), kl, mse (per pixel)
};
// `sample`: decode a reparameterised sample of the belief (training) or its mean (validation).
AlloLoss allo_loss(models::AllocentricModel& model, const PlaceBatch& batch, const QuerySplit& split, double kl_weight, bool sample);

}  // namespace haif::training
