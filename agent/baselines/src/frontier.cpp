#include "haif/baselines/frontier.hpp"

namespace haif::baselines {

agent::StepOutput FrontierAgent::explore_action(const env::Observation&, const env::Pose& pose) {
  const LocalMap& m = map();
  const auto path = m.plan(pose, [&m](const env::Pose& p) {
    const env::Vec2 d = env::direction_vector(p.dir);
    return m.at(p.x + d.x, p.y + d.y) == Occupancy::Unknown;
  });
  if (!path) {
    // Nothing left to reveal. In a goal task keep still rather than claim a goal never seen.
    return agent::StepOutput{env::Action::NoOp, task().task == agent::Task::Explore, nullptr};
  }
  // The front cell is always visible, so the current pose is never a frontier after integrate();
  // should a view ever leave it unknown, stepping towards it is still the useful move.
  if (path->empty()) return agent::StepOutput{env::Action::Forward, false, nullptr};
  return agent::StepOutput{path->front(), false, nlohmann::json{{"frontier_distance", path->size()}}};
}

}  // namespace haif::baselines
