#include "haif/baselines/oracle_planner.hpp"

#include <algorithm>
#include <cstring>
#include <deque>
#include <limits>
#include <string>
#include <unordered_map>

#include "haif/baselines/frontier.hpp"
#include "haif/baselines/pose_graph.hpp"
#include "haif/env/coverage.hpp"
#include "haif/env/environment.hpp"

namespace haif::baselines {
namespace {

using Bits = std::vector<std::uint64_t>;

int popcount(const Bits& bits) {
  int n = 0;
  for (const auto w : bits) n += __builtin_popcountll(w);
  return n;
}

// What each reachable pose sees, as bits over the observable cells.
struct Visibility {
  std::vector<Bits> of_pose;  // per PoseGraph index; empty for unreachable poses
  int words = 0;
  int target = 0;  // cells to see
  int observable = 0;
};

Visibility compute_visibility(const env::Maze& maze, const PoseGraph& graph, double fraction) {
  const env::ObservableCells observable(maze);
  std::vector<int> dense(observable.mask().size(), -1);
  int count = 0;
  for (std::size_t i = 0; i < dense.size(); ++i) {
    if (observable.mask()[i]) dense[i] = count++;
  }
  Visibility v;
  v.observable = count;
  v.words = (count + 63) / 64;
  // The metric's test is seen / observable >= fraction; the smallest such count.
  v.target = 0;
  while (v.target < count && static_cast<double>(v.target) / count < fraction) ++v.target;
  v.of_pose.resize(static_cast<std::size_t>(graph.size()));
  env::Environment environment(maze, env::RenderMode::SymbolicOnly);
  environment.reset();
  for (const env::Pose& pose : observable.reachable_poses()) {
    environment.teleport(pose);
    Bits bits(static_cast<std::size_t>(v.words), 0);
    for (const int cell : environment.ground_truth().visible_cells) {
      const int d = dense[static_cast<std::size_t>(cell)];
      if (d >= 0) bits[static_cast<std::size_t>(d / 64)] |= std::uint64_t{1} << (d % 64);
    }
    v.of_pose[static_cast<std::size_t>(graph.index(pose))] = std::move(bits);
  }
  return v;
}

void merge(Bits& into, const Bits& from) {
  for (std::size_t i = 0; i < into.size(); ++i) into[i] |= from[i];
}

std::optional<std::vector<env::Action>> exact_tour(const PoseGraph& graph, const Visibility& v, const env::Pose& from, int limit) {
  struct Node {
    int pose;
    Bits seen;
    int parent;
    env::Action via;
  };
  std::vector<Node> nodes;
  std::unordered_map<std::string, int> index;
  auto key = [&](int pose, const Bits& seen) {
    std::string k(sizeof(int) + seen.size() * sizeof(std::uint64_t), '\0');
    std::memcpy(&k[0], &pose, sizeof(int));
    std::memcpy(&k[sizeof(int)], seen.data(), seen.size() * sizeof(std::uint64_t));
    return k;
  };
  const int root = graph.index(from);
  nodes.push_back({root, v.of_pose[static_cast<std::size_t>(root)], -1, env::Action::NoOp});
  index.emplace(key(root, nodes[0].seen), 0);
  static constexpr env::Action kMoves[3] = {env::Action::Forward, env::Action::TurnLeft, env::Action::TurnRight};
  for (std::size_t head = 0; head < nodes.size(); ++head) {
    if (popcount(nodes[head].seen) >= v.target) {
      std::vector<env::Action> actions;
      for (int s = static_cast<int>(head); nodes[static_cast<std::size_t>(s)].parent >= 0; s = nodes[static_cast<std::size_t>(s)].parent) {
        actions.push_back(nodes[static_cast<std::size_t>(s)].via);
      }
      std::reverse(actions.begin(), actions.end());
      return actions;
    }
    for (const env::Action a : kMoves) {
      const int next = graph.index(graph.next(graph.pose(nodes[head].pose), a));
      if (next == nodes[head].pose) continue;
      Bits seen = nodes[head].seen;
      merge(seen, v.of_pose[static_cast<std::size_t>(next)]);
      if (!index.emplace(key(next, seen), static_cast<int>(nodes.size())).second) continue;
      nodes.push_back({next, std::move(seen), static_cast<int>(head), a});
      if (static_cast<int>(nodes.size()) > limit) return std::nullopt;
    }
  }
  return std::vector<env::Action>{};  // exhausted: cannot be reached (caller checks)
}

// One greedy tour; empty optional when it gets stuck before the target.
std::optional<std::vector<env::Action>> greedy_tour(const PoseGraph& graph, const Visibility& v, const env::Pose& from, double lambda) {
  env::Pose pose = from;
  Bits seen = v.of_pose[static_cast<std::size_t>(graph.index(from))];
  std::vector<env::Action> tour;
  while (popcount(seen) < v.target) {
    const PoseGraph::Tree tree = graph.search(pose);
    double best_score = 0.0;
    int best = -1;
    for (int i = 0; i < graph.size(); ++i) {
      const int d = tree.distance[static_cast<std::size_t>(i)];
      if (d <= 0 || v.of_pose[static_cast<std::size_t>(i)].empty()) continue;
      int gain = 0;
      const Bits& b = v.of_pose[static_cast<std::size_t>(i)];
      for (std::size_t w = 0; w < b.size(); ++w) gain += __builtin_popcountll(b[w] & ~seen[w]);
      const double score = gain / (d + lambda);
      if (gain > 0 && score > best_score) {
        best_score = score;
        best = i;
      }
    }
    if (best < 0) return std::nullopt;
    // Walk the leg, counting what the poses along it see, and stop early once the target is met.
    for (const env::Action a : tree.path_to(best)) {
      pose = graph.next(pose, a);
      tour.push_back(a);
      merge(seen, v.of_pose[static_cast<std::size_t>(graph.index(pose))]);
      if (popcount(seen) >= v.target) break;
    }
  }
  return tour;
}

// The frontier agent's own tour, run on the true maze: a candidate that greedy tours sometimes
// lose to, so that the oracle is never beaten by the frontier baseline from the same pose.
std::optional<std::vector<env::Action>> frontier_tour(const env::Maze& maze, const PoseGraph& graph, const Visibility& v,
                                                      const env::Pose& from) {
  constexpr int kMaxSteps = 20000;
  env::Maze m = maze;
  m.start = from;
  env::Environment environment(m, env::RenderMode::SymbolicOnly);
  FrontierAgent frontier;
  frontier.begin_episode(agent::TaskInfo{}, environment.reset());
  Bits seen = v.of_pose[static_cast<std::size_t>(graph.index(from))];
  std::vector<env::Action> tour;
  while (popcount(seen) < v.target) {
    if (static_cast<int>(tour.size()) >= kMaxSteps) return std::nullopt;
    const agent::StepOutput out = frontier.act(environment.observation());
    if (out.finished) return std::nullopt;
    environment.step(out.action);
    tour.push_back(out.action);
    const Bits& b = v.of_pose[static_cast<std::size_t>(graph.index(environment.ground_truth().pose))];
    if (!b.empty()) merge(seen, b);
  }
  return tour;
}

}  // namespace

std::optional<std::vector<env::Action>> shortest_path_to_goal(const env::Maze& maze, const env::Pose& from) {
  const PoseGraph graph(maze);
  const PoseGraph::Tree tree = graph.search(from);
  int best = -1;
  for (int i = 0; i < graph.size(); ++i) {
    const env::Pose p = graph.pose(i);
    if (tree.distance[static_cast<std::size_t>(i)] < 0 || maze.grid.at(p.x, p.y).object != env::Object::Goal) continue;
    if (best < 0 || tree.distance[static_cast<std::size_t>(i)] < tree.distance[static_cast<std::size_t>(best)]) best = i;
  }
  if (best < 0) return std::nullopt;
  return tree.path_to(best);
}

ExplorationPlan plan_exploration(const env::Maze& maze, const env::Pose& from, const ExplorationPlanOptions& options) {
  const PoseGraph graph(maze);
  const Visibility v = compute_visibility(maze, graph, options.fraction);
  ExplorationPlan plan;
  if (v.of_pose[static_cast<std::size_t>(graph.index(from))].empty()) return plan;  // not a reachable pose
  // Exact search only pays off for about a hundred cells; larger mazes blow any state limit anyway.
  if (v.words <= 2) {
    if (auto exact = exact_tour(graph, v, from, options.exact_state_limit)) {
      plan.actions = std::move(*exact);
      plan.exact = true;
      Bits seen = v.of_pose[static_cast<std::size_t>(graph.index(from))];
      env::Pose pose = from;
      for (const env::Action a : plan.actions) {
        pose = graph.next(pose, a);
        merge(seen, v.of_pose[static_cast<std::size_t>(graph.index(pose))]);
      }
      plan.reached = popcount(seen) >= v.target;
      return plan;
    }
  }
  auto consider = [&plan](std::optional<std::vector<env::Action>> tour) {
    if (tour && (!plan.reached || tour->size() < plan.actions.size())) {
      plan.actions = std::move(*tour);
      plan.reached = true;
    }
  };
  static constexpr double kLambdas[] = {0.5, 1.0, 2.0, 4.0, 8.0, 16.0};
  for (const double lambda : kLambdas) consider(greedy_tour(graph, v, from, lambda));
  consider(frontier_tour(maze, graph, v, from));
  return plan;
}

}  // namespace haif::baselines
