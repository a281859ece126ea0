#pragma once
// Count-based exploration: keep a visit count per cell of the odometry frame and move to the
// least-visited neighbouring cell that is not known to be blocked (ties broken at random),
// turning towards it first when needed.
#include <unordered_map>

#include "haif/baselines/map_agent.hpp"

namespace haif::baselines {

class CountAgent : public MapAgent {
 public:
  std::string name() const override { return "count"; }

 protected:
  agent::StepOutput explore_action(const env::Observation& observation, const env::Pose& pose) override;
  void on_new_map() override { visits_.clear(); }

 private:
  int visits(int x, int y) const;
  std::unordered_map<long, int> visits_;
};

}  // namespace haif::baselines
