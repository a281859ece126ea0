#include "haif/baselines/map_agent.hpp"

namespace haif::baselines {

void MapAgent::new_map(const env::Observation& current) {
  map_ = std::make_unique<LocalMap>();
  anchor_ = current.odometry;
  on_new_map();
  map_->integrate(current, pose_in_map(current));
}

void MapAgent::begin_episode(const agent::TaskInfo& task, const env::Observation& first) {
  task_ = task;
  rng_ = Rng(task.seed);
  new_map(first);
}

void MapAgent::change_task(const agent::TaskInfo& task, const env::Observation& current) {
  task_ = task;
  if (task.relocated) {
    new_map(current);
  } else if (task.returned_to_start) {
    // The map's origin is the start pose, so the pose now read is the origin again.
    anchor_ = current.odometry;
    map_->integrate(current, pose_in_map(current));
  }
}

env::Pose MapAgent::pose_in_map(const env::Observation& observation) const {
  int dx = observation.odometry.x - anchor_.x;
  int dy = observation.odometry.y - anchor_.y;
  // Undo the anchor's heading: one left turn maps (x, y) to (y, -x) in these axes (y to the right).
  for (int k = 0; k < (anchor_.heading & 3); ++k) {
    const int x = dx;
    dx = dy;
    dy = -x;
  }
  return env::Pose{dx, dy, (observation.odometry.heading - anchor_.heading + 4) & 3};
}

agent::StepOutput MapAgent::act(const env::Observation& observation) {
  const env::Pose pose = pose_in_map(observation);
  map_->integrate(observation, pose);
  if (task_.task == agent::Task::ReachGoal && !map_->goals().empty()) {
    const LocalMap& m = *map_;
    const auto path = m.plan(pose, [&m](const env::Pose& p) { return m.at(p.x, p.y) == Occupancy::Goal; });
    if (path && !path->empty()) return agent::StepOutput{path->front(), false, nullptr};
    if (path) return agent::StepOutput{env::Action::NoOp, true, nullptr};  // standing on it
  }
  return explore_action(observation, pose);
}

}  // namespace haif::baselines
