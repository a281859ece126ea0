#include "haif/vector_env/seeded_env.hpp"

#include <string>

#include "haif/core/error.hpp"

namespace haif::vector_env {

SeededEnv::SeededEnv(std::shared_ptr<const EnvSpec> spec, std::uint64_t seed, std::uint64_t seed_stride)
    : spec_(std::move(spec)), seed_(seed), seed_stride_(seed_stride) {
  if (spec_->map) {
    environment_ = std::make_shared<env::Environment>(*spec_->map, spec_->render_mode());
  } else {
    environment_ = std::make_shared<env::Environment>(env::generate_maze(spec_->config, seed_), spec_->render_mode());
    built_seed_ = seed_;
  }
}

void SeededEnv::reset(std::optional<std::uint64_t> seed) {
  if (seed) {
    seed_ = *seed;
  } else if (started_) {
    seed_ += seed_stride_;
    if (spec_->seed_count > 0 && seed_ >= spec_->seed_first) seed_ = spec_->seed_first + (seed_ - spec_->seed_first) % spec_->seed_count;
  }
  started_ = true;
  // Generating costs far more than an episode reset: the same maze is only reset.
  if (spec_->map || built_seed_ == seed_) {
    environment_->reset();
    return;
  }
  *environment_ = env::Environment(env::generate_maze(spec_->config, seed_), spec_->render_mode());
  built_seed_ = seed_;
}

StepOutcome SeededEnv::step(int action) {
  if (action < 0 || action >= env::kActionCount) {
    throw UsageError("action: expected 0 (left), 1 (right), 2 (forward) or 3 (no-op), got " + std::to_string(action));
  }
  const env::Observation& obs = environment_->step(static_cast<env::Action>(action));
  StepOutcome outcome;
  outcome.reward = obs.reward;
  outcome.terminated = spec_->terminate_on_goal && obs.reward > 0.0;
  outcome.truncated = !outcome.terminated && obs.done;
  return outcome;
}

}  // namespace haif::vector_env
