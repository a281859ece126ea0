#pragma once
// The two learned intrinsic rewards, as the C-BET code's MiniGrid variants (RIDE's models.py):
// both embed views with StateEmbeddingNet (three 3x3 stride-2 convolutions of 32, 32 and
// `embedding` channels, ELU, on the codes divided by 255, a RIDE quirk kept here).
// - RND (Burda et al. 2018): a fixed random target and a trained predictor; bonus
//   ||f^(s') - f(s')||_2 (not squared), loss rnd_loss_cost * sum_t mean_b of the same norm.
// - ICM (Pathak et al. 2017): an embedding phi, an inverse model [phi(s), phi(s')] -> 256 -> |A|
//   and a forward model [phi(s), onehot(a)] -> 256 -> phi(s'); bonus ||phi^(s') - phi(s')||_2,
//   loss forward_loss_cost * sum_t mean_b of that norm + inverse_loss_cost * sum_t mean_b of
//   the inverse model's cross-entropy.
// - NovelD (Zhang et al. 2021) with its episodic count: RND's networks and loss; bonus
//   max(e(s') - alpha e(s), 0) * [N_e(s') = 1], e the RND error, N_e the count of the next view's
//   147 bytes in this episode (Rollout::first_visit), alpha intrinsic.noveld_scale (0.5, as the
//   NovelD code's scale_fac).
// - E3B (Henaff et al. 2022): an embedding phi trained by ICM's inverse model alone; bonus
//   phi(s')^T C^-1 phi(s'), C = ridge I + the sum of phi phi^T over the views of this episode so
//   far (its first view included), kept per environment as its inverse with rank-one
//   (Sherman-Morrison) updates and reset when the episode ends, as the E3B code's act().
#include <memory>

#include <torch/torch.h>

#include "haif/rl/rl_config.hpp"
#include "rollout.hpp"

namespace haif::rl {

struct BonusOutput {
  torch::Tensor bonus;  // [T, N], no gradient, before the method's coefficient
  torch::Tensor loss;   // scalar, with gradients into the module
  nlohmann::json terms = nlohmann::json::object();
};

class EmbeddingBonus : public torch::nn::Module {
 public:
  virtual BonusOutput score(const Rollout& rollout) = 0;
  // The parameters its optimizer trains (RND: the predictor only).
  virtual std::vector<torch::Tensor> trained_parameters() = 0;
};

torch::nn::Sequential state_embedding_net(int channels, int embedding);

class RndBonus : public EmbeddingBonus {
 public:
  RndBonus(const NetConfig& net, const IntrinsicConfig& intrinsic);
  BonusOutput score(const Rollout& rollout) override;
  std::vector<torch::Tensor> trained_parameters() override { return predictor->parameters(); }
  // Both embeddings of [B, 147] views, for tests.
  std::pair<torch::Tensor, torch::Tensor> embed(const torch::Tensor& views);

  torch::nn::Sequential target{nullptr}, predictor{nullptr};

 private:
  double loss_cost_;
};

// The running standard deviation of every bonus scored, kept in a module buffer (count, mean,
// sum of squared deviations) so that a checkpoint keeps it and a resumed run divides by what
// the straight run would. Returns the bonus divided by it (unchanged while it is 0).
torch::Tensor normalise_by_running_std(torch::Tensor& moments, const torch::Tensor& bonus, nlohmann::json& terms);

class NoveldBonus : public RndBonus {
 public:
  NoveldBonus(const NetConfig& net, const IntrinsicConfig& intrinsic);
  BonusOutput score(const Rollout& rollout) override;

 private:
  double scale_;
  bool normalise_;
  torch::Tensor moments_;  // normalise_by_running_std's
};

class IcmBonus : public EmbeddingBonus {
 public:
  IcmBonus(const NetConfig& net, const IntrinsicConfig& intrinsic);
  BonusOutput score(const Rollout& rollout) override;
  std::vector<torch::Tensor> trained_parameters() override { return parameters(); }

  torch::nn::Sequential embedding{nullptr}, inverse{nullptr}, forward_model{nullptr};

 private:
  double forward_cost_, inverse_cost_;
};

class E3bBonus : public EmbeddingBonus {
 public:
  // `envs`: one covariance per environment of the learner.
  E3bBonus(const NetConfig& net, const IntrinsicConfig& intrinsic, int envs);
  BonusOutput score(const Rollout& rollout) override;
  std::vector<torch::Tensor> trained_parameters() override { return parameters(); }

  torch::nn::Sequential embedding{nullptr}, inverse{nullptr};

 private:
  // Adds phi [N, e] to the covariance of the environments where `where` [N] is 1 and returns
  // phi^T C^-1 phi [N] before the update (0 elsewhere).
  torch::Tensor observe(const torch::Tensor& phi, const torch::Tensor& where);
  void reset_covariance(const torch::Tensor& where);

  double inverse_cost_, ridge_;
  bool normalise_;
  // [N, e, e] float64: each environment's C^-1 for its running episode; and [N]: 1 where that
  // episode's first view is not in it yet (every env before the first score()). Buffers, so a
  // checkpoint carries the episodes on.
  torch::Tensor inverse_covariance_, awaiting_first_view_;
  torch::Tensor fresh_inverse_;  // I / ridge, what a reset episode's C^-1 starts from
  torch::Tensor moments_;
};

// The module of `config.method` (RND, ICM, NovelD, E3B), or null for the count-based ones.
std::shared_ptr<EmbeddingBonus> make_embedding_bonus(const RlConfig& config);

}  // namespace haif::rl
