#include "haif/baselines/pose_graph.hpp"

#include <algorithm>
#include <deque>

#include "haif/env/grid_search.hpp"

namespace haif::baselines {

PoseGraph::PoseGraph(const env::Maze& maze) : width_(maze.grid.width()), height_(maze.grid.height()) {
  enterable_.resize(static_cast<std::size_t>(width_) * height_);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const env::Cell c = maze.grid.at(x, y);
      enterable_[static_cast<std::size_t>(y) * width_ + x] = env::is_standable(c);
    }
  }
}

env::Pose PoseGraph::next(const env::Pose& p, env::Action action) const {
  switch (action) {
    case env::Action::TurnLeft:
      return env::Pose{p.x, p.y, (p.dir + 3) & 3};
    case env::Action::TurnRight:
      return env::Pose{p.x, p.y, (p.dir + 1) & 3};
    case env::Action::Forward: {
      const env::Vec2 d = env::direction_vector(p.dir);
      return enterable(p.x + d.x, p.y + d.y) ? env::Pose{p.x + d.x, p.y + d.y, p.dir} : p;
    }
    case env::Action::NoOp:
      break;
  }
  return p;
}

PoseGraph::Tree PoseGraph::search(const env::Pose& from) const {
  Tree tree;
  tree.distance.assign(static_cast<std::size_t>(size()), -1);
  tree.parent.assign(static_cast<std::size_t>(size()), -1);
  tree.via.assign(static_cast<std::size_t>(size()), env::Action::NoOp);
  std::deque<int> queue;
  const int root = index(from);
  tree.distance[static_cast<std::size_t>(root)] = 0;
  queue.push_back(root);
  static constexpr env::Action kMoves[3] = {env::Action::Forward, env::Action::TurnLeft, env::Action::TurnRight};
  while (!queue.empty()) {
    const int current = queue.front();
    queue.pop_front();
    const env::Pose p = pose(current);
    for (const env::Action a : kMoves) {
      const int n = index(next(p, a));
      if (tree.distance[static_cast<std::size_t>(n)] >= 0) continue;
      tree.distance[static_cast<std::size_t>(n)] = tree.distance[static_cast<std::size_t>(current)] + 1;
      tree.parent[static_cast<std::size_t>(n)] = current;
      tree.via[static_cast<std::size_t>(n)] = a;
      queue.push_back(n);
    }
  }
  return tree;
}

std::vector<env::Action> PoseGraph::Tree::path_to(int target) const {
  std::vector<env::Action> actions;
  for (int s = target; parent[static_cast<std::size_t>(s)] >= 0; s = parent[static_cast<std::size_t>(s)]) {
    actions.push_back(via[static_cast<std::size_t>(s)]);
  }
  std::reverse(actions.begin(), actions.end());
  return actions;
}

}  // namespace haif::baselines
