#include "policy_net.hpp"

#include <cmath>

#include "haif/env/types.hpp"

namespace haif::rl {

torch::Tensor view_planes(const torch::Tensor& views, double scale) {
  // The symbolic array is [column][row][channel]; which spatial axis comes first does not matter
  // to a convolution learned from scratch.
  return views.reshape({-1, 7, 7, 3}).permute({0, 3, 1, 2}).to(torch::kFloat32).mul(scale).contiguous();
}

int greedy_action(const float* logits) {
  int best = 0;
  for (int a = 1; a < env::kActionCount; ++a)
    if (logits[a] > logits[best]) best = a;
  return best;
}

int sample_action(const float* logits, Rng& rng) {
  const float top = logits[greedy_action(logits)];
  double weights[env::kActionCount], total = 0.0;
  for (int a = 0; a < env::kActionCount; ++a) total += weights[a] = std::exp(static_cast<double>(logits[a] - top));
  double u = rng.uniform() * total;
  for (int a = 0; a < env::kActionCount - 1; ++a) {
    if (u < weights[a]) return a;
    u -= weights[a];
  }
  return env::kActionCount - 1;
}

void orthogonal_init(torch::nn::Module& module) {
  torch::NoGradGuard no_grad;
  for (auto& item : module.named_parameters()) {
    const std::string& name = item.key();
    torch::Tensor& p = item.value();
    if (name.size() >= 4 && name.compare(name.size() - 4, 4, "bias") == 0) {
      p.zero_();
    } else if (p.dim() >= 2) {
      torch::nn::init::orthogonal_(p);
    }
  }
}

PolicyNetImpl::PolicyNetImpl(const NetConfig& config) : config_(config) {
  namespace nn = torch::nn;
  const int c = config.conv_channels;
  encoder_ = register_module("encoder", nn::Sequential(nn::Conv2d(nn::Conv2dOptions(3, c, 3).stride(2).padding(1)), nn::ELU(),
                                                       nn::Conv2d(nn::Conv2dOptions(c, c, 3).stride(2).padding(1)), nn::ELU(),
                                                       nn::Conv2d(nn::Conv2dOptions(c, c, 3).stride(2).padding(1)), nn::ELU(),
                                                       nn::Flatten(), nn::Linear(c, config.hidden), nn::ReLU(),
                                                       nn::Linear(config.hidden, config.hidden), nn::ReLU()));
  core_ = register_module("core", nn::LSTMCell(config.hidden, config.hidden));
  policy_ = register_module("policy", nn::Linear(config.hidden, env::kActionCount));
  baseline_ = register_module("baseline", nn::Linear(config.hidden, 1));
  orthogonal_init(*this);
}

LstmState PolicyNetImpl::initial_state(int64_t batch) const {
  return {torch::zeros({batch, config_.hidden}), torch::zeros({batch, config_.hidden})};
}

torch::Tensor PolicyNetImpl::features(const torch::Tensor& views) { return encoder_->forward(view_planes(views, 1.0)); }

PolicyStep PolicyNetImpl::step(const torch::Tensor& views, const LstmState& state) {
  auto [h, c] = core_->forward(features(views), std::make_tuple(state.h, state.c));
  return {policy_->forward(h), baseline_->forward(h).squeeze(1), {h, c}};
}

PolicyUnroll PolicyNetImpl::unroll(const torch::Tensor& views, const torch::Tensor& ended, const LstmState& initial) {
  const int64_t steps = views.size(0), batch = views.size(1);
  // The encoder has no state: all views go through it as one batch.
  const torch::Tensor x = features(views.reshape({steps * batch, -1})).reshape({steps, batch, -1});
  torch::Tensor h = initial.h, c = initial.c;
  std::vector<torch::Tensor> outputs;
  outputs.reserve(steps);
  for (int64_t t = 0; t < steps; ++t) {
    if (t > 0) {
      const torch::Tensor keep = (1.0 - ended[t - 1]).unsqueeze(1);
      h = h * keep;
      c = c * keep;
    }
    std::tie(h, c) = core_->forward(x[t], std::make_tuple(h, c));
    outputs.push_back(h);
  }
  const torch::Tensor hs = torch::stack(outputs);
  return {policy_->forward(hs), baseline_->forward(hs).squeeze(2)};
}

}  // namespace haif::rl
