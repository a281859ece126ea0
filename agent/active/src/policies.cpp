#include "policies.hpp"

#include <algorithm>
#include <set>

namespace haif::active {
namespace {

// Cell steps in the agent's frame: +x ahead, +y to its right.
using CellPath = std::vector<env::Vec2>;

// The 2(L+1) L-shaped paths of one quadrant, ending on its far edges (REFERENCE.md §6.2).
std::vector<CellPath> quadrant_paths(int lookahead, int sx, int sy) {
  std::vector<CellPath> paths;
  auto line = [](CellPath& p, int n, env::Vec2 step) {
    for (int k = 0; k < n; ++k) p.push_back(step);
  };
  const env::Vec2 ex{sx, 0}, ey{0, sy};
  CellPath straight_x, straight_y;
  line(straight_x, lookahead, ex);
  line(straight_y, lookahead, ey);
  paths.push_back(straight_x);
  paths.push_back(straight_y);
  for (int k = 1; k <= lookahead; ++k) {
    CellPath y_then_x, x_then_y;
    line(y_then_x, k, ey);
    line(y_then_x, lookahead, ex);
    line(x_then_y, k, ex);
    line(x_then_y, lookahead, ey);
    paths.push_back(y_then_x);
    paths.push_back(x_then_y);
  }
  return paths;
}

int direction_of(env::Vec2 step) {
  for (int d = 0; d < 4; ++d) {
    if (env::direction_vector(d) == step) return d;
  }
  return 0;
}

// Actions from heading 0 along the path, re-facing heading 0 at the end.
Policy to_actions(const CellPath& path) {
  Policy actions;
  int heading = 0;
  auto turn_to = [&](int target) {
    const int right_turns = (target - heading + 4) & 3;
    if (right_turns == 1) actions.push_back(env::Action::TurnRight);
    if (right_turns == 3) actions.push_back(env::Action::TurnLeft);
    if (right_turns == 2) actions.insert(actions.end(), {env::Action::TurnLeft, env::Action::TurnLeft});
    heading = target;
  };
  for (const env::Vec2& step : path) {
    turn_to(direction_of(step));
    actions.push_back(env::Action::Forward);
  }
  turn_to(0);
  return actions;
}

}  // namespace

std::vector<Policy> l_shaped_policies(int lookahead, bool backward) {
  std::vector<std::pair<int, int>> quadrants = {{1, -1}, {1, 1}};
  if (backward) quadrants.insert(quadrants.end(), {{-1, -1}, {-1, 1}});
  std::vector<Policy> out;
  std::set<Policy> seen;
  for (const auto& [sx, sy] : quadrants) {
    for (const CellPath& path : quadrant_paths(lookahead, sx, sy)) {
      Policy p = to_actions(path);
      // The closing re-facing turns carry no information for planning: only the first action is
      // executed, and a policy ending in turns is scored at the cells it reaches.
      while (!p.empty() && p.back() != env::Action::Forward) p.pop_back();
      if (!p.empty() && seen.insert(p).second) out.push_back(std::move(p));
    }
  }
  return out;
}

env::Pose advance(const env::Pose& pose, env::Action action) {
  switch (action) {
    case env::Action::TurnLeft:
      return {pose.x, pose.y, (pose.dir + 3) & 3};
    case env::Action::TurnRight:
      return {pose.x, pose.y, (pose.dir + 1) & 3};
    case env::Action::Forward: {
      const env::Vec2 d = env::direction_vector(pose.dir);
      return {pose.x + d.x, pose.y + d.y, pose.dir};
    }
    default:
      return pose;
  }
}

std::vector<env::Pose> policy_poses(const env::Pose& start, const Policy& policy) {
  std::vector<env::Pose> poses;
  poses.reserve(policy.size());
  env::Pose p = start;
  for (env::Action a : policy) {
    p = advance(p, a);
    poses.push_back(p);
  }
  return poses;
}

std::string policy_text(const Policy& policy) {
  std::string s;
  for (const env::Action a : policy) s += a == env::Action::Forward ? 'F' : a == env::Action::TurnLeft ? 'L' : a == env::Action::TurnRight ? 'R' : '.';
  return s;
}

}  // namespace haif::active
