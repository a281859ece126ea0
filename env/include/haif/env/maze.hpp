#pragma once
// A generated or loaded maze: the grid plus the structure the rest of haif needs (rooms, doors,
// start, goals). Generation reproduces the reference seed for seed (REFERENCE.md §1.3, §8).
#include <cstdint>
#include <optional>
#include <vector>

#include "haif/env/grid.hpp"
#include "haif/env/maze_config.hpp"

namespace haif::env {

struct Room {
  int id = 0;
  int row = 0;  // layout position; -1 for rooms of a hand-made map without a layout
  int col = 0;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // interior, inclusive
  Colour colour = Colour::Black;
  bool contains(int x, int y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

struct Door {
  Vec2 position;
  int room_a = -1;  // the rooms the corridor joins (-1 when unknown)
  int room_b = -1;
};

struct Goal {
  Colour room_colour = Colour::Black;  // floor colour of the room holding it
  Vec2 position;
};

struct Maze {
  MazeConfig config;
  std::uint64_t seed = 0;
  Grid grid;
  Pose start;
  std::vector<Goal> goals;  // in placement order; the reference's `goal` is the last one
  std::vector<Room> rooms;
  std::vector<Door> doors;
  std::vector<int> room_of_cell;  // per cell: room id of an interior cell, else -1
  // Doors a changed-maze suite walls up (the `detour` suite's block; a map file's 'block' lines).
  std::vector<Vec2> blocks;

  int room_at(int x, int y) const { return grid.in_bounds(x, y) ? room_of_cell[grid.index(x, y)] : -1; }
  std::optional<Goal> main_goal() const;
};

// Throws ConfigError for an invalid config.
Maze generate_maze(const MazeConfig& config, std::uint64_t seed);

// Rebuilds rooms, doors and room_of_cell from a grid: rooms are the 4-connected components of
// coloured floor and goal cells (ids in row-major order of their first cell); a door joins the
// rooms reached from its two open sides. Used for hand-made maps.
void derive_structure(Maze& maze);

}  // namespace haif::env
