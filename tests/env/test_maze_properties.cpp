// Properties over >= 1000 seeds per configuration family, and a sweep of every layout from 1x1 to
// 8x8 rooms with 3..10-tile rooms.
#include <deque>

#include <catch2/catch.hpp>

#include "haif/core/hash.hpp"
#include "haif/core/rng.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/grid_search.hpp"

using namespace haif;
using namespace haif::env;

namespace {

// Cells reachable from the start, doors counted as passable (they open when faced).
std::vector<std::uint8_t> reachable_cells(const Maze& maze) {
  const Grid& grid = maze.grid;
  std::vector<std::uint8_t> reached(grid.cells().size(), 0);
  std::deque<Vec2> queue{{maze.start.x, maze.start.y}};
  reached[grid.index(maze.start.x, maze.start.y)] = 1;
  while (!queue.empty()) {
    const Vec2 p = queue.front();
    queue.pop_front();
    for (const Vec2 d : kDirectionVectors) {
      const Vec2 q{p.x + d.x, p.y + d.y};
      if (!grid.in_bounds(q.x, q.y) || reached[grid.index(q.x, q.y)]) continue;
      const Cell c = grid.at(q.x, q.y);
      if (!is_standable(c)) continue;
      reached[grid.index(q.x, q.y)] = 1;
      queue.push_back(q);
    }
  }
  return reached;
}

void check_maze(const Maze& maze) {
  const Grid& grid = maze.grid;
  const MazeConfig& c = maze.config;
  REQUIRE(grid.width() == c.grid_width());
  REQUIRE(grid.height() == c.grid_height());
  REQUIRE(static_cast<int>(maze.rooms.size()) == c.room_count());
  REQUIRE(static_cast<int>(maze.doors.size()) == c.rooms_rows * (c.rooms_cols - 1) + c.rooms_cols * (c.rooms_rows - 1));
  REQUIRE(static_cast<int>(maze.goals.size()) == c.goal_rooms);

  const auto reached = reachable_cells(maze);
  for (const Room& room : maze.rooms) {
    for (int y = room.y0; y <= room.y1; ++y)
      for (int x = room.x0; x <= room.x1; ++x) REQUIRE(reached[grid.index(x, y)]);
  }
  for (const Goal& goal : maze.goals) {
    REQUIRE(grid.at(goal.position.x, goal.position.y) == kGoalCell);
    REQUIRE(reached[grid.index(goal.position.x, goal.position.y)]);
  }

  // Each door sits in the middle of a five-cell corridor: two black cells, then the wall opening,
  // on both sides along the corridor, corridor walls beside it.
  for (const Door& door : maze.doors) {
    const Vec2 p = door.position;
    REQUIRE(grid.at(p.x, p.y) == kClosedDoorCell);
    const bool horizontal = grid.at(p.x - 1, p.y) == kBlackFloorCell && grid.at(p.x + 1, p.y) == kBlackFloorCell;
    const Vec2 along = horizontal ? Vec2{1, 0} : Vec2{0, 1};
    const Vec2 across{along.y, along.x};
    for (int side : {-1, 1}) {
      REQUIRE(grid.at(p.x + side * along.x, p.y + side * along.y) == kBlackFloorCell);
      REQUIRE(grid.at(p.x + 2 * side * along.x, p.y + 2 * side * along.y) == kBlackFloorCell);  // the opening
      const int room = maze.room_at(p.x + 3 * side * along.x, p.y + 3 * side * along.y);
      REQUIRE(room >= 0);
      REQUIRE((room == door.room_a || room == door.room_b));
      REQUIRE(grid.at(p.x + side * across.x, p.y + side * across.y) == kWallCell);
    }
  }

  // The start: on a door or one tile behind it, facing the room beyond the door; inside the room
  // when there is no door.
  const Pose s = maze.start;
  if (maze.doors.empty()) {
    REQUIRE(maze.room_at(s.x, s.y) == 0);
    return;
  }
  const Vec2 f = direction_vector(s.dir);
  const bool on_door = grid.at(s.x, s.y).object == Object::Door;
  const bool behind_door = grid.at(s.x + f.x, s.y + f.y).object == Object::Door && grid.at(s.x, s.y) == kBlackFloorCell;
  REQUIRE((on_door || behind_door));
  const int ahead = on_door ? 3 : 4;
  REQUIRE(maze.room_at(s.x + ahead * f.x, s.y + ahead * f.y) >= 0);
  if (c.start == StartMode::AtDoor) REQUIRE(on_door);
  if (c.start == StartMode::BehindDoor) REQUIRE(behind_door);
}

std::string episode_digest(const Maze& maze, std::uint64_t action_seed) {
  Environment environment(maze);
  Rng rng(action_seed);
  std::string bytes;
  for (int t = 0; t < 300; ++t) {
    const auto& obs = environment.step(static_cast<Action>(rng.uniform_int(0, 3)));
    bytes.append(reinterpret_cast<const char*>(obs.rgb.data()), obs.rgb.size());
    bytes.push_back(static_cast<char>(obs.collision));
    bytes.append(reinterpret_cast<const char*>(&obs.odometry), sizeof obs.odometry);
  }
  return sha256_hex(bytes);
}

}  // namespace

