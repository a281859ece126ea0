#include "haif/baselines/local_map.hpp"

#include <deque>
#include <unordered_map>

#include "haif/env/view.hpp"

namespace haif::baselines {
Occupancy classify(env::Object object) {
  switch (object) {
    case env::Object::Empty:  // the agent's own cell
    case env::Object::Floor:
      return Occupancy::Free;
    case env::Object::Door:
      return Occupancy::Door;
    case env::Object::Goal:
      return Occupancy::Goal;
    default:
      return Occupancy::Blocked;  // walls, and objects these mazes never hold
  }
}

LocalMap::LocalMap() : cells_(static_cast<std::size_t>(4 * kHalfExtent * kHalfExtent), Occupancy::Unknown) {}

// The odometry frame keeps the environment's conventions (heading 0 = +x, right turn = +1 = +y),
// so the environment's view geometry applies to it unchanged.
void LocalMap::integrate(const env::Observation& observation, const env::Pose& pose) {
  std::array<env::Object, 49> objects{};
  for (int i = 0; i < env::kViewTiles; ++i) {
    for (int j = 0; j < env::kViewTiles; ++j) objects[static_cast<std::size_t>(i * env::kViewTiles + j)] = static_cast<env::Object>(observation.symbolic_cell(i, j)[0]);
  }
  integrate(objects, pose);
}

void LocalMap::integrate(const std::array<env::Object, 49>& view_objects, const env::Pose& pose) {
  for (int i = 0; i < env::kViewTiles; ++i) {
    for (int j = 0; j < env::kViewTiles; ++j) {
      const env::Object object = view_objects[static_cast<std::size_t>(i * env::kViewTiles + j)];
      if (object == env::Object::Unseen) continue;
      const env::Vec2 w = env::view_to_world(pose, i, j);
      if (!inside(w.x, w.y)) continue;
      const Occupancy value = classify(object);
      Occupancy& cell = cells_[static_cast<std::size_t>(index(w.x, w.y))];
      // The view shows the agent's own cell as empty whatever it is: a goal walked over stays a goal.
      if (object == env::Object::Empty && cell != Occupancy::Unknown) continue;
      if (value == Occupancy::Goal && cell != Occupancy::Goal) goals_.push_back(w);
      cell = value;
    }
  }
}

std::uint64_t LocalMap::visible_from(const env::Pose& pose) const {
  std::uint64_t transparent = 0;
  for (int j = 0; j < env::kViewTiles; ++j) {
    for (int i = 0; i < env::kViewTiles; ++i) {
      const env::Vec2 w = env::view_to_world(pose, i, j);
      const Occupancy o = at(w.x, w.y);
      const bool held_open = i == 3 && (j == 6 || j == 5);
      if (o != Occupancy::Blocked && (o != Occupancy::Door || held_open)) transparent |= std::uint64_t{1} << env::EgoView::index(i, j);
    }
  }
  return env::visible_view_cells(transparent);
}

Occupancy LocalMap::at(int x, int y) const { return inside(x, y) ? cells_[static_cast<std::size_t>(index(x, y))] : Occupancy::Blocked; }

bool LocalMap::passable(int x, int y) const {
  const Occupancy o = at(x, y);
  return o == Occupancy::Free || o == Occupancy::Door || o == Occupancy::Goal;
}

std::optional<std::vector<env::Action>> LocalMap::plan(const env::Pose& from,
                                                       const std::function<bool(const env::Pose&)>& target) const {
  struct Visit {
    int parent;
    env::Action action;
  };
  // Only the poses the search reaches get an entry: the map itself is mostly unknown.
  auto key = [&](const env::Pose& p) { return static_cast<long>(index(p.x, p.y)) * 4 + p.dir; };
  std::vector<env::Pose> poses;
  std::vector<Visit> visits;
  std::unordered_map<long, int> seen;
  std::deque<int> queue;
  auto push = [&](const env::Pose& p, int parent, env::Action action) {
    if (!seen.emplace(key(p), static_cast<int>(poses.size())).second) return;
    poses.push_back(p);
    visits.push_back({parent, action});
    queue.push_back(static_cast<int>(poses.size()) - 1);
  };
  push(from, -1, env::Action::NoOp);
  while (!queue.empty()) {
    const int current = queue.front();
    queue.pop_front();
    const env::Pose p = poses[static_cast<std::size_t>(current)];
    if (target(p)) {
      std::vector<env::Action> actions;
      for (int s = current; visits[static_cast<std::size_t>(s)].parent >= 0; s = visits[static_cast<std::size_t>(s)].parent) {
        actions.push_back(visits[static_cast<std::size_t>(s)].action);
      }
      return std::vector<env::Action>(actions.rbegin(), actions.rend());
    }
    push(env::Pose{p.x, p.y, (p.dir + 3) & 3}, current, env::Action::TurnLeft);
    push(env::Pose{p.x, p.y, (p.dir + 1) & 3}, current, env::Action::TurnRight);
    const env::Vec2 d = env::direction_vector(p.dir);
    if (passable(p.x + d.x, p.y + d.y)) push(env::Pose{p.x + d.x, p.y + d.y, p.dir}, current, env::Action::Forward);
  }
  return std::nullopt;
}

}  // namespace haif::baselines
