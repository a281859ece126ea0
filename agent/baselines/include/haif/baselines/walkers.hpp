#pragma once
// The two map-free walks (they still head for a goal they have seen, as every baseline does):
// - bounce: forward until blocked, then a random turn;
// - random: a uniformly random turn-left, turn-right or forward each step.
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
  std::string name() const override { return "random"; }

 protected:
  agent::StepOutput explore_action(const env::Observation& observation, const env::Pose& pose) override;
};

}  // namespace haif::baselines