TEST_CASE("maze properties hold over 1000 seeds per configuration family", "[env][maze]") {
  const std::pair<int, int> layouts[] = {{2, 2}, {3, 3}, {3, 4}, {4, 5}};
  for (int tiles : {4, 5, 6, 7, 8}) {
    for (const auto& [rows, cols] : layouts) {
      MazeConfig config;
      config.room_tiles = tiles;
      config.rooms_rows = rows;
      config.rooms_cols = cols;
      INFO(rows << "x" << cols << " rooms of " << tiles << " tiles");
      for (std::uint64_t seed = 0; seed < 1000; ++seed) {
        INFO("seed " << seed);
        check_maze(generate_maze(config, seed));
      }
    }
  }
}

TEST_CASE("maze properties hold for the start modes, several goal rooms and other palettes", "[env][maze]") {
  for (StartMode mode : {StartMode::AtDoor, StartMode::BehindDoor}) {
    MazeConfig config;
    config.start = mode;
    config.goal_rooms = 6;
    config.room_colours = {Colour::Yellow, Colour::Grey};
    for (std::uint64_t seed = 0; seed < 1000; ++seed) check_maze(generate_maze(config, seed));
    // Forcing a start mode only moves the agent: the layout is the reference's.
    MazeConfig reference = config;
    reference.start = StartMode::Reference;
    CHECK(generate_maze(config, 5).grid == generate_maze(reference, 5).grid);
  }
}

TEST_CASE("every layout from 1x1 to 8x8 rooms with 3..10-tile rooms builds", "[env][maze]") {
  for (int rows = 1; rows <= 8; ++rows)
    for (int cols = 1; cols <= 8; ++cols)
      for (int tiles = 3; tiles <= 10; ++tiles) {
        MazeConfig config;
        config.rooms_rows = rows;
        config.rooms_cols = cols;
        config.room_tiles = tiles;
        INFO(rows << "x" << cols << " rooms of " << tiles << " tiles");
        for (std::uint64_t seed : {0ULL, 1ULL, 99999ULL}) check_maze(generate_maze(config, seed));
      }
}

TEST_CASE("same seed, same maze and same episode; another seed, another maze", "[env][maze]") {
  MazeConfig config;
  config.rooms_rows = 4;
  config.rooms_cols = 5;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const Maze a = generate_maze(config, seed), b = generate_maze(config, seed);
    REQUIRE(a.grid == b.grid);
    REQUIRE(a.start == b.start);
    REQUIRE(episode_digest(a, seed) == episode_digest(b, seed));
    REQUIRE_FALSE(generate_maze(config, seed + 1).grid == a.grid);
  }
}
