#pragma once
// The odometry an agent gets under drift (OdometryDrift in perturb_spec.hpp). It integrates the
// reported motions in the agent's start frame as the environment integrates the true ones, so
// with no drift it equals the environment's odometry step for step.
#include <cstdint>

#include "haif/env/observation.hpp"
#include "haif/perturb/perturb_spec.hpp"

namespace haif::perturb {

class DriftedOdometry {
 public:
  DriftedOdometry(const OdometryDrift& parameters, std::uint64_t episode_seed);

  // One environment step whose true motion was `truth` (the reference's vel_ob).
  void step(const env::Motion& truth);

  const env::Odometry& odometry() const { return odometry_; }
  const env::Motion& motion() const { return motion_; }  // the reported motion of the last step
  int steps() const { return steps_; }
  int moving_steps() const { return moving_steps_; }  // steps that truly moved or turned
  int misreports() const { return misreports_; }      // of those, the ones reported as no motion
  // The heading bias accumulated so far, in degrees (its sign is the episode's).
  double heading_error_degrees() const;

 private:
  double slip_;
  double bias_per_step_;  // signed
  std::uint64_t slip_seed_;
  int turns_ = 0;  // reported quarter turns, mod 4
  env::Odometry odometry_;
  env::Motion motion_;
  int steps_ = 0;
  int moving_steps_ = 0;
  int misreports_ = 0;
};

}  // namespace haif::perturb
