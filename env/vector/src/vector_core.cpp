#include "haif/vector_env/vector_core.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "haif/core/error.hpp"
#include "haif/env/render.hpp"
#include "haif/env/view_update.hpp"

namespace haif::vector_env {
namespace {

// The view the symbolic observation shows. The envs run in symbolic-only mode, so that the RGB
// view is rendered straight into the output array instead of rendered and copied. The symbolic
// encoding is lossless for rendering: a visible cell shows its (object, colour, state), an
// invisible one (0, 0, 0), which no visible cell has (the agent's own cell reads (1, 0, 0)).
env::EgoView view_from_symbolic(const std::uint8_t* symbolic) {
  env::EgoView view;
  for (int i = 0; i < env::kViewTiles; ++i)
    for (int j = 0; j < env::kViewTiles; ++j) {
      const std::uint8_t* c = symbolic + (i * env::kViewTiles + j) * 3;
      if ((c[0] | c[1] | c[2]) == 0) continue;
      const int index = env::EgoView::index(i, j);
      view.codes[index] = env::cell_code(env::Cell{static_cast<env::Object>(c[0]), static_cast<env::Colour>(c[1]), c[2]});
      view.visible_bits |= 1ull << index;
    }
  return view;
}

std::shared_ptr<const EnvSpec> symbolic_only(const std::shared_ptr<const EnvSpec>& spec) {
  auto copy = std::make_shared<EnvSpec>(*spec);
  copy->observation = ObservationKind::Symbolic;
  return copy;
}

}  // namespace

VectorCore::VectorCore(std::shared_ptr<const EnvSpec> spec, int n, std::uint64_t seed, int threads)
    : kind_(spec->observation), perturb_(spec->perturb), pool_(threads) {
  if (n < 1) throw UsageError("n: expected at least 1 environment, got " + std::to_string(n));
  if (kind_ != ObservationKind::Symbolic) env::TileAtlas::view_atlas();  // built once, before the threads race for it
  const auto env_spec = symbolic_only(spec);
  envs_.reserve(n);
  for (int i = 0; i < n; ++i) envs_.emplace_back(env_spec, seed + static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(n));
  episode_return_.assign(n, 0.0);
  signals_.assign(n, Signals{});
  drawn_.assign(n, env::DrawnView{});
  perturbed_.resize(static_cast<std::size_t>(n));
}

void VectorCore::start_episode(int i) {
  if (!perturb_.active()) return;
  perturbed_[i].emplace(perturb_, perturb::perturbation_seed(envs_[i].seed()));
  perturbed_[i]->next(envs_[i].environment().observation());
}

void VectorCore::after_step(int i) {
  if (perturbed_[i]) perturbed_[i]->next(envs_[i].environment().observation());
}

const env::Observation& VectorCore::seen(int i) const {
  return perturbed_[i] ? perturbed_[i]->current() : envs_[i].environment().observation();
}

void VectorCore::write_observation(int i, const VectorBuffers& out, bool final_slot) {
  const env::Observation& obs = seen(i);
  std::uint8_t* rgb = final_slot ? out.final_rgb : out.rgb;
  std::uint8_t* symbolic = final_slot ? out.final_symbolic : out.symbolic;
  if (rgb != nullptr) {
    // The final slot is written only when an episode ends: rendered whole.
    const env::EgoView view = view_from_symbolic(obs.symbolic.data());
    std::uint8_t* row = rgb + static_cast<std::size_t>(i) * env::kViewBytes;
    if (perturbed_[i]) {
      // The envs render no RGB of their own: the clean view is drawn whole here and perturbed as
      // the frame the perturbation counted last.
      env::render_view(view, row);
      perturbed_[i]->view().apply(perturbed_[i]->frames() - 1, row);
    } else if (final_slot) {
      env::render_view(view, row);
    } else {
      env::render_view_update(view, drawn_[i], row);
    }
  }
  if (symbolic != nullptr) {
    std::memcpy(symbolic + static_cast<std::size_t>(i) * env::kSymbolicBytes, obs.symbolic.data(), env::kSymbolicBytes);
  }
}

void VectorCore::record_signals(int i) {
  const env::Observation& obs = seen(i);
  Signals& signals = signals_[i];
  signals.collision = obs.collision;
  signals.odometry[0] = obs.odometry.x;
  signals.odometry[1] = obs.odometry.y;
  signals.odometry[2] = obs.odometry.heading;
  signals.motion[0] = obs.motion.forward;
  signals.motion[1] = obs.motion.turn;
  signals.step = obs.step;
  signals.seed = envs_[i].seed();
}

void VectorCore::publish_signals(int begin, int end, const VectorBuffers& out) const {
  for (int i = begin; i < end; ++i) {
    const Signals& signals = signals_[i];
    out.reward[i] = signals.reward;
    out.terminated[i] = signals.terminated;
    out.truncated[i] = signals.truncated;
    out.has_final[i] = signals.has_final;
    if (signals.has_final) {
      out.final_episode_return[i] = signals.final_episode_return;
      out.final_episode_length[i] = signals.final_episode_length;
    }
    out.collision[i] = signals.collision;
    std::copy(signals.odometry, signals.odometry + 3, out.odometry + 3 * i);
    std::copy(signals.motion, signals.motion + 2, out.motion + 2 * i);
    out.step[i] = signals.step;
    out.seed[i] = signals.seed;
  }
}

void VectorCore::reset(std::optional<std::uint64_t> seed, const VectorBuffers& out) {
  pool_.parallel_for(size(), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      envs_[i].reset(seed ? std::optional<std::uint64_t>(*seed + static_cast<std::uint64_t>(i)) : std::nullopt);
      start_episode(i);
      episode_return_[i] = 0.0;
      signals_[i] = Signals{};
      write_observation(i, out, false);
      record_signals(i);
    }
    publish_signals(begin, end, out);
  });
}

