#pragma once
// The text map format for hand-made mazes (documented in docs/MAP_FORMAT.md):
//
//   haif-map 1
//   size <width> <height>
//   start <x> <y> <east|south|west|north>
//   [max_steps <n>]
//   [block <x> <y>]...   doors the `detour` suite walls up after the exploration
//   <height lines of width characters>
//
// '#' wall, '.' black floor (corridors, openings, void), 'D' door (closed), 'W' white goal
// tile, 'r' 'g' 'b' 'p' 'y' 'e' red, green, blue, purple, yellow, grey room floor. Lines that
// start with ';' are comments. Rooms and doors are derived from the grid.
#include <string>

#include "haif/env/maze.hpp"

namespace haif::env {

// Throws FormatError naming the file (or `source`) and the line.
Maze parse_map(const std::string& text, const std::string& source = "<map>");
Maze load_map(const std::string& path);
std::string format_map(const Maze& maze);
// Atomic write.
void save_map(const Maze& maze, const std::string& path);

}  // namespace haif::env
