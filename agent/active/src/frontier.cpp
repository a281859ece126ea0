#include "frontier.hpp"

#include <cstdlib>

#include "haif/env/observation.hpp"
#include "haif/env/view.hpp"

namespace haif::active {

std::uint64_t unknown_in_view(const baselines::LocalMap& map, const env::Pose& p) {
  std::uint64_t unknown = 0;
  for (int j = 0; j < env::kViewTiles; ++j) {
    for (int i = 0; i < env::kViewTiles; ++i) {
      const env::Vec2 w = env::view_to_world(p, i, j);
      if (map.at(w.x, w.y) == baselines::Occupancy::Unknown) unknown |= std::uint64_t{1} << env::EgoView::index(i, j);
    }
  }
  return map.visible_from(p) & unknown;
}

int cells_revealed_from(const baselines::LocalMap& map, const env::Pose& p) { return __builtin_popcountll(unknown_in_view(map, p)); }

bool frontier_left(const baselines::LocalMap& map, const env::Pose& pose) {
  return cells_revealed_from(map, pose) > 0 || map.plan(pose, [&](const env::Pose& p) { return cells_revealed_from(map, p) > 0; }).has_value();
}

std::vector<Policy> exploration_routes(const baselines::LocalMap& map, const env::Pose& from, int count) {
  std::vector<Policy> out;
  std::vector<env::Vec2> targets;
  for (int k = 0; k < count; ++k) {
    const auto path = map.plan(from, [&](const env::Pose& p) {
      if (p == from) return false;
      for (const env::Vec2& t : targets) {
        if (std::abs(t.x - p.x) + std::abs(t.y - p.y) <= 2) return false;
      }
      return cells_revealed_from(map, p) > 0;
    });
    if (!path) break;
    const env::Pose end = policy_poses(from, *path).back();
    targets.push_back({end.x, end.y});
    out.push_back(*path);
  }
  return out;
}

}  // namespace haif::active