void VectorCore::step(const std::int64_t* actions, const VectorBuffers& out) {
  pool_.parallel_for(size(), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const StepOutcome outcome = envs_[i].step(static_cast<int>(actions[i]));
      after_step(i);
      Signals& signals = signals_[i];
      signals.reward = outcome.reward;
      signals.terminated = outcome.terminated;
      signals.truncated = outcome.truncated;
      episode_return_[i] += outcome.reward;
      const bool ended = outcome.terminated || outcome.truncated;
      signals.has_final = ended;
      if (ended) {
        write_observation(i, out, true);
        signals.final_episode_return = episode_return_[i];
        signals.final_episode_length = envs_[i].environment().observation().step;
        episode_return_[i] = 0.0;
        envs_[i].reset(std::nullopt);
        start_episode(i);
      }
      write_observation(i, out, false);
      record_signals(i);
    }
    publish_signals(begin, end, out);
  });
}

void VectorCore::replay(int i, std::uint64_t seed, const std::vector<std::int64_t>& actions, const VectorBuffers& out) {
  if (i < 0 || i >= size()) throw UsageError("replay: no environment " + std::to_string(i));
  envs_[i].reset(seed);
  start_episode(i);
  episode_return_[i] = 0.0;
  signals_[i] = Signals{};
  for (std::size_t t = 0; t < actions.size(); ++t) {
    if (actions[t] < 0 || actions[t] >= env::kActionCount) throw FormatError("replay: action " + std::to_string(actions[t]) + " is not 0..3");
    const StepOutcome outcome = envs_[i].step(static_cast<int>(actions[t]));
    after_step(i);
    episode_return_[i] += outcome.reward;
    signals_[i].reward = outcome.reward;
    if (outcome.terminated || outcome.truncated) {
      throw FormatError("replay: the episode of maze " + std::to_string(seed) + " ends at action " + std::to_string(t + 1) + " of " +
                        std::to_string(actions.size()));
    }
  }
  drawn_[i] = env::DrawnView{};  // what the row showed before the replay is unknown: drawn whole
  write_observation(i, out, false);
  record_signals(i);
  publish_signals(i, i + 1, out);
}

}  // namespace haif::vector_env
