// Room-maze generation in the reference's exact order of RNG draws (REFERENCE.md §1.3): any change
// to the order or number of draws breaks seed compatibility, which the fixture tests check.
#include <algorithm>

#include "haif/core/rng.hpp"
#include "haif/env/maze.hpp"

namespace haif::env {
namespace {

struct StartOption {
  Vec2 door;
  Vec2 away;  // one step from the door away from the room it faces
  int depth;  // the reference's draw: 0 on the door, 1 behind it
  int dir;
};

}  // namespace

Maze generate_maze(const MazeConfig& config, std::uint64_t seed) {
  config.validate();
  const int rows = config.rooms_rows;
  const int cols = config.rooms_cols;
  const int outer = config.room_tiles + 1;  // the reference's rooms_size S: interior plus one wall
  const int corridor = config.corridor_length;
  // The door sits corridor/2 cells before the next room's wall, as in the reference (C = 4: 2).
  const int door_before_next = corridor / 2;
  const int door_after_prev = corridor - door_before_next;

  Maze maze;
  maze.config = config;
  maze.seed = seed;
  maze.grid = Grid(config.grid_width(), config.grid_height(), kBlackFloorCell);
  Grid& grid = maze.grid;
  const int width = grid.width(), height = grid.height();
  grid.horizontal_wall(0, 0, width);
  grid.horizontal_wall(0, height - 1, width);
  grid.vertical_wall(0, 0, height);
  grid.vertical_wall(width - 1, 0, height);

  LegacyRandomState rng = LegacyRandomState::from_gym_seed(seed);

  std::vector<std::pair<int, int>> goal_rooms;  // (col, row), in drawing order
  while (static_cast<int>(goal_rooms.size()) < config.goal_rooms) {
    const int col = static_cast<int>(rng.randint(0, cols));
    const int row = static_cast<int>(rng.randint(0, rows));
    if (std::find(goal_rooms.begin(), goal_rooms.end(), std::make_pair(col, row)) == goal_rooms.end()) {
      goal_rooms.emplace_back(col, row);
    }
  }

  std::vector<StartOption> options;
  std::vector<int> opening_x_below(static_cast<std::size_t>(cols), 0);  // x* of the room above, per column
  maze.room_of_cell.assign(grid.cells().size(), -1);
  const int palette = static_cast<int>(config.room_colours.size());

  for (int r = 0; r < rows; ++r) {
    int opening_y_right = 0;  // y* of the previous room in this row
    for (int c = 0; c < cols; ++c) {
      const int xl = c * (outer + corridor), yt = r * (outer + corridor);
      const int xr = xl + outer, yb = yt + outer;
      const Colour colour = config.room_colours[static_cast<std::size_t>(rng.randint(0, palette))];
      Room room;
      room.id = r * cols + c;
      room.row = r;
      room.col = c;
      room.x0 = xl + 1;
      room.y0 = yt + 1;
      room.x1 = xr - 1;
      room.y1 = yb - 1;
      room.colour = colour;
      for (int y = room.y0; y <= room.y1; ++y)
        for (int x = room.x0; x <= room.x1; ++x) {
          grid.set(x, y, Cell{Object::Floor, colour, 0});
          maze.room_of_cell[grid.index(x, y)] = room.id;
        }
      maze.rooms.push_back(room);

      if (c > 0) {
        grid.vertical_wall(xl, yt, outer + 1);
        const int y = opening_y_right;
        grid.set(xl, y, kBlackFloorCell);
        const Vec2 door{xl - door_before_next, y};
        grid.set(door.x, door.y, kClosedDoorCell);
        maze.doors.push_back(Door{door, room.id - 1, room.id});
        const int depth = static_cast<int>(rng.randint(0, 2));
        options.push_back({door, {door.x - 1, y}, depth, 0});
      }
      if (c + 1 < cols) {
        grid.vertical_wall(xr, yt, outer + 1);
        opening_y_right = static_cast<int>(rng.randint(yt + 1, yb));
        grid.set(xr, opening_y_right, kBlackFloorCell);
        grid.horizontal_wall(xr, opening_y_right - 1, corridor);
        grid.horizontal_wall(xr, opening_y_right + 1, corridor);
        const int depth = static_cast<int>(rng.randint(0, 2));
        const Vec2 door{xr + door_after_prev, opening_y_right};
        options.push_back({door, {door.x + 1, door.y}, depth, 2});
      }
      if (r > 0) {
        grid.horizontal_wall(xl, yt, outer + 1);
        const int x = opening_x_below[static_cast<std::size_t>(c)];
        grid.set(x, yt, kBlackFloorCell);
        const Vec2 door{x, yt - door_before_next};
        grid.set(door.x, door.y, kClosedDoorCell);
        maze.doors.push_back(Door{door, room.id - cols, room.id});
        const int depth = static_cast<int>(rng.randint(0, 2));
        options.push_back({door, {x, door.y - 1}, depth, 1});
      }
      if (r + 1 < rows) {
        grid.horizontal_wall(xl, yb, outer + 1);
        const int x = static_cast<int>(rng.randint(xl + 1, xr));
        opening_x_below[static_cast<std::size_t>(c)] = x;
        grid.set(x, yb, kBlackFloorCell);
        grid.vertical_wall(x - 1, yb, corridor);
        grid.vertical_wall(x + 1, yb, corridor);
        const int depth = static_cast<int>(rng.randint(0, 2));
        const Vec2 door{x, yb + door_after_prev};
        options.push_back({door, {x, door.y + 1}, depth, 3});
      }
      if (std::find(goal_rooms.begin(), goal_rooms.end(), std::make_pair(c, r)) != goal_rooms.end()) {
        const int x = static_cast<int>(rng.randint(xl + 1, xr));
        const int y = static_cast<int>(rng.randint(yt + 1, yb));
        grid.set(x, y, kGoalCell);
        maze.goals.push_back(Goal{colour, {x, y}});
      }
    }
  }

  if (options.empty()) {
    // A single room has no doors (the reference cannot build it): start inside, drawn uniformly.
    const Room& room = maze.rooms.front();
    maze.start.x = static_cast<int>(rng.randint(room.x0, room.x1 + 1));
    maze.start.y = static_cast<int>(rng.randint(room.y0, room.y1 + 1));
    maze.start.dir = static_cast<int>(rng.randint(0, 4));
    return maze;
  }
  const StartOption& option = options[static_cast<std::size_t>(rng.randint(0, static_cast<std::int64_t>(options.size())))];
  int depth = option.depth;
  if (config.start == StartMode::AtDoor) depth = 0;
  if (config.start == StartMode::BehindDoor) depth = 1;
  const Vec2 position = depth == 0 ? option.door : option.away;
  maze.start = Pose{position.x, position.y, option.dir};
  return maze;
}

}  // namespace haif::env
