#include "haif/baselines/walkers.hpp"

#include "haif/core/config.hpp"
#include "haif/core/error.hpp"

namespace haif::baselines {

agent::StepOutput BounceAgent::explore_action(const env::Observation& observation, const env::Pose&) {
  if (!observation.collision) return agent::StepOutput{env::Action::Forward, false, nullptr};
  return agent::StepOutput{rng().bernoulli(0.5) ? env::Action::TurnLeft : env::Action::TurnRight, false, nullptr};
}

std::optional<double> RandomWalkAgent::forward_probability_option(const nlohmann::json& options) {
  if (!options.is_object()) throw ConfigError("random: agent options must be a JSON object");
  if (!options.contains("forward_probability")) {
    ConfigReader(options, "random").finish();
    return std::nullopt;
  }
  double p = 0.0;
  ConfigReader reader(options, "random");
  reader.read("forward_probability", p);
  reader.finish();
  require_config(p >= 0.0 && p <= 1.0, "random.forward_probability", "must lie in [0, 1]");
  return p;
}

agent::StepOutput RandomWalkAgent::explore_action(const env::Observation&, const env::Pose&) {
  if (forward_probability_) {
    if (rng().bernoulli(*forward_probability_)) return agent::StepOutput{env::Action::Forward, false, nullptr};
    return agent::StepOutput{rng().bernoulli(0.5) ? env::Action::TurnLeft : env::Action::TurnRight, false, nullptr};
  }
  static constexpr env::Action kMoves[3] = {env::Action::TurnLeft, env::Action::TurnRight, env::Action::Forward};
  return agent::StepOutput{kMoves[rng().uniform_int(0, 2)], false, nullptr};
}

}  // namespace haif::baselines
