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

// [n, 147] views -> [n, e] through a StateEmbeddingNet.
torch::Tensor embed_views(nn::Sequential& embedding, const torch::Tensor& views, int64_t n) {
  return embedding->forward(view_planes(views.reshape({n, -1}), kInputScale));
}

// ICM's and E3B's inverse model: [phi(s), phi(s')] -> 256 -> |A|.
nn::Sequential inverse_model(int embedding) {
  return nn::Sequential(nn::Linear(2 * embedding, 256), nn::ReLU(), nn::Linear(256, env::kActionCount));
}

// The inverse model's cross-entropy on each step's action, [steps, batch].
torch::Tensor inverse_errors(nn::Sequential& inverse, const torch::Tensor& here, const torch::Tensor& next, const torch::Tensor& actions,
                             int64_t steps, int64_t batch) {
  const torch::Tensor logits = inverse->forward(torch::cat({here, next}, 1));
  return torch::nn::functional::cross_entropy(logits, actions, torch::nn::functional::CrossEntropyFuncOptions().reduction(torch::kNone))
      .reshape({steps, batch});
}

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

torch::Tensor normalise_by_running_std(torch::Tensor& moments, const torch::Tensor& bonus, nlohmann::json& terms) {
  // Chan et al.'s merge of the batch's moments into the running ones.
  const torch::Tensor b = bonus.to(torch::kFloat64);
  double* m = moments.data_ptr<double>();
  const double n = static_cast<double>(b.numel()), batch_mean = b.mean().item<double>();
  const double batch_m2 = (b - batch_mean).pow(2).sum().item<double>();
  const double total = m[0] + n, delta = batch_mean - m[1];
  m[2] += batch_m2 + delta * delta * m[0] * n / total;
  m[1] += delta * n / total;
  m[0] = total;
  const double std = std::sqrt(m[2] / m[0]);
  terms["bonus_std"] = std;
  return std > 0.0 ? bonus / std : bonus;
}

BonusOutput NoveldBonus::score(const Rollout& rollout) {
  BonusOutput out = RndBonus::score(rollout);  // e(s'), and the predictor's loss on s'
  const int64_t steps = rollout.next_views.size(0), batch = rollout.next_views.size(1);
  torch::NoGradGuard no_grad;
  auto [fixed, predicted] = embed(rollout.views.slice(0, 0, steps).reshape({steps * batch, -1}));
  const torch::Tensor before = (predicted - fixed).norm(2, 1).reshape({steps, batch});
  out.bonus = (out.bonus - scale_ * before).clamp_min(0.0) * rollout.first_visit;
  out.terms["first_visit_share"] = rollout.first_visit.mean().item<double>();
  if (normalise_) out.bonus = normalise_by_running_std(moments_, out.bonus, out.terms);
  return out;
}

IcmBonus::IcmBonus(const NetConfig& net, const IntrinsicConfig& intrinsic)
    : forward_cost_(intrinsic.forward_loss_cost), inverse_cost_(intrinsic.inverse_loss_cost) {
  const int e = net.embedding;
  embedding = register_module("embedding", state_embedding_net(net.conv_channels, e));
  inverse = register_module("inverse", inverse_model(e));
  forward_model = register_module("forward", nn::Sequential(nn::Linear(e + env::kActionCount, 256), nn::ReLU(), nn::Linear(256, e)));
  orthogonal_init(*this);
}

BonusOutput IcmBonus::score(const Rollout& rollout) {
  const int64_t steps = rollout.next_views.size(0), batch = rollout.next_views.size(1);
  const torch::Tensor here = embed_views(embedding, rollout.views.slice(0, 0, steps), steps * batch);
  const torch::Tensor next = embed_views(embedding, rollout.next_views, steps * batch);
  const torch::Tensor actions = rollout.actions.reshape({-1});
  const torch::Tensor onehot = torch::one_hot(actions, env::kActionCount).to(torch::kFloat32);
  const torch::Tensor predicted = forward_model->forward(torch::cat({here, onehot}, 1));
  const torch::Tensor forward_error = (predicted - next).norm(2, 1).reshape({steps, batch});
  const torch::Tensor inverse_error = inverse_errors(inverse, here, next, actions, steps, batch);
  BonusOutput out;
  out.bonus = forward_error.detach();
  const torch::Tensor forward_loss = forward_cost_ * sum_of_batch_means(forward_error);
  const torch::Tensor inverse_loss = inverse_cost_ * sum_of_batch_means(inverse_error);
  out.loss = forward_loss + inverse_loss;
  out.terms["forward_loss"] = forward_loss.item<double>();
  out.terms["inverse_loss"] = inverse_loss.item<double>();
  return out;
}

