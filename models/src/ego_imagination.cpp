#include "haif/models/ego_imagination.hpp"

#include <cmath>

#include <ATen/CPUGeneratorImpl.h>

#include "haif/core/error.hpp"
#include "haif/env/observation.hpp"
#include "haif/models/checkpoint.hpp"
#include "haif/models/egocentric_model.hpp"

namespace haif::models {
namespace {

// Pixels the K samples agree on exactly would have -inf entropy; this floor keeps it finite.
constexpr double kPixelVarianceFloor = 1e-6;

}  // namespace

int Imagination::first_collision(int policy, int length, float threshold) const {
  for (int t = 0; t < length && t < steps; ++t) {
    if (collision(policy, t) > threshold) return t;
  }
  return length;
}

struct EgoImaginer::Impl {
  // Imagining changes no weights; mutable lets the const imagine() call the module's forward.
  mutable EgocentricModel model{nullptr};
  int samples = 0;
  mutable at::Generator generator;
  EgoState state;
  DiagonalGaussian belief;  // [K, latent] posterior of the last digested step

  Impl(EgocentricModel m, int k, std::uint64_t seed)
      : model(std::move(m)), samples(k), generator(at::detail::createCPUGenerator(seed)) {
    if (samples < 1 || samples > 1024) throw UsageError("egocentric imagination: samples must be in 1..1024");
    // Saturated LSTM gates and mostly-black views produce denormal floats, which x86 handles
    // slowly: flushing them cut the 48x8x5 imagination from ~21 to ~17 ms on one thread.
    at::globalContext().setFlushDenormal(true);
    model->eval();
    reset();
  }

  torch::Tensor noise(int64_t rows) const {
    return torch::randn({rows, model->config().latent}, generator, torch::TensorOptions().dtype(torch::kFloat32));
  }

  void reset() {
    torch::InferenceMode guard;
    state = model->initial_state(samples);
    belief = DiagonalGaussian(torch::zeros({samples, model->config().latent}), torch::ones({samples, model->config().latent}));
  }
};

EgoImaginer::EgoImaginer(const std::string& checkpoint_path, int samples, std::uint64_t seed) {
  EgoCheckpoint checkpoint = load_checkpoint<models::EgocentricModel>(checkpoint_path);
  impl_ = std::make_unique<Impl>(checkpoint.model, samples, seed);
}

EgoImaginer::EgoImaginer(std::shared_ptr<EgocentricModelImpl> model, int samples, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(EgocentricModel(std::move(model)), samples, seed)) {}

EgoImaginer::~EgoImaginer() = default;
EgoImaginer::EgoImaginer(EgoImaginer&&) noexcept = default;
EgoImaginer& EgoImaginer::operator=(EgoImaginer&&) noexcept = default;

int EgoImaginer::samples() const { return impl_->samples; }
int EgoImaginer::latent_size() const { return impl_->model->config().latent; }

void EgoImaginer::reset() { impl_->reset(); }

float EgoImaginer::digest(env::Action action, const std::uint8_t* rgb) {
  torch::InferenceMode guard;
  Impl& m = *impl_;
  const int64_t k = m.samples;
  const torch::Tensor actions = encode_actions({action}).expand({k, kEgoActionSize});
  const torch::Tensor view = torch::from_blob(const_cast<std::uint8_t*>(rgb), {1, env::kViewPixels, env::kViewPixels, 3}, torch::kUInt8);
  const torch::Tensor features = m.model->encode(images_to_model(view)).expand({k, -1});
  const DiagonalGaussian prior = m.model->prior_step(m.state, actions);
  m.belief = m.model->posterior(m.state.h, features);
  m.state.s = m.belief.sample(m.noise(k));
  return m.belief.kl(prior).mean().item<float>();
}

Imagination EgoImaginer::imagine(const std::vector<std::vector<env::Action>>& policies, bool with_views) const {
  torch::InferenceMode guard;
  const Impl& m = *impl_;
  Imagination out;
  out.policies = static_cast<int>(policies.size());
  out.samples = m.samples;
  out.has_views = with_views;
  for (const auto& p : policies) out.steps = std::max(out.steps, static_cast<int>(p.size()));
  if (out.policies == 0 || out.steps == 0) return out;
  const int64_t P = out.policies, K = m.samples, T = out.steps, L = m.model->config().latent;
  const int64_t cells = P * T;
  out.collision_probability.assign(cells, 0.0f);
  out.info_gain.assign(cells, 0.0f);
  if (with_views) {
    out.view_entropy.assign(cells, 0.0f);
    out.views.assign(static_cast<size_t>(cells) * env::kViewBytes, 0.0f);
  }

  // Rows are policy-major: row p * K + k is sample k of policy p.
  EgoState state = m.state.index_select(torch::arange(P * K, torch::kLong).remainder(K));
  const DiagonalGaussian belief = m.belief.moment_match(0);  // [K, L] -> [L]
  const DiagonalGaussian belief_rows(belief.mean.expand({P, L}), belief.std.expand({P, L}));
  std::vector<env::Action> step_actions(P * K);
  const double kl_scale = 1.0 / (2.0 * static_cast<double>(L));
  for (int64_t t = 0; t < T; ++t) {
    for (int64_t p = 0; p < P; ++p) {
      const env::Action a = t < static_cast<int64_t>(policies[p].size()) ? policies[p][t] : env::Action::NoOp;
      for (int64_t k = 0; k < K; ++k) step_actions[p * K + k] = a;
    }
    const DiagonalGaussian prior = m.model->prior_step(state, encode_actions(step_actions));
    state.s = prior.sample(m.noise(P * K));
    const torch::Tensor collision =
        m.model->collision_probability(m.model->collision_logits(state.s)).view({P, K}).mean(1).contiguous();
    const DiagonalGaussian per_policy(prior.mean.view({P, K, L}), prior.std.view({P, K, L}));
    const torch::Tensor gain = (per_policy.moment_match(1).kl(belief_rows) * kl_scale).contiguous();
    torch::Tensor entropy, mean_view;
    if (with_views) {
      const torch::Tensor views = m.model->decode_image(state.s).view({P, K, 3, env::kViewPixels, env::kViewPixels});
      // Tensor::var along the sample axis takes ~90 ms here for 48 policies; the explicit form ~2 ms.
      const torch::Tensor mean = views.mean(1);
      const torch::Tensor variance = (views - mean.unsqueeze(1)).pow(2).mean(1).clamp_min(kPixelVarianceFloor);
      entropy = (0.5 * (2.0 * M_PI * M_E * variance).log()).flatten(1).mean(1).contiguous();
      mean_view = mean.permute({0, 2, 3, 1}).contiguous();
    }
    const float* c = collision.data_ptr<float>();
    const float* g = gain.data_ptr<float>();
    for (int64_t p = 0; p < P; ++p) {
      if (t >= static_cast<int64_t>(policies[p].size())) continue;
      const size_t cell = static_cast<size_t>(p * T + t);
      out.collision_probability[cell] = c[p];
      out.info_gain[cell] = g[p];
      if (with_views) {
        out.view_entropy[cell] = entropy.data_ptr<float>()[p];
        const float* v = mean_view.data_ptr<float>() + p * env::kViewBytes;
        std::copy(v, v + env::kViewBytes, out.views.begin() + static_cast<std::ptrdiff_t>(cell) * env::kViewBytes);
      }
    }
  }
  return out;
}

}  // namespace haif::models
