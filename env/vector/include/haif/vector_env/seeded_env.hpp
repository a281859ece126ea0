#pragma once
// One environment that plays a sequence of mazes: an episode reset with a seed plays the maze of
// that seed (generate_maze, the same maze the C++ side and the reference build for it); a reset
// without one moves on by `seed_stride` (1 for a single env, n for env i of a vector of n, so
// that n envs seeded s, s+1, ... never share a maze).
#include <cstdint>
#include <memory>
#include <optional>

#include "haif/vector_env/env_spec.hpp"

namespace haif::vector_env {

struct StepOutcome {
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
};

class SeededEnv {
 public:
  SeededEnv(std::shared_ptr<const EnvSpec> spec, std::uint64_t seed, std::uint64_t seed_stride);

  void reset(std::optional<std::uint64_t> seed);
  // Throws UsageError for an action outside 0..3.
  StepOutcome step(int action);

  const env::Environment& environment() const { return *environment_; }
  // Shared so that numpy views of the observation can keep its memory alive without keeping the
  // Python env object alive (no reference cycle).
  const std::shared_ptr<env::Environment>& shared_environment() const { return environment_; }
  std::uint64_t seed() const { return seed_; }
  const EnvSpec& spec() const { return *spec_; }

 private:
  std::shared_ptr<const EnvSpec> spec_;
  // Assigned in place on a new maze, never replaced: views into its observation stay valid.
  std::shared_ptr<env::Environment> environment_;
  std::uint64_t seed_;
  std::uint64_t seed_stride_;
  std::optional<std::uint64_t> built_seed_;  // the seed of the maze in environment_
  bool started_ = false;                     // the first reset without a seed plays seed_ itself
};

}  // namespace haif::vector_env
