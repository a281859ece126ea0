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

// Builds one maze room by room, each step drawing from the RNG exactly where the reference does.
class MazeBuilder {
 public:
  MazeBuilder(const MazeConfig& config, std::uint64_t seed)
      : config_(config), rng_(LegacyRandomState::from_gym_seed(seed)), outer_(config.room_tiles + 1), corridor_(config.corridor_length),
        // The door sits corridor/2 cells before the next room's wall, as in the reference (C = 4: 2).
        door_before_next_(corridor_ / 2), door_after_prev_(corridor_ - door_before_next_),
        opening_x_below_(static_cast<std::size_t>(config.rooms_cols), 0) {
    maze_.config = config;
    maze_.seed = seed;
    maze_.grid = Grid(config.grid_width(), config.grid_height(), kBlackFloorCell);
    Grid& grid = maze_.grid;
    grid.horizontal_wall(0, 0, grid.width());
    grid.horizontal_wall(0, grid.height() - 1, grid.width());
    grid.vertical_wall(0, 0, grid.height());
    grid.vertical_wall(grid.width() - 1, 0, grid.height());
    maze_.room_of_cell.assign(grid.cells().size(), -1);
  }

  Maze build() {
    draw_goal_rooms();
    for (int r = 0; r < config_.rooms_rows; ++r) {
      opening_y_right_ = 0;
      for (int c = 0; c < config_.rooms_cols; ++c) add_room(r, c);
    }
    choose_start();
    return std::move(maze_);
  }

 private:
  void draw_goal_rooms() {
    while (static_cast<int>(goal_rooms_.size()) < config_.goal_rooms) {
      const int col = static_cast<int>(rng_.randint(0, config_.rooms_cols));
      const int row = static_cast<int>(rng_.randint(0, config_.rooms_rows));
      if (std::find(goal_rooms_.begin(), goal_rooms_.end(), std::make_pair(col, row)) == goal_rooms_.end()) goal_rooms_.emplace_back(col, row);
    }
  }

  void add_room(int r, int c) {
    const int xl = c * (outer_ + corridor_), yt = r * (outer_ + corridor_);
    const int xr = xl + outer_, yb = yt + outer_;
    const Colour colour = config_.room_colours[static_cast<std::size_t>(rng_.randint(0, static_cast<std::int64_t>(config_.room_colours.size())))];
    Room room;
    room.id = r * config_.rooms_cols + c;
    room.row = r;
    room.col = c;
    room.x0 = xl + 1;
    room.y0 = yt + 1;
    room.x1 = xr - 1;
    room.y1 = yb - 1;
    room.colour = colour;
    for (int y = room.y0; y <= room.y1; ++y)
      for (int x = room.x0; x <= room.x1; ++x) {
        maze_.grid.set(x, y, Cell{Object::Floor, colour, 0});
        maze_.room_of_cell[maze_.grid.index(x, y)] = room.id;
      }
    maze_.rooms.push_back(room);
    if (c > 0) join_left(room.id, xl, yt);
    if (c + 1 < config_.rooms_cols) open_right(xr, yt, yb);
    if (r > 0) join_above(room.id, c, xl, yt);
    if (r + 1 < config_.rooms_rows) open_below(c, xl, xr, yb);
    if (std::find(goal_rooms_.begin(), goal_rooms_.end(), std::make_pair(c, r)) != goal_rooms_.end()) place_goal(colour, xl, xr, yt, yb);
  }

  // The corridor the room to the left opened ends at this room's wall, with its door.
  void join_left(int room, int xl, int yt) {
    Grid& grid = maze_.grid;
    grid.vertical_wall(xl, yt, outer_ + 1);
    const int y = opening_y_right_;
    grid.set(xl, y, kBlackFloorCell);
    const Vec2 door{xl - door_before_next_, y};
    grid.set(door.x, door.y, kClosedDoorCell);
    maze_.doors.push_back(Door{door, room - 1, room});
    const int depth = static_cast<int>(rng_.randint(0, 2));
    options_.push_back({door, {door.x - 1, y}, depth, 0});
  }

