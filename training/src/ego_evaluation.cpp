#include "haif/training/ego_evaluation.hpp"

#include <algorithm>

#include <torch/torch.h>

#include "haif/core/error.hpp"
#include "haif/training/ego_scores.hpp"

namespace haif::training {
namespace {

ImageRGB to_image(const torch::Tensor& chw) {
  const torch::Tensor hwc = (chw.clamp(0.0, 1.0) * 255.0).round().to(torch::kUInt8).permute({1, 2, 0}).contiguous();
  ImageRGB image(56, 56);
  std::copy(hwc.data_ptr<std::uint8_t>(), hwc.data_ptr<std::uint8_t>() + hwc.numel(), image.pixels.begin());
  return image;
}

}  // namespace

EgoEvaluation evaluate_ego(models::EgocentricModel& model, const SequenceDataset& data, const EgoEvalOptions& options) {
  if (options.context < 1 || options.horizon < 1) throw UsageError("--context and --horizon must be >= 1");
  const int length = options.context + options.horizon;
  std::vector<std::pair<int, int>> windows;
  for (int id = 0; id < static_cast<int>(data.sequences().size()); ++id) {
    const int frames = data.sequences()[static_cast<std::size_t>(id)].frames();
    int taken = 0;
    // Start at 1: frame 0 is the reset view, whose NoOp action the agent never imagines.
    for (int start = 1; start + length <= frames; start += length) {
      if (options.windows_per_sequence > 0 && taken == options.windows_per_sequence) break;
      windows.emplace_back(id, start);
      ++taken;
    }
  }
  if (windows.empty()) throw FormatError("the dataset's sequences are shorter than context + horizon = " + std::to_string(length) + " frames");

  torch::NoGradGuard no_grad;
  model->eval();
  // Filtering samples the posterior: a fixed seed makes the figures repeatable.
  torch::manual_seed(options.seed);
  EgoScores scores(options.horizon);
  EgoEvaluation result;
  for (std::size_t first = 0; first < windows.size(); first += static_cast<std::size_t>(options.batch)) {
    const std::size_t last = std::min(windows.size(), first + static_cast<std::size_t>(options.batch));
    std::vector<torch::Tensor> actions, images, collisions;
    for (std::size_t w = first; w < last; ++w) {
      const EgoBatch one = data.window(windows[w].first, windows[w].second, length);
      actions.push_back(one.actions);
      images.push_back(one.images);
      collisions.push_back(one.collisions);
    }
    const torch::Tensor a = torch::cat(actions), x = torch::cat(images), c = torch::cat(collisions);
    const auto context = model->observe(a.narrow(1, 0, options.context), x.narrow(1, 0, options.context));
    // Point predictions: the prior mean at every imagined step.
    const auto rollout = model->imagine(context.final_state, a.narrow(1, options.context, options.horizon), /*use_mean=*/true);
    const torch::Tensor predicted = rollout.images.clamp(0.0, 1.0);
    const torch::Tensor real = x.narrow(1, options.context, options.horizon);
    const torch::Tensor last_seen = x.select(1, options.context - 1).unsqueeze(1);
    const torch::Tensor mse = (predicted - real).pow(2).flatten(2).mean(2);      // [B, H]
    const torch::Tensor baseline = (last_seen - real).pow(2).flatten(2).mean(2);  // [B, H]
    const torch::Tensor hit = model->collision_probability(rollout.collision_logits) > 0.5;
    const torch::Tensor truth = c.narrow(1, options.context, options.horizon) > 0.5;
    const auto mse_of = mse.accessor<float, 2>(), copy_last_of = baseline.accessor<float, 2>();
    const torch::Tensor hits = hit.to(torch::kUInt8), truths = truth.to(torch::kUInt8);
    const auto hit_of = hits.accessor<std::uint8_t, 2>(), truth_of = truths.accessor<std::uint8_t, 2>();
    for (std::int64_t b = 0; b < mse.size(0); ++b) {
      for (int k = 0; k < options.horizon; ++k) scores.add(k + 1, hit_of[b][k] != 0, truth_of[b][k] != 0, mse_of[b][k], copy_last_of[b][k]);
    }
    if (first == 0) {
      std::vector<ImageRGB> top, bottom;
      for (int k = 0; k < options.horizon; ++k) {
        top.push_back(to_image(real[0][k]));
        bottom.push_back(to_image(predicted[0][k]));
      }
      result.strip = stack_vertical({concat_horizontal(top), concat_horizontal(bottom)});
    }
  }
  nlohmann::json& m = result.metrics;
  m["windows"] = windows.size();
  m["context"] = options.context;
  m["horizon"] = options.horizon;
  m.update(scores.metrics());
  return result;
}

}  // namespace haif::training
