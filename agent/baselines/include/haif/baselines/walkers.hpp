#pragma once
// The two map-free walks (they still head for a goal they have seen, as every baseline does):
// - bounce: forward until blocked, then a random turn;
// - random: a uniformly random turn-left, turn-right or forward each step; its one option,
//   "forward_probability", moves forward with that probability instead (turns share the rest),
//   a knob for sweeps.
#include <optional>

#include <nlohmann/json.hpp>

#include "haif/baselines/map_agent.hpp"

namespace haif::baselines {

class BounceAgent : public MapAgent {
 public:
  std::string name() const override { return "bounce"; }

 protected:
  agent::StepOutput explore_action(const env::Observation& observation, const env::Pose& pose) override;
};

class RandomWalkAgent : public MapAgent {
 public:
  // Without a forward probability every move is equally likely (the draw the published
  // baseline figures were made with).
  explicit RandomWalkAgent(std::optional<double> forward_probability = std::nullopt)
      : forward_probability_(forward_probability) {}
  std::string name() const override { return "random"; }

  // Its options, read strictly: ConfigError names a bad or unknown key.
  static std::optional<double> forward_probability_option(const nlohmann::json& options);

 protected:
  agent::StepOutput explore_action(const env::Observation& observation, const env::Pose& pose) override;

 private:
  std::optional<double> forward_probability_;
};

}  // namespace haif::baselines
