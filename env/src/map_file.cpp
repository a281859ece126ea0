#include "haif/env/map_file.hpp"

#include <sstream>
#include <vector>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/env/grid_search.hpp"

namespace haif::env {
namespace {

struct Glyph {
  char symbol;
  Cell cell;
};

constexpr Glyph kGlyphs[] = {
    {'#', kWallCell},
    {'.', kBlackFloorCell},
    {'D', kClosedDoorCell},
    {'W', kGoalCell},
    {'r', {Object::Floor, Colour::Red, 0}},
    {'g', {Object::Floor, Colour::Green, 0}},
    {'b', {Object::Floor, Colour::Blue, 0}},
    {'p', {Object::Floor, Colour::Purple, 0}},
    {'y', {Object::Floor, Colour::Yellow, 0}},
    {'e', {Object::Floor, Colour::Grey, 0}},
};

[[noreturn]] void fail(const std::string& source, int line, const std::string& message) {
  throw FormatError(source + ":" + std::to_string(line) + ": " + message);
}

}  // namespace

Maze parse_map(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  std::vector<std::string> rows;
  int width = -1, height = -1;
  bool have_start = false, have_header = false;
  Maze maze;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty() && line[0] == ';') continue;
    if (!have_header) {
      if (line.empty()) continue;
      if (line != "haif-map 1") fail(source, line_number, "expected the header 'haif-map 1', got '" + line + "'");
      have_header = true;
      continue;
    }
    if (rows.empty() && line.empty()) continue;
    if (width < 0 || !have_start || (rows.empty() && line.rfind("max_steps ", 0) == 0)) {
      std::istringstream fields(line);
      std::string key;
      fields >> key;
      if (key == "size") {
        if (!(fields >> width >> height) || width < 3 || height < 3 || width > 512 || height > 512) {
          fail(source, line_number, "expected 'size <width> <height>' with sizes in 3..512");
        }
      } else if (key == "start") {
        std::string dir;
        if (!(fields >> maze.start.x >> maze.start.y >> dir)) fail(source, line_number, "expected 'start <x> <y> <direction>'");
        const auto parsed = parse_direction(dir);
        if (!parsed) fail(source, line_number, "unknown direction '" + dir + "' (east, south, west, north)");
        maze.start.dir = *parsed;
        have_start = true;
      } else if (key == "max_steps") {
        if (!(fields >> maze.config.max_steps) || maze.config.max_steps < 1) fail(source, line_number, "expected 'max_steps <n>' with n >= 1");
      } else {
        fail(source, line_number, "expected 'size', 'start' or 'max_steps', got '" + key + "'");
      }
      std::string extra;
      if (fields >> extra) fail(source, line_number, "unexpected '" + extra + "' at the end of the line");
      continue;
    }
    if (static_cast<int>(rows.size()) == height) {
      if (line.empty()) continue;
      fail(source, line_number, "more than the " + std::to_string(height) + " grid rows declared by 'size'");
    }
    if (static_cast<int>(line.size()) != width) {
      fail(source, line_number, "grid row has " + std::to_string(line.size()) + " characters, expected " + std::to_string(width));
    }
    rows.push_back(line);
  }
  if (!have_header) fail(source, line_number, "empty file: expected the header 'haif-map 1'");
  if (width < 0) fail(source, line_number, "missing 'size <width> <height>'");
  if (!have_start) fail(source, line_number, "missing 'start <x> <y> <direction>'");
  if (static_cast<int>(rows.size()) != height) {
    fail(source, line_number, "truncated: " + std::to_string(rows.size()) + " of " + std::to_string(height) + " grid rows");
  }

  maze.grid = Grid(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const char symbol = rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
      bool known = false;
      for (const Glyph& glyph : kGlyphs) {
        if (glyph.symbol != symbol) continue;
        maze.grid.set(x, y, glyph.cell);
        known = true;
      }
      if (!known) {
        fail(source, static_cast<int>(line_number - height + y + 1),
             std::string("unknown cell '") + symbol + "' at x = " + std::to_string(x) + " (legend: # . D W r g b p y e)");
      }
    }
  }
  for (int x = 0; x < width; ++x)
    if (maze.grid.at(x, 0) != kWallCell || maze.grid.at(x, height - 1) != kWallCell) fail(source, line_number, "the border must be walls");
  for (int y = 0; y < height; ++y)
    if (maze.grid.at(0, y) != kWallCell || maze.grid.at(width - 1, y) != kWallCell) fail(source, line_number, "the border must be walls");
  const Cell start_cell = maze.grid.at(maze.start.x, maze.start.y);
  if (!maze.grid.in_bounds(maze.start.x, maze.start.y) || !is_standable(start_cell)) {
    fail(source, line_number, "the start (" + std::to_string(maze.start.x) + ", " + std::to_string(maze.start.y) + ") is not a floor or door cell");
  }
  derive_structure(maze);
  maze.config.goal_rooms = static_cast<int>(maze.goals.size());
  return maze;
}

Maze load_map(const std::string& path) { return parse_map(read_file(path), path); }

std::string format_map(const Maze& maze) {
  std::ostringstream out;
  out << "haif-map 1\n";
  out << "size " << maze.grid.width() << ' ' << maze.grid.height() << '\n';
  out << "start " << maze.start.x << ' ' << maze.start.y << ' ' << direction_name(maze.start.dir) << '\n';
  if (maze.config.max_steps > 0) out << "max_steps " << maze.config.max_steps << '\n';
  for (int y = 0; y < maze.grid.height(); ++y) {
    for (int x = 0; x < maze.grid.width(); ++x) {
      Cell cell = maze.grid.at(x, y);
      if (cell.object == Object::Door) cell = kClosedDoorCell;
      char symbol = '?';
      for (const Glyph& glyph : kGlyphs)
        if (glyph.cell == cell) symbol = glyph.symbol;
      if (symbol == '?') throw Error("format_map: cell at (" + std::to_string(x) + ", " + std::to_string(y) + ") has no map symbol");
      out << symbol;
    }
    out << '\n';
  }
  return out.str();
}

void save_map(const Maze& maze, const std::string& path) { write_file_atomic(path, format_map(maze)); }

}  // namespace haif::env
