// The door-closes suite (a changed maze: a door on the shortest way to the goal is walled up while
// the agent is put back at the start): the door chosen is on that way, its closing leaves the goal
// reachable, and the goal phase is scored against the shortest path after the change.
#include <catch2/catch.hpp>

#include <fstream>

#include "haif/baselines/factory.hpp"
#include "haif/baselines/oracle_planner.hpp"
#include "haif/eval/episode.hpp"
#include "haif/eval/suite.hpp"
#include "test_support.hpp"

namespace haif {
namespace {

nlohmann::json door_closes_episode(const std::string& agent, std::uint64_t seed) {
  agent::AgentFactory factory;
  baselines::add_baseline_agents(factory);
  eval::EpisodeSpec spec;
  spec.agent = agent;
  spec.suite = eval::Suite::DoorCloses;
  spec.maze.config.rooms_rows = 3;
  spec.maze.config.rooms_cols = 3;
  spec.maze.label = spec.maze.config.label();
  spec.seed = seed;
  return eval::run_episode(spec, factory).result;
}

TEST_CASE("door-closes walls up a door of the shortest way and scores the goal against the way left", "[eval][door_closes]") {
  for (std::uint64_t seed = 0; seed < 6; ++seed) {
    const nlohmann::json r = door_closes_episode("oracle", seed);
    INFO(r.dump());
    REQUIRE(r["closed_door"].is_array());  // a 3x3 maze joins every two neighbouring rooms: always another way
    eval::MazeSource source;
    source.config.rooms_rows = source.config.rooms_cols = 3;
    env::Maze maze = eval::build_maze(source, seed, eval::Suite::DoorCloses);
    const auto before = baselines::shortest_path_to_goal(maze, maze.start);
    const int x = r["closed_door"][0].get<int>(), y = r["closed_door"][1].get<int>();
    CHECK(maze.grid.at(x, y).object == env::Object::Door);
    maze.grid.set(x, y, env::kWallCell);
    const auto after = baselines::shortest_path_to_goal(maze, maze.start);
    REQUIRE(after);
    CHECK(r["oracle_steps"] == after->size());  // scored against the way left...
    CHECK(after->size() >= before->size());     // ...which is no shorter than the one closed
    CHECK(r["success"] == true);
    CHECK(r["steps"] == r["oracle_steps"]);     // the oracle reads the changed maze
    CHECK(r["closed_door_rooms"].size() == 2);
    // The oracle reads the changed maze: it never bumps into the door, and reports no map.
    CHECK(r["closed_door_met"] == false);
    CHECK_FALSE(r.contains("closed_door_link_removed"));
  }
  // The same seed, the same change.
  CHECK(door_closes_episode("frontier", 3)["closed_door"] == door_closes_episode("oracle", 3)["closed_door"]);
}

#ifdef HAIF_HAS_AGENT
TEST_CASE("haif run plays the changed mazes as tasks and records the change", "[eval][door_closes][cli]") {
  for (const std::string task : {"door-closes", "repaint"}) {
    const std::string dir = test::scratch_path("changed_maze_run/" + task);
    const auto r = test::run_command(test::haif_binary() + " run -q --agent count --task " + task + " --rooms 2x2 --seed 3 --no-video --out " + dir);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    std::ifstream in(dir + "/summary.json");
    const nlohmann::json summary = nlohmann::json::parse(in);
    CHECK(summary["suite"] == task);
    CHECK(summary.contains(task == "repaint" ? "repainted_to" : "closed_door"));
  }
}
#endif

}  // namespace
}  // namespace haif
