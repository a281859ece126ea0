#pragma once
// The maze flags shared by every command that builds a maze: --rooms, --room-size, --seed,
// --config (JSON with a "maze" section) and --map (text map file).
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "haif/env/coverage.hpp"
#include "haif/env/maze.hpp"

namespace haif::tools {

struct MazeOptions {
  std::string rooms;  // "4x5"; empty: the config's
  int room_size = 0;  // 0: the config's
  std::uint64_t seed = 0;
  std::string config_path;
  std::string map_path;
  std::string start;  // reference, at_door, behind_door

  env::MazeConfig config() const;
  env::Maze build() const;
};

void add_maze_options(CLI::App& app, MazeOptions& options);
// A few lines: layout, grid, start, goal, rooms, doors, observable cells.
std::string describe_maze(const env::Maze& maze, const env::ObservableCells& observable);

}  // namespace haif::tools
