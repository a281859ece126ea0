#pragma once
// Plans on the true maze: the oracle agent follows these plans, and the harness uses their
// lengths as the reference step counts ("steps relative to the oracle").
#include <optional>
#include <vector>

#include "haif/env/maze.hpp"

namespace haif::baselines {

// Exact shortest action sequence from `from` to standing on a goal tile (breadth-first search
// over (x, y, direction)); nullopt when no goal is reachable.
std::optional<std::vector<env::Action>> shortest_path_to_goal(const env::Maze& maze, const env::Pose& from);

struct ExplorationPlanOptions {
  double fraction = 0.9;           // of the observable cells (env::ObservableCells), as the metric
  int exact_state_limit = 200000;  // states of the exact search before it gives up for greedy tours
};

struct ExplorationPlan {
  std::vector<env::Action> actions;  // executed from `from`, they see `fraction` of the observable cells
  bool exact = false;                // proven shortest, rather than the best greedy tour
  bool reached = false;              // false when the fraction cannot be seen at all
};

// The shortest tour it can find: an exact breadth-first search over (pose, cells seen) when that
// stays under the state limit (small mazes), otherwise the shortest of several greedy tours that
// each go next to the pose maximising new cells / (distance + lambda), and of the frontier
// agent's tour on the true maze. What a pose sees comes
// from the environment itself (teleport + ground truth), doors as they would be at that pose.
ExplorationPlan plan_exploration(const env::Maze& maze, const env::Pose& from, const ExplorationPlanOptions& options = {});

}  // namespace haif::baselines
