#pragma once
// The true maze as a graph over poses (x, y, direction), for the oracle and the harness's
// reference step counts. Doors open when faced, so a door cell can be entered like a floor; a
// turn costs one step like a forward, as in the environment.
#include <vector>

#include "haif/env/maze.hpp"

namespace haif::baselines {

class PoseGraph {
 public:
  explicit PoseGraph(const env::Maze& maze);

  int width() const { return width_; }
  int height() const { return height_; }
  int size() const { return width_ * height_ * 4; }
  int index(const env::Pose& p) const { return (p.y * width_ + p.x) * 4 + p.dir; }
  env::Pose pose(int index) const { return env::Pose{(index / 4) % width_, (index / 4) / width_, index % 4}; }
  bool enterable(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_ && enterable_[y * width_ + x]; }
  // The pose after `action`; the same pose for a blocked forward or a no-op.
  env::Pose next(const env::Pose& p, env::Action action) const;

  // Breadth-first search from `from` over every pose.
  struct Tree {
    std::vector<int> distance;  // -1: unreachable
    std::vector<int> parent;
    std::vector<env::Action> via;  // action from the parent
    // Actions from the root to `target` (empty when target is the root).
    std::vector<env::Action> path_to(int target) const;
  };
  Tree search(const env::Pose& from) const;

 private:
  int width_;
  int height_;
  std::vector<std::uint8_t> enterable_;
};

}  // namespace haif::baselines
