#include "world/goal_sighting.hpp"

#include "haif/env/view.hpp"

namespace haif::active {

void GoalSighting::look(const std::uint8_t* rgb, const env::Pose& pose) {
  for (const env::Vec2& cell : preference_.cells_in(rgb)) cell_ = env::view_to_world(pose, cell.x, cell.y);
}

}  // namespace haif::active
