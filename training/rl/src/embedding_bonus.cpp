#include "embedding_bonus.hpp"

#include <cmath>

#include "haif/env/types.hpp"
#include "policy_net.hpp"

namespace haif::rl {
namespace nn = torch::nn;

nn::Sequential state_embedding_net(int channels, int embedding) {
  return nn::Sequential(nn::Conv2d(nn::Conv2dOptions(3, channels, 3).stride(2).padding(1)), nn::ELU(),
                        nn::Conv2d(nn::Conv2dOptions(channels, channels, 3).stride(2).padding(1)), nn::ELU(),
                        nn::Conv2d(nn::Conv2dOptions(channels, embedding, 3).stride(2).padding(1)), nn::ELU(), nn::Flatten());
}

namespace {

constexpr double kInputScale = 1.0 / 255.0;

// sum over time of the batch mean: the C-BET code's compute_forward_dynamics_loss.
torch::Tensor sum_of_batch_means(const torch::Tensor& per_step) { return per_step.mean(1).sum(); }

}  // namespace

RndBonus::RndBonus(const NetConfig& net, const IntrinsicConfig& intrinsic) : loss_cost_(intrinsic.rnd_loss_cost) {
  target = register_module("target", state_embedding_net(net.conv_channels, net.embedding));
  predictor = register_module("predictor", state_embedding_net(net.conv_channels, net.embedding));
  orthogonal_init(*this);
  for (auto& p : target->parameters()) p.set_requires_grad(false);
}

std::pair<torch::Tensor, torch::Tensor> RndBonus::embed(const torch::Tensor& views) {
  const torch::Tensor x = view_planes(views, kInputScale);
  return {target->forward(x), predictor->forward(x)};
}

BonusOutput RndBonus::score(const Rollout& rollout) {
  const int64_t steps = rollout.next_views.size(0), batch = rollout.next_views.size(1);
  auto [fixed, predicted] = embed(rollout.next_views.reshape({steps * batch, -1}));
  const torch::Tensor error = (predicted - fixed.detach()).norm(2, 1).reshape({steps, batch});
  BonusOutput out;
  out.bonus = error.detach();
  out.loss = loss_cost_ * sum_of_batch_means(error);
  out.terms["rnd_loss"] = out.loss.item<double>();
  return out;
}

NoveldBonus::NoveldBonus(const NetConfig& net, const IntrinsicConfig& intrinsic)
    : RndBonus(net, intrinsic), scale_(intrinsic.noveld_scale), normalise_(intrinsic.normalise) {
  moments_ = register_buffer("bonus_moments", torch::zeros({3}, torch::kFloat64));
}

BonusOutput NoveldBonus::score(const Rollout& rollout) {
  BonusOutput out = RndBonus::score(rollout);  // e(s'), and the predictor's loss on s'
  const int64_t steps = rollout.next_views.size(0), batch = rollout.next_views.size(1);
  torch::NoGradGuard no_grad;
  auto [fixed, predicted] = embed(rollout.views.slice(0, 0, steps).reshape({steps * batch, -1}));
  const torch::Tensor before = (predicted - fixed).norm(2, 1).reshape({steps, batch});
  out.bonus = (out.bonus - scale_ * before).clamp_min(0.0) * rollout.first_visit;
  out.terms["first_visit_share"] = rollout.first_visit.mean().item<double>();
  if (normalise_) {
    // Chan et al.'s merge of the batch's moments into the running ones.
    const torch::Tensor b = out.bonus.to(torch::kFloat64);
    double* m = moments_.data_ptr<double>();
    const double n = static_cast<double>(b.numel()), batch_mean = b.mean().item<double>();
    const double batch_m2 = (b - batch_mean).pow(2).sum().item<double>();
    const double total = m[0] + n, delta = batch_mean - m[1];
    m[2] += batch_m2 + delta * delta * m[0] * n / total;
    m[1] += delta * n / total;
    m[0] = total;
    const double std = std::sqrt(m[2] / m[0]);
    if (std > 0.0) out.bonus = out.bonus / std;
    out.terms["bonus_std"] = std;
  }
  return out;
}

IcmBonus::IcmBonus(const NetConfig& net, const IntrinsicConfig& intrinsic)
    : forward_cost_(intrinsic.forward_loss_cost), inverse_cost_(intrinsic.inverse_loss_cost) {
  const int e = net.embedding;
  embedding = register_module("embedding", state_embedding_net(net.conv_channels, e));
  inverse = register_module("inverse", nn::Sequential(nn::Linear(2 * e, 256), nn::ReLU(), nn::Linear(256, env::kActionCount)));
  forward_model = register_module("forward", nn::Sequential(nn::Linear(e + env::kActionCount, 256), nn::ReLU(), nn::Linear(256, e)));
  orthogonal_init(*this);
}

BonusOutput IcmBonus::score(const Rollout& rollout) {
  const int64_t steps = rollout.next_views.size(0), batch = rollout.next_views.size(1);
  const torch::Tensor here = embedding->forward(view_planes(rollout.views.slice(0, 0, steps).reshape({steps * batch, -1}), kInputScale));
  const torch::Tensor next = embedding->forward(view_planes(rollout.next_views.reshape({steps * batch, -1}), kInputScale));
  const torch::Tensor actions = rollout.actions.reshape({-1});
  const torch::Tensor onehot = torch::one_hot(actions, env::kActionCount).to(torch::kFloat32);
  const torch::Tensor predicted = forward_model->forward(torch::cat({here, onehot}, 1));
  const torch::Tensor forward_error = (predicted - next).norm(2, 1).reshape({steps, batch});
  const torch::Tensor inverse_logits = inverse->forward(torch::cat({here, next}, 1));
  const torch::Tensor inverse_error = torch::nn::functional::cross_entropy(
      inverse_logits, actions, torch::nn::functional::CrossEntropyFuncOptions().reduction(torch::kNone)).reshape({steps, batch});
  BonusOutput out;
  out.bonus = forward_error.detach();
  const torch::Tensor forward_loss = forward_cost_ * sum_of_batch_means(forward_error);
  const torch::Tensor inverse_loss = inverse_cost_ * sum_of_batch_means(inverse_error);
  out.loss = forward_loss + inverse_loss;
  out.terms["forward_loss"] = forward_loss.item<double>();
  out.terms["inverse_loss"] = inverse_loss.item<double>();
  return out;
}

std::shared_ptr<EmbeddingBonus> make_embedding_bonus(Method method, const NetConfig& net, const IntrinsicConfig& intrinsic) {
  if (method == Method::Rnd) return std::make_shared<RndBonus>(net, intrinsic);
  if (method == Method::Noveld) return std::make_shared<NoveldBonus>(net, intrinsic);
  if (method == Method::Icm) return std::make_shared<IcmBonus>(net, intrinsic);
  return nullptr;
}

}  // namespace haif::rl
