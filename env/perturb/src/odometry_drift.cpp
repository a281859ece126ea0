#include "haif/perturb/odometry_drift.hpp"

#include <cmath>

#include "haif/core/rng.hpp"

namespace haif::perturb {
namespace {

constexpr std::uint64_t kSignStream = 3;
constexpr std::uint64_t kSlipStream = 4;

}  // namespace

DriftedOdometry::DriftedOdometry(const OdometryDrift& parameters, std::uint64_t episode_seed)
    : slip_(parameters.slip), slip_seed_(derive_seed(episode_seed, kSlipStream)) {
  Rng sign(derive_seed(episode_seed, kSignStream));
  bias_per_step_ = sign.bernoulli(0.5) ? parameters.heading_bias : -parameters.heading_bias;
}

double DriftedOdometry::heading_error_degrees() const { return bias_per_step_ * steps_; }

void DriftedOdometry::step(const env::Motion& truth) {
  ++steps_;
  motion_ = truth;
  const bool moved = truth.forward != 0 || truth.turn != 0;
  if (moved) ++moving_steps_;
  // One draw per step, moving or not, from a stream of its own: step k's slip depends on k alone.
  Rng draw(derive_seed(slip_seed_, static_cast<std::uint64_t>(steps_)));
  if (moved && slip_ > 0.0 && draw.bernoulli(slip_)) {
    motion_ = env::Motion{};
    ++misreports_;
  }
  // A forward follows the heading reported before the step, as the true odometry does.
  if (motion_.forward != 0) {
    const env::Vec2 d = env::direction_vector(odometry_.heading);
    odometry_.x += d.x * motion_.forward;
    odometry_.y += d.y * motion_.forward;
  }
  turns_ = (turns_ + motion_.turn + 4) & 3;
  const long bias_turns = std::lround(heading_error_degrees() / 90.0);
  odometry_.heading = static_cast<int>(((turns_ + bias_turns) % 4 + 4) % 4);
}

}  // namespace haif::perturb
