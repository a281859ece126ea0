#include "vector_core.hpp"

#include <cstring>
#include <string>

#include "haif/core/error.hpp"
#include "haif/env/render.hpp"

namespace haif::python {
namespace {

// The RGB view from the symbolic one, written straight into the output array: the envs run in
// symbolic-only mode, so each view is written once (9.4 kB) instead of rendered and copied. The
// symbolic encoding is lossless for rendering: a visible cell shows its (object, colour, state),
// an invisible one (0, 0, 0), which no visible cell has (the agent's own cell reads (1, 0, 0)).
void render_from_symbolic(const std::uint8_t* symbolic, std::uint8_t* out) {
  env::EgoView view;
  for (int i = 0; i < env::kViewTiles; ++i)
    for (int j = 0; j < env::kViewTiles; ++j) {
      const std::uint8_t* c = symbolic + (i * env::kViewTiles + j) * 3;
      if ((c[0] | c[1] | c[2]) == 0) continue;
      const int index = env::EgoView::index(i, j);
      view.codes[index] = env::cell_code(env::Cell{static_cast<env::Object>(c[0]), static_cast<env::Colour>(c[1]), c[2]});
      view.visible_bits |= 1ull << index;
    }
  env::render_view(view, out);
}

std::shared_ptr<const EnvSpec> symbolic_only(const std::shared_ptr<const EnvSpec>& spec) {
  auto copy = std::make_shared<EnvSpec>(*spec);
  copy->observation = ObservationKind::Symbolic;
  return copy;
}

}  // namespace

VectorCore::VectorCore(std::shared_ptr<const EnvSpec> spec, int n, std::uint64_t seed, int threads)
    : kind_(spec->observation), pool_(threads) {
  if (n < 1) throw UsageError("n: expected at least 1 environment, got " + std::to_string(n));
  if (kind_ != ObservationKind::Symbolic) env::TileAtlas::view_atlas();  // built once, before the threads race for it
  const auto env_spec = symbolic_only(spec);
  envs_.reserve(n);
  for (int i = 0; i < n; ++i) envs_.emplace_back(env_spec, seed + static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(n));
  episode_return_.assign(n, 0.0);
}

void VectorCore::write_observation(int i, const VectorBuffers& out, bool final_slot) const {
  const env::Observation& obs = envs_[i].environment().observation();
  std::uint8_t* rgb = final_slot ? out.final_rgb : out.rgb;
  std::uint8_t* symbolic = final_slot ? out.final_symbolic : out.symbolic;
  if (rgb != nullptr) render_from_symbolic(obs.symbolic.data(), rgb + static_cast<std::size_t>(i) * env::kViewBytes);
  if (symbolic != nullptr) {
    std::memcpy(symbolic + static_cast<std::size_t>(i) * env::kSymbolicBytes, obs.symbolic.data(), env::kSymbolicBytes);
  }
}

void VectorCore::write_signals(int i, const VectorBuffers& out) const {
  const env::Observation& obs = envs_[i].environment().observation();
  out.collision[i] = obs.collision;
  out.odometry[3 * i] = obs.odometry.x;
  out.odometry[3 * i + 1] = obs.odometry.y;
  out.odometry[3 * i + 2] = obs.odometry.heading;
  out.motion[2 * i] = obs.motion.forward;
  out.motion[2 * i + 1] = obs.motion.turn;
  out.step[i] = obs.step;
  out.seed[i] = envs_[i].seed();
}

void VectorCore::reset(std::optional<std::uint64_t> seed, const VectorBuffers& out) {
  pool_.parallel_for(size(), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      envs_[i].reset(seed ? std::optional<std::uint64_t>(*seed + static_cast<std::uint64_t>(i)) : std::nullopt);
      episode_return_[i] = 0.0;
      out.reward[i] = 0.0;
      out.terminated[i] = out.truncated[i] = out.has_final[i] = false;
      write_observation(i, out, false);
      write_signals(i, out);
    }
  });
}

void VectorCore::step(const std::int64_t* actions, const VectorBuffers& out) {
  pool_.parallel_for(size(), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const StepOutcome outcome = envs_[i].step(static_cast<int>(actions[i]));
      out.reward[i] = outcome.reward;
      out.terminated[i] = outcome.terminated;
      out.truncated[i] = outcome.truncated;
      episode_return_[i] += outcome.reward;
      const bool ended = outcome.terminated || outcome.truncated;
      out.has_final[i] = ended;
      if (ended) {
        write_observation(i, out, true);
        out.final_episode_return[i] = episode_return_[i];
        out.final_episode_length[i] = envs_[i].environment().observation().step;
        episode_return_[i] = 0.0;
        envs_[i].reset(std::nullopt);
      }
      write_observation(i, out, false);
      write_signals(i, out);
    }
  });
}

}  // namespace haif::python