  void open_right(int xr, int yt, int yb) {
    Grid& grid = maze_.grid;
    grid.vertical_wall(xr, yt, outer_ + 1);
    opening_y_right_ = static_cast<int>(rng_.randint(yt + 1, yb));
    grid.set(xr, opening_y_right_, kBlackFloorCell);
    grid.horizontal_wall(xr, opening_y_right_ - 1, corridor_);
    grid.horizontal_wall(xr, opening_y_right_ + 1, corridor_);
    const int depth = static_cast<int>(rng_.randint(0, 2));
    const Vec2 door{xr + door_after_prev_, opening_y_right_};
    options_.push_back({door, {door.x + 1, door.y}, depth, 2});
  }

  void join_above(int room, int c, int xl, int yt) {
    Grid& grid = maze_.grid;
    grid.horizontal_wall(xl, yt, outer_ + 1);
    const int x = opening_x_below_[static_cast<std::size_t>(c)];
    grid.set(x, yt, kBlackFloorCell);
    const Vec2 door{x, yt - door_before_next_};
    grid.set(door.x, door.y, kClosedDoorCell);
    maze_.doors.push_back(Door{door, room - config_.rooms_cols, room});
    const int depth = static_cast<int>(rng_.randint(0, 2));
    options_.push_back({door, {x, door.y - 1}, depth, 1});
  }

  void open_below(int c, int xl, int xr, int yb) {
    Grid& grid = maze_.grid;
    grid.horizontal_wall(xl, yb, outer_ + 1);
    const int x = static_cast<int>(rng_.randint(xl + 1, xr));
    opening_x_below_[static_cast<std::size_t>(c)] = x;
    grid.set(x, yb, kBlackFloorCell);
    grid.vertical_wall(x - 1, yb, corridor_);
    grid.vertical_wall(x + 1, yb, corridor_);
    const int depth = static_cast<int>(rng_.randint(0, 2));
    const Vec2 door{x, yb + door_after_prev_};
    options_.push_back({door, {x, door.y + 1}, depth, 3});
  }

  void place_goal(Colour colour, int xl, int xr, int yt, int yb) {
    const int x = static_cast<int>(rng_.randint(xl + 1, xr));
    const int y = static_cast<int>(rng_.randint(yt + 1, yb));
    maze_.grid.set(x, y, kGoalCell);
    maze_.goals.push_back(Goal{colour, {x, y}});
  }

  void choose_start() {
    if (options_.empty()) {
      // A single room has no doors (the reference cannot build it): start inside, drawn uniformly.
      const Room& room = maze_.rooms.front();
      maze_.start.x = static_cast<int>(rng_.randint(room.x0, room.x1 + 1));
      maze_.start.y = static_cast<int>(rng_.randint(room.y0, room.y1 + 1));
      maze_.start.dir = static_cast<int>(rng_.randint(0, 4));
      return;
    }
    const StartOption& option = options_[static_cast<std::size_t>(rng_.randint(0, static_cast<std::int64_t>(options_.size())))];
    int depth = option.depth;
    if (config_.start == StartMode::AtDoor) depth = 0;
    if (config_.start == StartMode::BehindDoor) depth = 1;
    const Vec2 position = depth == 0 ? option.door : option.away;
    maze_.start = Pose{position.x, position.y, option.dir};
  }

  const MazeConfig& config_;
  LegacyRandomState rng_;
  const int outer_;     // the reference's rooms_size S: interior plus one wall
  const int corridor_;
  const int door_before_next_, door_after_prev_;
  Maze maze_;
  std::vector<std::pair<int, int>> goal_rooms_;  // (col, row), in drawing order
  std::vector<StartOption> options_;
  std::vector<int> opening_x_below_;  // x* of the room above, per column
  int opening_y_right_ = 0;           // y* of the previous room in this row
};

}  // namespace

Maze generate_maze(const MazeConfig& config, std::uint64_t seed) {
  config.validate();
  return MazeBuilder(config, seed).build();
}

}  // namespace haif::env
