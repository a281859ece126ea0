// The oracle is optimal: on small hand-made mazes its plans are as short as the shortest action
// sequence found by brute force on the real environment (every sequence, shortest first).
#include <catch2/catch.hpp>

#include <functional>

#include "haif/baselines/oracle_planner.hpp"
#include "haif/env/coverage.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/map_file.hpp"

using namespace haif;

namespace {

// Two 3x3 rooms joined by a door; the white tile at the far end.
const char* kTwoRooms =
    "haif-map 1\nsize 9 5\nstart 1 1 east\n"
    "#########\n"
    "#rrr#bbb#\n"
    "#rrrDbbW#\n"
    "#rrr#bbb#\n"
    "#########\n";

// An L of two rooms with a corridor and a door.
const char* kCorner =
    "haif-map 1\nsize 7 8\nstart 1 1 south\n"
    "#######\n"
    "#ggg###\n"
    "#ggg###\n"
    "#ggg..#\n"
    "####D##\n"
    "###ppp#\n"
    "###ppW#\n"
    "#######\n";

// Three rooms in a row, the middle one a different colour: a longer tour.
const char* kThreeRooms =
    "haif-map 1\nsize 13 5\nstart 1 1 west\n"
    "#############\n"
    "#rrr#bbb#ggg#\n"
    "#rrrDbbbDgWg#\n"
    "#rrr#bbb#ggg#\n"
    "#############\n";

const env::Action kActions[3] = {env::Action::TurnLeft, env::Action::TurnRight, env::Action::Forward};

// Length of the shortest action sequence after which `done` holds, trying every sequence of
// length 0, 1, 2, ... up to `limit` on a fresh environment (-1 when none is that short).
int brute_force(const env::Maze& maze, const env::Pose& start, int limit,
                const std::function<bool(const env::Environment&, const env::CoverageTracker&)>& done) {
  const env::ObservableCells observable(env::Maze{maze});
  env::Maze m = maze;
  m.start = start;
  env::Environment environment(m, env::RenderMode::SymbolicOnly);
  for (int length = 0; length <= limit; ++length) {
    std::vector<int> digits(static_cast<std::size_t>(length), 0);
    for (;;) {
      environment.reset();
      env::CoverageTracker coverage(m, observable);
      coverage.update(environment.ground_truth());
      for (const int d : digits) {
        environment.step(kActions[d]);
        coverage.update(environment.ground_truth());
      }
      if (done(environment, coverage)) return length;
      std::size_t i = 0;
      while (i < digits.size() && ++digits[i] == 3) digits[i++] = 0;
      if (i == digits.size()) break;
    }
  }
  return -1;
}

bool on_goal(const env::Environment& environment, const env::CoverageTracker&) {
  const env::Pose p = environment.ground_truth().pose;
  return environment.maze().grid.at(p.x, p.y).object == env::Object::Goal;
}

}  // namespace

TEST_CASE("the goal oracle matches brute force on hand-made mazes", "[oracle]") {
  for (const char* text : {kTwoRooms, kCorner}) {
    const env::Maze maze = env::parse_map(text);
    const env::ObservableCells observable(maze);
    int checked = 0;
    for (const env::Pose& start : observable.reachable_poses()) {
      // A sample of starts keeps the brute force (3^length sequences) short.
      if (maze.room_at(start.x, start.y) < 0 || (start.x * 7 + start.y * 3 + start.dir) % 4 != 0) continue;
      const auto path = baselines::shortest_path_to_goal(maze, start);
      REQUIRE(path.has_value());
      if (path->size() > 9) continue;
      const int expected = brute_force(maze, start, static_cast<int>(path->size()), on_goal);
      INFO("start " << start.x << "," << start.y << " dir " << start.dir);
      CHECK(expected == static_cast<int>(path->size()));
      // And the plan really gets there.
      env::Maze m = maze;
      m.start = start;
      env::Environment environment(m, env::RenderMode::SymbolicOnly);
      environment.reset();
      for (const auto a : *path) environment.step(a);
      env::CoverageTracker unused(m, observable);
      CHECK(on_goal(environment, unused));
      ++checked;
    }
    CHECK(checked >= 3);
  }
}

TEST_CASE("the exploration oracle's tour is exact and as short as brute force", "[oracle]") {
  for (const char* text : {kTwoRooms, kCorner, kThreeRooms}) {
    const env::Maze maze = env::parse_map(text);
    const auto plan = baselines::plan_exploration(maze, maze.start);
    REQUIRE(plan.reached);
    CHECK(plan.exact);
    INFO("exploration tour of " << plan.actions.size() << " actions");
    const int expected = brute_force(maze, maze.start, static_cast<int>(plan.actions.size()),
                                     [](const env::Environment&, const env::CoverageTracker& c) { return c.fraction_seen() >= 0.9; });
    CHECK(expected == static_cast<int>(plan.actions.size()));
  }
}

TEST_CASE("the greedy exploration tour reaches 90 % on generated mazes", "[oracle]") {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    env::MazeConfig config;
    const env::Maze maze = env::generate_maze(config, seed);
    const auto plan = baselines::plan_exploration(maze, maze.start);
    REQUIRE(plan.reached);
    const env::ObservableCells observable(maze);
    env::Environment environment(maze, env::RenderMode::SymbolicOnly);
    environment.reset();
    env::CoverageTracker coverage(maze, observable);
    coverage.update(environment.ground_truth());
    for (const auto a : plan.actions) {
      environment.step(a);
      coverage.update(environment.ground_truth());
    }
    CHECK(coverage.fraction_seen() >= 0.9);
    CHECK(plan.actions.size() < 200u);
  }
}
