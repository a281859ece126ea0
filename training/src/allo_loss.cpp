#include "haif/training/allo_loss.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace haif::training {

QuerySplit draw_split(const AlloTrainConfig& config, Rng& rng) {
  QuerySplit split;
  const int lo = config.min_context, hi = config.views - config.min_query;
  if (config.context_distribution == "log_uniform") {
    const double u = std::log(lo) + rng.uniform() * (std::log(hi + 1.0) - std::log(lo));
    split.context = std::clamp(static_cast<int>(std::exp(u)), lo, hi);
  } else {
    split.context = static_cast<int>(rng.uniform_int(lo, hi));
  }
  const int count = static_cast<int>(rng.uniform_int(config.min_query, config.max_query));
  std::vector<int64_t> all(static_cast<std::size_t>(config.views));
  std::iota(all.begin(), all.end(), 0);
  // Partial Fisher-Yates: the first `count` entries are a uniform draw without replacement.
  for (int i = 0; i < count; ++i) {
    const auto j = static_cast<std::size_t>(rng.uniform_int(i, config.views - 1));
    std::swap(all[static_cast<std::size_t>(i)], all[j]);
  }
  split.queries.assign(all.begin(), all.begin() + count);
  return split;
}

models::PlaceBelief fuse_views(models::AllocentricModel& model, const torch::Tensor& images, const torch::Tensor& poses, int count) {
  const int64_t b = images.size(0);
  models::PlaceBelief belief = model->prior(b);
  if (count == 0) return belief;
  const models::ViewEvidence all = model->encode(images.narrow(1, 0, count).reshape({b * count, 3, 56, 56}),
                                                 poses.narrow(1, 0, count).reshape({b * count, 3}));
  const torch::Tensor cells = all.cells.reshape({b, count, 49});
  const torch::Tensor mean = all.mean.reshape({b, count, 49, -1});
  const torch::Tensor precision = all.precision.reshape({b, count, 49, -1});
  for (int k = 0; k < count; ++k) belief = model->fuse(belief, {cells.select(1, k), mean.select(1, k), precision.select(1, k)});
  return belief;
}

AlloLoss allo_loss(models::AllocentricModel& model, const PlaceBatch& batch, const QuerySplit& split, double kl_weight, bool sample) {
  const int64_t b = batch.images.size(0);
  const models::PlaceBelief belief = fuse_views(model, batch.images, batch.poses, split.context);
  const torch::Tensor latent = sample ? model->sample(belief) : belief.mean;
  const models::RoomFeatures room = model->decode_room(latent, belief);
  const torch::Tensor index = torch::tensor(split.queries, torch::kLong);
  const torch::Tensor predicted = model->render(room, batch.poses.index_select(1, index));
  const torch::Tensor target = batch.images.index_select(1, index);
  const torch::Tensor sse = (predicted - target).pow(2).sum() / static_cast<double>(b);
  const torch::Tensor kl = model->kl_to_prior(belief).mean();
  AlloLoss loss;
  loss.total = sse + kl_weight * kl;
  loss.terms["loss"] = loss.total.item<double>();
  loss.terms["image"] = sse.item<double>();
  loss.terms["kl"] = kl.item<double>();
  loss.terms["mse"] = sse.item<double>() / (static_cast<double>(split.queries.size()) * 3 * 56 * 56);
  loss.terms["context"] = split.context;
  return loss;
}

}  // namespace haif::training
