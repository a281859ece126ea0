// Coverage bookkeeping: an agent that visits every reachable pose sees every observable cell,
// and nothing it sees lies outside the observable set.
#include <catch2/catch.hpp>

#include "haif/env/coverage.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/map_file.hpp"
#include "test_support.hpp"

using namespace haif;
using namespace haif::env;

namespace {

void check_full_tour(const Maze& maze) {
  const ObservableCells observable(maze);
  CoverageTracker tracker(maze, observable);
  Environment environment(maze, RenderMode::SymbolicOnly);
  environment.reset();
  tracker.update(environment.ground_truth());
  CHECK(tracker.fraction_seen() > 0.0);
  CHECK(tracker.fraction_seen() < 0.5);
  for (const Pose& pose : observable.reachable_poses()) {
    environment.teleport(pose);
    for (int cell : environment.ground_truth().visible_cells) REQUIRE(observable.mask()[static_cast<std::size_t>(cell)]);
    tracker.update(environment.ground_truth());
  }
  CHECK(tracker.cells_seen() == observable.count());
  CHECK(tracker.fraction_seen() == 1.0);
  CHECK(tracker.all_rooms_entered());
  CHECK(tracker.rooms_entered() == static_cast<int>(maze.rooms.size()));
}

}  // namespace

TEST_CASE("visiting every reachable pose sees every observable cell", "[env][coverage]") {
  MazeConfig config;
  for (const auto& [rows, cols] : {std::pair{2, 2}, std::pair{3, 3}, std::pair{4, 5}}) {
    config.rooms_rows = rows;
    config.rooms_cols = cols;
    for (std::uint64_t seed = 0; seed < 5; ++seed) check_full_tour(generate_maze(config, seed));
  }
  check_full_tour(load_map(test::source_dir() + "/env/maps/aliased_2x2.map"));
}

TEST_CASE("room interiors and walls around them are observable, the void behind walls is not", "[env][coverage]") {
  MazeConfig config;
  const Maze maze = generate_maze(config, 11);
  const ObservableCells observable(maze);
  for (const Room& room : maze.rooms)
    for (int y = room.y0 - 1; y <= room.y1 + 1; ++y)
      for (int x = room.x0 - 1; x <= room.x1 + 1; ++x) REQUIRE(observable.mask()[static_cast<std::size_t>(maze.grid.index(x, y))]);
  CHECK(observable.count() < maze.grid.width() * maze.grid.height());
}
