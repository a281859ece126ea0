#pragma once
// Common behaviour of the baselines that build a map: integrate each view into a LocalMap, and in
// a goal task head for the goal tile by the shortest known path once it has been seen. The map
// lives in a frame anchored at one odometry reading: the episode start, re-anchored when the
// harness says the agent was moved (back to its start: the map is kept; elsewhere: a new map,
// since these baselines cannot re-localise). A subclass supplies its exploration rule.
#include <memory>
#include <string>

#include "haif/agent/agent.hpp"
#include "haif/baselines/local_map.hpp"
#include "haif/core/rng.hpp"

namespace haif::baselines {

class MapAgent : public agent::Agent {
 public:
  void begin_episode(const agent::TaskInfo& task, const env::Observation& first) override;
  void change_task(const agent::TaskInfo& task, const env::Observation& current) override;
  agent::StepOutput act(const env::Observation& observation) override;

 protected:
  // Called once per step after the map update, unless the agent is heading for a seen goal.
  virtual agent::StepOutput explore_action(const env::Observation& observation, const env::Pose& pose) = 0;
  // Per-map state of the subclass (visit counts) starts afresh.
  virtual void on_new_map() {}

  const LocalMap& map() const { return *map_; }
  Rng& rng() { return rng_; }
  const agent::TaskInfo& task() const { return task_; }
  // The agent's pose in its map frame.
  env::Pose pose_in_map(const env::Observation& observation) const;

 private:
  void new_map(const env::Observation& current);

  agent::TaskInfo task_;
  std::unique_ptr<LocalMap> map_;
  env::Odometry anchor_;
  Rng rng_{0};
};

}  // namespace haif::baselines
