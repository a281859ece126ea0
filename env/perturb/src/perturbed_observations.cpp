#include "haif/perturb/perturbed_observations.hpp"

namespace haif::perturb {

PerturbedObservations::PerturbedObservations(const PerturbSpec& spec, std::uint64_t episode_seed)
    : view_(spec.view, episode_seed), drift_(spec.drift, episode_seed), drifting_(spec.drift.active()) {}

const env::Observation& PerturbedObservations::next(const env::Observation& truth) {
  const bool stepped = frames_ > 0 && truth.step != last_step_;
  current_ = truth;
  if (current_.rgb_valid) view_.apply(frames_, current_.rgb.data());
  if (drifting_) {
    if (stepped) drift_.step(truth.motion);
    current_.odometry = drift_.odometry();
    current_.motion = stepped ? drift_.motion() : env::Motion{};
  }
  last_step_ = truth.step;
  ++frames_;
  return current_;
}

}  // namespace haif::perturb
