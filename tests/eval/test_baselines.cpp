// Behaviour of the baselines behind the agent interface: frontier covers small mazes, the map
// baselines keep a goal they walked over and follow a move back to the start, every agent is
// deterministic, and the factory names its agents.
#include <catch2/catch.hpp>

#include "haif/agent/factory.hpp"
#include "haif/baselines/factory.hpp"
#include "haif/baselines/frontier.hpp"
#include "haif/core/error.hpp"
#include "haif/env/coverage.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/map_file.hpp"

using namespace haif;

namespace {

struct Run {
  double coverage = 0.0;
  int steps = 0;
  bool finished = false;
  std::vector<env::Action> actions;
};

Run explore(agent::Agent& a, env::Environment& environment, const env::Maze& maze, int budget) {
  const env::ObservableCells observable(maze);
  env::CoverageTracker coverage(maze, observable);
  agent::TaskInfo task;
  task.seed = 7;
  task.step_budget = budget;
  a.begin_episode(task, environment.reset());
  coverage.update(environment.ground_truth());
  Run run;
  while (run.steps < budget) {
    const auto out = a.act(environment.observation());
    if (out.finished) {
      run.finished = true;
      break;
    }
    environment.step(out.action);
    run.actions.push_back(out.action);
    coverage.update(environment.ground_truth());
    ++run.steps;
  }
  run.coverage = coverage.fraction_seen();
  return run;
}

agent::AgentFactory factory() {
  agent::AgentFactory f;
  baselines::add_baseline_agents(f);
  return f;
}

}  // namespace

TEST_CASE("frontier exploration covers small mazes and stops by itself", "[baselines]") {
  for (const std::string layout : {"2x2", "3x3", "2x3"}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      env::MazeConfig config;
      env::parse_room_layout(layout, config.rooms_rows, config.rooms_cols);
      const env::Maze maze = env::generate_maze(config, seed);
      env::Environment environment(maze, env::RenderMode::SymbolicOnly);
      baselines::FrontierAgent frontier;
      const int budget = config.rooms_rows * config.rooms_cols * config.room_tiles * 18;
      const Run run = explore(frontier, environment, maze, budget);
      INFO(layout << " seed " << seed << ": coverage " << run.coverage << " in " << run.steps << " steps");
      CHECK(run.finished);
      CHECK(run.coverage >= 0.97);
    }
  }
}

TEST_CASE("every baseline is deterministic for a seed", "[baselines]") {
  const auto f = factory();
  const env::Maze maze = env::generate_maze(env::MazeConfig{}, 5);
  for (const auto& name : f.names()) {
    std::vector<env::Action> first;
    for (int repeat = 0; repeat < 2; ++repeat) {
      env::Environment environment(maze, env::RenderMode::SymbolicOnly);
      agent::AgentContext context;
      if (f.privileged(name)) context.privileged_environment = &environment;
      auto a = f.create(name, context);
      const Run run = explore(*a, environment, maze, 300);
      if (repeat == 0) first = run.actions;
      INFO(name);
      CHECK(run.actions == first);
      CHECK(!run.actions.empty());
    }
  }
}

TEST_CASE("the factory lists the baselines and rejects unknown names", "[baselines]") {
  const auto f = factory();
  CHECK(f.names() == std::vector<std::string>{"bounce", "count", "frontier", "oracle", "random"});
  CHECK(f.privileged("oracle"));
  CHECK_FALSE(f.privileged("frontier"));
  CHECK_THROWS_AS(f.create("dreamer", {}), UsageError);
  CHECK_THROWS_AS(f.create("oracle", {}), Error);  // the oracle needs the environment
  agent::AgentFactory g;
  baselines::add_baseline_agents(g);
  CHECK_THROWS_AS(baselines::add_baseline_agents(g), Error);
}

TEST_CASE("a map baseline keeps a goal it walked over and uses it after a return to the start", "[baselines]") {
  // The start faces the white tile; exploring walks across it, then the goal task starts back
  // at the start: frontier must head straight back (the view shows its own cell as empty).
  const env::Maze maze = env::parse_map(
      "haif-map 1\nsize 9 5\nstart 1 2 east\n"
      "#########\n"
      "#rrr#bbb#\n"
      "#rWrDbbb#\n"
      "#rrr#bbb#\n"
      "#########\n");
  env::Environment environment(maze, env::RenderMode::SymbolicOnly);
  baselines::FrontierAgent frontier;
  const Run run = explore(frontier, environment, maze, 200);
  REQUIRE(run.finished);
  environment.teleport(maze.start);
  agent::TaskInfo task;
  task.task = agent::Task::ReachGoal;
  task.returned_to_start = true;
  frontier.change_task(task, environment.observation());
  int steps = 0;
  while (steps < 20) {
    const auto out = frontier.act(environment.observation());
    if (out.finished) break;
    environment.step(out.action);
    ++steps;
  }
  const env::Pose p = environment.ground_truth().pose;
  CHECK(maze.grid.at(p.x, p.y).object == env::Object::Goal);
  CHECK(steps == 1);
}
