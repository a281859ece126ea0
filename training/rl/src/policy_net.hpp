#pragma once
// The actor-critic network: the C-BET code's MiniGrid PolicyNet, narrowed (docs/RL_BASELINES.md):
// the raw 7x7x3 symbolic codes as floats -> three 3x3 stride-2 convolutions (ELU) -> FC hidden
// -> FC hidden (ReLU) -> one LSTM cell -> policy logits (4 actions) and baseline. Orthogonal
// initialisation, zero biases.
#include <torch/torch.h>

#include "haif/core/rng.hpp"
#include "haif/rl/rl_config.hpp"

namespace haif::rl {

struct LstmState {
  torch::Tensor h, c;  // [B, hidden]
};

struct PolicyStep {
  torch::Tensor logits;    // [B, 4]
  torch::Tensor baseline;  // [B]
  LstmState state;
};

struct PolicyUnroll {
  torch::Tensor logits;    // [T + 1, B, 4]
  torch::Tensor baseline;  // [T + 1, B]
};

class PolicyNetImpl : public torch::nn::Module {
 public:
  explicit PolicyNetImpl(const NetConfig& config);
  const NetConfig& config() const { return config_; }
  LstmState initial_state(int64_t batch) const;
  // views: [B, 147] uint8, the symbolic observation.
  PolicyStep step(const torch::Tensor& views, const LstmState& state);
  // views: [T + 1, B, 147]; ended: [T, B] float, 1 where the episode ended at step t, so that
  // the state is cleared before view t + 1. Gradients flow through the whole unroll.
  PolicyUnroll unroll(const torch::Tensor& views, const torch::Tensor& ended, const LstmState& initial);

 private:
  torch::Tensor features(const torch::Tensor& views);  // [B, 147] -> [B, hidden]

  NetConfig config_;
  torch::nn::Sequential encoder_{nullptr};
  torch::nn::LSTMCell core_{nullptr};
  torch::nn::Linear policy_{nullptr}, baseline_{nullptr};
};
TORCH_MODULE(PolicyNet);

// Orthogonal weights, zero biases, for every Linear, Conv2d and LSTM cell below `module`.
void orthogonal_init(torch::nn::Module& module);

// An action from 4 logits: a sample of their softmax drawn with haif's RNG (the same draws on
// every platform), or their argmax (the first of equals).
int sample_action(const float* logits, Rng& rng);
int greedy_action(const float* logits);

// [B, 147] uint8 views -> [B, 3, 7, 7] float channels for a convolution.
torch::Tensor view_planes(const torch::Tensor& views, double scale);

}  // namespace haif::rl
