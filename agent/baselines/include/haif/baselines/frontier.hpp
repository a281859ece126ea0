#pragma once
// Frontier exploration (Yamauchi 1997): go by the shortest known path to the nearest frontier,
// here a pose whose front cell is still unknown (facing it is guaranteed to reveal it). The
// exploration is finished when no frontier is reachable.
#include "haif/baselines/map_agent.hpp"

namespace haif::baselines {

class FrontierAgent : public MapAgent {
 public:
  std::string name() const override { return "frontier"; }

 protected:
  agent::StepOutput explore_action(const env::Observation& observation, const env::Pose& pose) override;
};

}  // namespace haif::baselines
