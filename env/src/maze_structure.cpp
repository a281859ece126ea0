#include <deque>

#include "haif/env/maze.hpp"

namespace haif::env {
namespace {

bool is_room_cell(Cell cell) {
  return (cell.object == Object::Floor && cell.colour != Colour::Black) || cell.object == Object::Goal;
}

}  // namespace

std::optional<Goal> Maze::main_goal() const {
  if (goals.empty()) return std::nullopt;
  return goals.back();
}

namespace {

// The room of connected room cells around (x, y), its cells marked in maze.room_of_cell; its
// colour is the one most of its floor cells have.
Room flood_room(Maze& maze, int x, int y) {
  const Grid& grid = maze.grid;
  Room room;
  room.id = static_cast<int>(maze.rooms.size());
  room.row = room.col = -1;
  room.x0 = room.x1 = x;
  room.y0 = room.y1 = y;
  int colour_votes[9] = {};
  std::deque<Vec2> queue{{x, y}};
  maze.room_of_cell[grid.index(x, y)] = room.id;
  while (!queue.empty()) {
    const Vec2 p = queue.front();
    queue.pop_front();
    const Cell cell = grid.at(p.x, p.y);
    if (cell.object == Object::Floor) ++colour_votes[static_cast<int>(cell.colour)];
    room.x0 = std::min(room.x0, p.x);
    room.x1 = std::max(room.x1, p.x);
    room.y0 = std::min(room.y0, p.y);
    room.y1 = std::max(room.y1, p.y);
    for (const Vec2 d : kDirectionVectors) {
      const Vec2 q{p.x + d.x, p.y + d.y};
      if (!grid.in_bounds(q.x, q.y) || !is_room_cell(grid.at(q.x, q.y))) continue;
      int& owner = maze.room_of_cell[grid.index(q.x, q.y)];
      if (owner >= 0) continue;
      owner = room.id;
      queue.push_back(q);
    }
  }
  int best = 0;
  for (int c = 1; c < 9; ++c)
    if (colour_votes[c] > colour_votes[best]) best = c;
  room.colour = static_cast<Colour>(best);
  return room;
}

// A door joins the rooms its corridor reaches: walk the black floor from the door, stopping at
// room cells and at other doors.
Door trace_door(const Maze& maze, int x, int y) {
  const Grid& grid = maze.grid;
  Door door;
  door.position = {x, y};
  std::vector<std::uint8_t> visited(grid.cells().size(), 0);
  std::deque<Vec2> queue{{x, y}};
  visited[grid.index(x, y)] = 1;
  while (!queue.empty()) {
    const Vec2 p = queue.front();
    queue.pop_front();
    for (const Vec2 d : kDirectionVectors) {
      const Vec2 q{p.x + d.x, p.y + d.y};
      if (!grid.in_bounds(q.x, q.y) || visited[grid.index(q.x, q.y)]) continue;
      visited[grid.index(q.x, q.y)] = 1;
      const int room = maze.room_of_cell[grid.index(q.x, q.y)];
      if (room >= 0) {
        if (door.room_a < 0) {
          door.room_a = room;
        } else if (door.room_b < 0 && room != door.room_a) {
          door.room_b = room;
        }
        continue;
      }
      if (grid.at(q.x, q.y) == kBlackFloorCell) queue.push_back(q);
    }
  }
  if (door.room_a > door.room_b && door.room_b >= 0) std::swap(door.room_a, door.room_b);
  return door;
}

}  // namespace

void derive_structure(Maze& maze) {
  const Grid& grid = maze.grid;
  const int width = grid.width(), height = grid.height();
  maze.rooms.clear();
  maze.doors.clear();
  maze.room_of_cell.assign(grid.cells().size(), -1);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (is_room_cell(grid.at(x, y)) && maze.room_of_cell[grid.index(x, y)] < 0) maze.rooms.push_back(flood_room(maze, x, y));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (grid.at(x, y).object == Object::Door) maze.doors.push_back(trace_door(maze, x, y));
  maze.goals.clear();
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (grid.at(x, y).object == Object::Goal) {
        const int room = maze.room_of_cell[grid.index(x, y)];
        maze.goals.push_back(Goal{room >= 0 ? maze.rooms[static_cast<std::size_t>(room)].colour : Colour::Black, {x, y}});
      }
}

}  // namespace haif::env
