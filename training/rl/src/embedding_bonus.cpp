#include "embedding_bonus.hpp"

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
  if (method == Method::Icm) return std::make_shared<IcmBonus>(net, intrinsic);
  return nullptr;
}

}  // namespace haif::rl
