#pragma once
// The egocentric model (REFERENCE.md §3): a recurrent state-space model of the agent's own view.
// Prior p(s_t | s_{t-1}, a_t) is an LSTMCell; posterior q(s_t | h_t, o_t) reads the 56x56 view
// through three stride-2 convolutions; from s_t it decodes the view and P(collision of a_t).
// Images are float [.., 3, 56, 56] in [0, 1]; actions are one-hot [F, R, L] (NoOp = zeros).
#include <memory>
#include <vector>

#include <torch/torch.h>

#include "haif/env/types.hpp"
#include "haif/models/ego_config.hpp"
#include "haif/models/gaussian.hpp"

namespace haif::models {

inline constexpr int kEgoActionSize = 3;
class EgoViewCodec;

// One-hot [F, R, L] rows of the reference's model code; NoOp encodes as all zeros.
torch::Tensor encode_actions(const std::vector<env::Action>& actions);
// uint8 [..., 56, 56, 3] (the environment's layout) to float [..., 3, 56, 56] in [0, 1].
torch::Tensor images_to_model(const torch::Tensor& rgb_u8);

// Recurrent state of a batch of B rollouts.
struct EgoState {
  torch::Tensor s;  // [B, latent]
  torch::Tensor h;  // [B, lstm_hidden]
  torch::Tensor c;  // [B, lstm_hidden]
  EgoState index_select(const torch::Tensor& rows) const;
};

// A filtered sequence: every tensor is [B, T, ...].
struct EgoSequenceOutput {
  DiagonalGaussian prior;
  DiagonalGaussian posterior;
  torch::Tensor states;
  torch::Tensor images;             // reconstructions, [B, T, 3, 56, 56]
  torch::Tensor collision_logits;   // pre-activation, [B, T]
  torch::Tensor collision_probs;    // [B, T]
  EgoState final_state;
};

class EgocentricModelImpl : public torch::nn::Module {
 public:
  explicit EgocentricModelImpl(EgoModelConfig config = {});
  ~EgocentricModelImpl() override;

  const EgoModelConfig& config() const { return config_; }
  EgoState initial_state(int64_t batch) const;

  // Prior step: advances h, c with (a_t, s_{t-1}); returns p(s_t).
  DiagonalGaussian prior_step(EgoState& state, const torch::Tensor& actions);
  // Posterior from the LSTM output and encoder features of o_t.
  DiagonalGaussian posterior(const torch::Tensor& h, const torch::Tensor& features);
  torch::Tensor encode(const torch::Tensor& images);  // [N, 3, 56, 56] -> [N, features]
  torch::Tensor decode_image(const torch::Tensor& states);
  torch::Tensor collision_logits(const torch::Tensor& states);
  torch::Tensor collision_probability(const torch::Tensor& logits) const;

  // Filters actions [B, T, 3] and images [B, T, 3, 56, 56] from `start` (zeros when undefined
  // fields): the training forward pass. The encoder and decoders run once on all B*T frames.
  EgoSequenceOutput observe(const torch::Tensor& actions, const torch::Tensor& images, const EgoState* start = nullptr);

  // Open-loop rollout of the prior from `start` under actions [B, T, 3]: no views are read. With
  // `use_mean`, each step takes the prior mean instead of a (reparameterised) sample.
  struct Rollout {
    torch::Tensor images;            // [B, T, 3, 56, 56]
    torch::Tensor collision_logits;  // [B, T]
  };
  Rollout imagine(const EgoState& start, const torch::Tensor& actions, bool use_mean);

 private:
  torch::Tensor act(const torch::Tensor& x) const;

  EgoModelConfig config_;
  bool sigmoid_image_ = false;      // config_.image_output, decided once
  bool sigmoid_collision_ = false;  // config_.collision_output, decided once
  std::unique_ptr<EgoViewCodec> codec_;  // the architecture's encoder and decoder
  torch::nn::LSTMCell lstm_{nullptr};
  torch::nn::Linear prior_mean_{nullptr}, prior_std_{nullptr};
  torch::nn::Linear post1_{nullptr}, post2_{nullptr};
  torch::nn::Linear dec1_{nullptr}, dec2_{nullptr};
  torch::nn::Linear coll1_{nullptr}, coll2_{nullptr}, coll3_{nullptr};
};
TORCH_MODULE(EgocentricModel);

// Per-term training loss of REFERENCE.md §2.4: each term summed over time and elements, divided
// by batch size and sequence length, then weighted.
struct EgoLossWeights {
  double kl = 1.0;
  double image = 1.0;
  double collision = 1.0;
};
struct EgoLoss {
  torch::Tensor total;
  torch::Tensor kl, image, collision;  // unweighted, scalar
};
// Squared error summed over pixels and BCE summed over steps, divided by B * T.
torch::Tensor image_error(const torch::Tensor& predicted, const torch::Tensor& target);
torch::Tensor collision_error(const EgocentricModelImpl& model, const torch::Tensor& logits, const torch::Tensor& target);
EgoLoss ego_loss(const EgocentricModel& model, const EgoSequenceOutput& out, const torch::Tensor& images,
                 const torch::Tensor& collisions, const EgoLossWeights& weights);

}  // namespace haif::models
