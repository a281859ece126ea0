#include "haif/models/egocentric_model.hpp"

#include "haif/core/error.hpp"
#include "haif/env/observation.hpp"
#include "ego_view_codec.hpp"

namespace haif::models {
torch::nn::Conv2d conv3x3(int in, int out, int stride) {
  return torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, 3).stride(stride).padding(1));
}

std::unique_ptr<EgoViewCodec> make_view_codec(const EgoModelConfig& config, torch::nn::Module& owner, EgoViewCodec::Activation act) {
  if (config.architecture == "tile") return make_tile_codec(config.channels, owner, std::move(act));
  return make_reference_codec(config.channels, owner, std::move(act));
}

torch::Tensor encode_actions(const std::vector<env::Action>& actions) {
  torch::Tensor out = torch::zeros({static_cast<int64_t>(actions.size()), kEgoActionSize});
  auto a = out.accessor<float, 2>();
  for (size_t i = 0; i < actions.size(); ++i) {
    switch (actions[i]) {
      case env::Action::Forward: a[i][0] = 1.0f; break;
      case env::Action::TurnRight: a[i][1] = 1.0f; break;
      case env::Action::TurnLeft: a[i][2] = 1.0f; break;
      case env::Action::NoOp: break;
    }
  }
  return out;
}

torch::Tensor images_to_model(const torch::Tensor& rgb_u8) {
  const int64_t d = rgb_u8.dim();
  if (d < 3 || rgb_u8.size(d - 1) != 3 || rgb_u8.size(d - 2) != env::kViewPixels || rgb_u8.size(d - 3) != env::kViewPixels) {
    throw Error("images_to_model: expected [..., 56, 56, 3] uint8 views");
  }
  return rgb_u8.to(torch::kFloat32).div_(255.0f).movedim(d - 1, d - 3).contiguous();
}

EgoState EgoState::index_select(const torch::Tensor& rows) const {
  return EgoState{s.index_select(0, rows), h.index_select(0, rows), c.index_select(0, rows)};
}

EgocentricModelImpl::EgocentricModelImpl(EgoModelConfig config) : config_(std::move(config)) {
  config_.validate();
  sigmoid_image_ = config_.image_output == "sigmoid";
  sigmoid_collision_ = config_.collision_output == "sigmoid";
  // Registration order is parameter order (checkpoints, optimizer state): prior, encoder,
  // posterior, decoder, collision head.
  lstm_ = register_module("lstm", torch::nn::LSTMCell(kEgoActionSize + config_.latent, config_.lstm_hidden));
  prior_mean_ = register_module("prior_mean", torch::nn::Linear(config_.lstm_hidden, config_.latent));
  prior_std_ = register_module("prior_std", torch::nn::Linear(config_.lstm_hidden, config_.latent));
  codec_ = make_view_codec(config_, *this, [slope = config_.leaky_slope](const torch::Tensor& x) { return torch::leaky_relu(x, slope); });
  const int64_t features = codec_->feature_size();
  post1_ = register_module("post1", torch::nn::Linear(config_.lstm_hidden + features, config_.posterior_hidden));
  post2_ = register_module("post2", torch::nn::Linear(config_.posterior_hidden, 2 * config_.latent));
  dec1_ = register_module("dec1", torch::nn::Linear(config_.latent, config_.decoder_hidden));
  dec2_ = register_module("dec2", torch::nn::Linear(config_.decoder_hidden, features));
  codec_->register_decoder(*this);
  coll1_ = register_module("coll1", torch::nn::Linear(config_.latent, config_.collision_hidden));
  coll2_ = register_module("coll2", torch::nn::Linear(config_.collision_hidden, config_.collision_hidden / 2));
  coll3_ = register_module("coll3", torch::nn::Linear(config_.collision_hidden / 2, 1));
}

EgocentricModelImpl::~EgocentricModelImpl() = default;

torch::Tensor EgocentricModelImpl::act(const torch::Tensor& x) const {
  return torch::leaky_relu(x, config_.leaky_slope);
}

EgoState EgocentricModelImpl::initial_state(int64_t batch) const {
  return EgoState{torch::zeros({batch, config_.latent}), torch::zeros({batch, config_.lstm_hidden}),
                  torch::zeros({batch, config_.lstm_hidden})};
}

DiagonalGaussian EgocentricModelImpl::prior_step(EgoState& state, const torch::Tensor& actions) {
  auto hc = lstm_->forward(torch::cat({actions, state.s}, -1), std::make_tuple(state.h, state.c));
  state.h = std::get<0>(hc);
  state.c = std::get<1>(hc);
  return DiagonalGaussian(prior_mean_->forward(state.h),
                          torch::softplus(prior_std_->forward(state.h)) + config_.min_std);
}

torch::Tensor EgocentricModelImpl::encode(const torch::Tensor& images) { return codec_->encode(images); }

DiagonalGaussian EgocentricModelImpl::posterior(const torch::Tensor& h, const torch::Tensor& features) {
  const torch::Tensor out = post2_->forward(act(post1_->forward(torch::cat({h, features}, -1))));
  const auto halves = out.chunk(2, -1);
  return DiagonalGaussian(halves[0], torch::softplus(halves[1]) + config_.min_std);
}

