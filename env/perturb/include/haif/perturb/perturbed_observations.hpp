#pragma once
// What an agent sees of one perturbed episode: each environment observation, copied, with its
// RGB perturbed (ViewPerturber) and its odometry and motion drifted (DriftedOdometry). The
// environment's own observation and ground truth are never touched, so metrics stay exact.
#include <cstdint>

#include "haif/env/observation.hpp"
#include "haif/perturb/odometry_drift.hpp"
#include "haif/perturb/perturb_spec.hpp"
#include "haif/perturb/view_perturber.hpp"

namespace haif::perturb {

class PerturbedObservations {
 public:
  // `episode_seed`: perturbation_seed(maze seed) in every program that should agree on pixels.
  PerturbedObservations(const PerturbSpec& spec, std::uint64_t episode_seed);

  // The agent's view of `truth`, as the next frame of the episode. Call it once per reset, step
  // or move (teleport) of the environment, in order: the first call is the reset's frame 0; a
  // call whose `truth.step` differs from the last one's is a step (its motion drifts), one with
  // the same step count a move (the odometry stays, as the environment's does).
  const env::Observation& next(const env::Observation& truth);
  const env::Observation& current() const { return current_; }
  std::uint64_t frames() const { return frames_; }

  const ViewPerturber& view() const { return view_; }
  const DriftedOdometry& drift() const { return drift_; }

 private:
  ViewPerturber view_;
  DriftedOdometry drift_;
  bool drifting_;
  env::Observation current_;
  std::uint64_t frames_ = 0;
  int last_step_ = 0;
};

}  // namespace haif::perturb