E3bBonus::E3bBonus(const NetConfig& net, const IntrinsicConfig& intrinsic, int envs)
    : inverse_cost_(intrinsic.inverse_loss_cost), ridge_(intrinsic.ridge), normalise_(intrinsic.normalise) {
  const int e = net.embedding;
  embedding = register_module("embedding", state_embedding_net(net.conv_channels, e));
  inverse = register_module("inverse", inverse_model(e));
  orthogonal_init(*this);
  fresh_inverse_ = torch::eye(e, torch::kFloat64) / ridge_;
  inverse_covariance_ = register_buffer("inverse_covariance", torch::zeros({envs, e, e}, torch::kFloat64));
  awaiting_first_view_ = register_buffer("awaiting_first_view", torch::ones({envs}, torch::kFloat64));
  reset_covariance(awaiting_first_view_);
  moments_ = register_buffer("bonus_moments", torch::zeros({3}, torch::kFloat64));
}

void E3bBonus::reset_covariance(const torch::Tensor& where) {
  const torch::Tensor mask = where.reshape({-1, 1, 1}) > 0.5;
  inverse_covariance_.copy_(torch::where(mask, fresh_inverse_.expand_as(inverse_covariance_), inverse_covariance_));
}

torch::Tensor E3bBonus::observe(const torch::Tensor& phi, const torch::Tensor& where) {
  const torch::Tensor h = phi.to(torch::kFloat64).unsqueeze(2);               // [N, e, 1]
  const torch::Tensor u = torch::bmm(inverse_covariance_, h);                 // C^-1 phi
  const torch::Tensor b = torch::bmm(h.transpose(1, 2), u).reshape({-1});     // phi^T C^-1 phi
  const torch::Tensor step = (where / (1.0 + b)).reshape({-1, 1, 1});
  inverse_covariance_.sub_(step * torch::bmm(u, u.transpose(1, 2)));
  return b * where;
}

BonusOutput E3bBonus::score(const Rollout& rollout) {
  const int64_t steps = rollout.next_views.size(0), batch = rollout.next_views.size(1);
  // Every view of the unroll, the last included: views[t + 1] starts the episode after an end at t.
  const torch::Tensor views = embed_views(embedding, rollout.views, (steps + 1) * batch);
  const torch::Tensor next = embed_views(embedding, rollout.next_views, steps * batch);
  const torch::Tensor inverse_error = inverse_errors(inverse, views.slice(0, 0, steps * batch), next, rollout.actions.reshape({-1}), steps, batch);
  BonusOutput out;
  out.loss = inverse_cost_ * sum_of_batch_means(inverse_error);
  out.terms["inverse_loss"] = out.loss.item<double>();
  torch::NoGradGuard no_grad;
  const torch::Tensor start_views = views.detach().reshape({steps + 1, batch, -1}), next_views = next.detach().reshape({steps, batch, -1});
  observe(start_views[0], awaiting_first_view_);
  awaiting_first_view_.zero_();
  const torch::Tensor everywhere = torch::ones({batch}, torch::kFloat64);
  torch::Tensor bonus = torch::empty({steps, batch}, torch::kFloat64);
  for (int64_t t = 0; t < steps; ++t) {
    bonus[t] = observe(next_views[t], everywhere);
    // An ended episode's covariance starts over from the next episode's first view (most steps
    // end no episode, and then there is nothing to do).
    if (!rollout.ended[t].any().item<bool>()) continue;
    const torch::Tensor ended = rollout.ended[t].to(torch::kFloat64);
    reset_covariance(ended);
    observe(start_views[t + 1], ended);
  }
  out.bonus = bonus.to(torch::kFloat32);
  out.terms["elliptical_bonus"] = out.bonus.mean().item<double>();
  if (normalise_) out.bonus = normalise_by_running_std(moments_, out.bonus, out.terms);
  return out;
}

std::shared_ptr<EmbeddingBonus> make_embedding_bonus(const RlConfig& config) {
  const NetConfig& net = config.net;
  const IntrinsicConfig& intrinsic = config.intrinsic;
  switch (config.method) {
    case Method::Rnd: return std::make_shared<RndBonus>(net, intrinsic);
    case Method::Noveld: return std::make_shared<NoveldBonus>(net, intrinsic);
    case Method::Icm: return std::make_shared<IcmBonus>(net, intrinsic);
    case Method::E3b: return std::make_shared<E3bBonus>(net, intrinsic, config.learner.envs);
    case Method::Count:
    case Method::Cbet: return nullptr;
  }
  return nullptr;
}

}  // namespace haif::rl