torch::Tensor EgocentricModelImpl::decode_image(const torch::Tensor& states) {
  const torch::Tensor x = codec_->decode(act(dec2_->forward(act(dec1_->forward(states)))));
  return sigmoid_image_ ? torch::sigmoid(x) : act(x);
}

torch::Tensor EgocentricModelImpl::collision_logits(const torch::Tensor& states) {
  // The reference's head has no activation between its linear layers (Identity).
  return coll3_->forward(coll2_->forward(coll1_->forward(states))).squeeze(-1);
}

torch::Tensor EgocentricModelImpl::collision_probability(const torch::Tensor& logits) const {
  return sigmoid_collision_ ? torch::sigmoid(logits) : torch::hardsigmoid(logits);
}

EgoSequenceOutput EgocentricModelImpl::observe(const torch::Tensor& actions, const torch::Tensor& images,
                                               const EgoState* start) {
  if (actions.dim() != 3 || images.dim() != 5 || actions.size(0) != images.size(0) || actions.size(1) != images.size(1)) {
    throw Error("EgocentricModel::observe: expected actions [B, T, 3] and images [B, T, 3, 56, 56]");
  }
  const int64_t batch = actions.size(0), steps = actions.size(1);
  const torch::Tensor features = encode(images.flatten(0, 1)).view({batch, steps, -1});
  EgoState state = start != nullptr ? *start : initial_state(batch);
  std::vector<torch::Tensor> prior_mean, prior_std, post_mean, post_std, states;
  for (int64_t t = 0; t < steps; ++t) {
    DiagonalGaussian prior = prior_step(state, actions.select(1, t));
    DiagonalGaussian post = posterior(state.h, features.select(1, t));
    state.s = post.sample();
    prior_mean.push_back(prior.mean);
    prior_std.push_back(prior.std);
    post_mean.push_back(post.mean);
    post_std.push_back(post.std);
    states.push_back(state.s);
  }
  EgoSequenceOutput out;
  out.prior = DiagonalGaussian(torch::stack(prior_mean, 1), torch::stack(prior_std, 1));
  out.posterior = DiagonalGaussian(torch::stack(post_mean, 1), torch::stack(post_std, 1));
  out.states = torch::stack(states, 1);
  const torch::Tensor flat = out.states.flatten(0, 1);
  out.images = decode_image(flat).view({batch, steps, 3, env::kViewPixels, env::kViewPixels});
  out.collision_logits = collision_logits(flat).view({batch, steps});
  out.collision_probs = collision_probability(out.collision_logits);
  out.final_state = state;
  return out;
}

EgocentricModelImpl::Rollout EgocentricModelImpl::imagine(const EgoState& start, const torch::Tensor& actions, bool use_mean) {
  if (actions.dim() != 3 || actions.size(0) != start.s.size(0)) throw Error("EgocentricModel::imagine: expected actions [B, T, 3]");
  const int64_t batch = actions.size(0), steps = actions.size(1);
  EgoState state = start;
  std::vector<torch::Tensor> states;
  for (int64_t t = 0; t < steps; ++t) {
    const DiagonalGaussian prior = prior_step(state, actions.select(1, t));
    state.s = use_mean ? prior.mean : prior.sample();
    states.push_back(state.s);
  }
  const torch::Tensor flat = torch::stack(states, 1).flatten(0, 1);
  Rollout out;
  out.images = decode_image(flat).view({batch, steps, 3, env::kViewPixels, env::kViewPixels});
  out.collision_logits = collision_logits(flat).view({batch, steps});
  return out;
}

torch::Tensor image_error(const torch::Tensor& predicted, const torch::Tensor& target) {
  return (predicted - target).pow(2).sum() / static_cast<double>(target.size(0) * target.size(1));
}

torch::Tensor collision_error(const EgocentricModelImpl& model, const torch::Tensor& logits, const torch::Tensor& target) {
  const torch::Tensor t = target.to(torch::kFloat32);
  const double scale = 1.0 / static_cast<double>(target.size(0) * target.size(1));
  if (model.config().collision_output == "sigmoid") {
    return torch::binary_cross_entropy_with_logits(logits, t, {}, {}, at::Reduction::Sum) * scale;
  }
  return torch::binary_cross_entropy(model.collision_probability(logits), t, {}, at::Reduction::Sum) * scale;
}

EgoLoss ego_loss(const EgocentricModel& model, const EgoSequenceOutput& out, const torch::Tensor& images,
                 const torch::Tensor& collisions, const EgoLossWeights& weights) {
  const double scale = 1.0 / static_cast<double>(images.size(0) * images.size(1));
  EgoLoss loss;
  loss.kl = out.posterior.kl(out.prior).sum() * scale;
  loss.image = image_error(out.images, images);
  loss.collision = collision_error(*model, out.collision_logits, collisions);
  loss.total = weights.kl * loss.kl + weights.image * loss.image + weights.collision * loss.collision;
  return loss;
}

}  // namespace haif::models
