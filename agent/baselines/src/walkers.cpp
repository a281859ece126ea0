#include "haif/baselines/walkers.hpp"

namespace haif::baselines {

agent::StepOutput BounceAgent::explore_action(const env::Observation& observation, const env::Pose&) {
  if (!observation.collision) return agent::StepOutput{env::Action::Forward, false, nullptr};
  return agent::StepOutput{rng().bernoulli(0.5) ? env::Action::TurnLeft : env::Action::TurnRight, false, nullptr};
}

agent::StepOutput RandomWalkAgent::explore_action(const env::Observation&, const env::Pose&) {
  static constexpr env::Action kMoves[3] = {env::Action::TurnLeft, env::Action::TurnRight, env::Action::Forward};
  return agent::StepOutput{kMoves[rng().uniform_int(0, 2)], false, nullptr};
}

}  // namespace haif::baselines
