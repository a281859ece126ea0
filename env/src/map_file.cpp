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

// What the text says, before it becomes a grid: the declared size, start and budget, and the
// grid rows, each error naming its line.
struct MapText {
  std::vector<std::string> rows;
  int width = -1, height = -1;
  bool have_start = false, have_header = false;
  int last_line = 0;
  Maze maze;  // start, config.max_steps and blocks
  std::vector<int> block_lines;  // the line of each block, for its error
};

bool is_optional_header(const std::string& line) { return line.rfind("max_steps ", 0) == 0 || line.rfind("block ", 0) == 0; }

// One line of the header block: 'size', 'start', 'max_steps' or 'block'.
void read_header_line(const std::string& line, const std::string& source, int line_number, MapText& m) {
  std::istringstream fields(line);
  std::string key;
  fields >> key;
  if (key == "size") {
    if (!(fields >> m.width >> m.height) || m.width < 3 || m.height < 3 || m.width > 512 || m.height > 512) {
      fail(source, line_number, "expected 'size <width> <height>' with sizes in 3..512");
    }
  } else if (key == "start") {
    std::string dir;
    if (!(fields >> m.maze.start.x >> m.maze.start.y >> dir)) fail(source, line_number, "expected 'start <x> <y> <direction>'");
    const auto parsed = parse_direction(dir);
    if (!parsed) fail(source, line_number, "unknown direction '" + dir + "' (east, south, west, north)");
    m.maze.start.dir = *parsed;
    m.have_start = true;
  } else if (key == "max_steps") {
    if (!(fields >> m.maze.config.max_steps) || m.maze.config.max_steps < 1) fail(source, line_number, "expected 'max_steps <n>' with n >= 1");
  } else if (key == "block") {
    Vec2 door;
    if (!(fields >> door.x >> door.y)) fail(source, line_number, "expected 'block <x> <y>'");
    m.maze.blocks.push_back(door);
    m.block_lines.push_back(line_number);
  } else {
    fail(source, line_number, "expected 'size', 'start', 'max_steps' or 'block', got '" + key + "'");
  }
  std::string extra;
  if (fields >> extra) fail(source, line_number, "unexpected '" + extra + "' at the end of the line");
}

MapText read_map_text(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  MapText m;
  int& line_number = m.last_line;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!line.empty() && line[0] == ';') continue;
    if (!m.have_header) {
      if (line.empty()) continue;
      if (line != "haif-map 1") fail(source, line_number, "expected the header 'haif-map 1', got '" + line + "'");
      m.have_header = true;
      continue;
    }
    if (m.rows.empty() && line.empty()) continue;
    if (m.width < 0 || !m.have_start || (m.rows.empty() && is_optional_header(line))) {
      read_header_line(line, source, line_number, m);
      continue;
    }
    if (static_cast<int>(m.rows.size()) == m.height) {
      if (line.empty()) continue;
      fail(source, line_number, "more than the " + std::to_string(m.height) + " grid rows declared by 'size'");
    }
    if (static_cast<int>(line.size()) != m.width) {
      fail(source, line_number, "grid row has " + std::to_string(line.size()) + " characters, expected " + std::to_string(m.width));
    }
    m.rows.push_back(line);
  }
  if (!m.have_header) fail(source, line_number, "empty file: expected the header 'haif-map 1'");
  if (m.width < 0) fail(source, line_number, "missing 'size <width> <height>'");
  if (!m.have_start) fail(source, line_number, "missing 'start <x> <y> <direction>'");
  if (static_cast<int>(m.rows.size()) != m.height) {
    fail(source, line_number, "truncated: " + std::to_string(m.rows.size()) + " of " + std::to_string(m.height) + " grid rows");
  }
  return m;
}

void fill_grid(const MapText& m, const std::string& source, Grid& grid) {
  grid = Grid(m.width, m.height);
  for (int y = 0; y < m.height; ++y) {
    for (int x = 0; x < m.width; ++x) {
      const char symbol = m.rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
      bool known = false;
      for (const Glyph& glyph : kGlyphs) {
        if (glyph.symbol != symbol) continue;
        grid.set(x, y, glyph.cell);
        known = true;
      }
      if (!known) {
        fail(source, static_cast<int>(m.last_line - m.height + y + 1),
             std::string("unknown cell '") + symbol + "' at x = " + std::to_string(x) + " (legend: # . D W r g b p y e)");
      }
    }
  }
}

void check_border_and_start(const Maze& maze, const std::string& source, int line_number) {
  const Grid& grid = maze.grid;
  for (int x = 0; x < grid.width(); ++x)
    if (grid.at(x, 0) != kWallCell || grid.at(x, grid.height() - 1) != kWallCell) fail(source, line_number, "the border must be walls");
  for (int y = 0; y < grid.height(); ++y)
    if (grid.at(0, y) != kWallCell || grid.at(grid.width() - 1, y) != kWallCell) fail(source, line_number, "the border must be walls");
  if (!grid.in_bounds(maze.start.x, maze.start.y) || !is_standable(grid.at(maze.start.x, maze.start.y))) {
    fail(source, line_number, "the start (" + std::to_string(maze.start.x) + ", " + std::to_string(maze.start.y) + ") is not a floor or door cell");
  }
}

// A block must be a door: walling it up is what the suite does.
void check_blocks(const Maze& maze, const std::vector<int>& lines, const std::string& source) {
  for (std::size_t i = 0; i < maze.blocks.size(); ++i) {
    const Vec2 b = maze.blocks[i];
    if (!maze.grid.in_bounds(b.x, b.y) || maze.grid.at(b.x, b.y).object != Object::Door) {
      fail(source, lines[i], "the block (" + std::to_string(b.x) + ", " + std::to_string(b.y) + ") is not a door cell");
    }
  }
}

}  // namespace

Maze parse_map(const std::string& text, const std::string& source) {
  MapText m = read_map_text(text, source);
  Maze maze = std::move(m.maze);
  fill_grid(m, source, maze.grid);
  check_border_and_start(maze, source, m.last_line);
  check_blocks(maze, m.block_lines, source);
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
  for (const Vec2 b : maze.blocks) out << "block " << b.x << ' ' << b.y << '\n';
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
