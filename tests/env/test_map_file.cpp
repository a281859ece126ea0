// The text map format: the preset loads as documented, save -> load round-trips, and every kind
// of malformed file names its line.
#include <catch2/catch.hpp>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/env/map_file.hpp"
#include "test_support.hpp"

using namespace haif;
using namespace haif::env;
using Catch::Matchers::Contains;

namespace {

const char* kSmallMap =
    "haif-map 1\n"
    "size 7 5\n"
    "start 3 2 west\n"
    "#######\n"
    "#rrrrr#\n"
    "#rWrrr#\n"
    "#rrrrr#\n"
    "#######\n";

std::string replace_line(std::string text, int line, const std::string& replacement) {
  std::size_t begin = 0;
  for (int i = 1; i < line; ++i) begin = text.find('\n', begin) + 1;
  const std::size_t end = text.find('\n', begin);
  return text.replace(begin, end - begin, replacement);
}

}  // namespace

TEST_CASE("the aliased 2x2 preset has four look-alike rooms and one goal", "[env][map]") {
  const Maze maze = load_map(test::source_dir() + "/env/maps/aliased_2x2.map");
  REQUIRE(maze.rooms.size() == 4);
  REQUIRE(maze.doors.size() == 4);
  REQUIRE(maze.goals.size() == 1);
  CHECK(maze.goals[0].position == Vec2{12, 11});
  CHECK(maze.start == Pose{2, 7, 3});
  int red = 0;
  for (const Room& room : maze.rooms) red += room.colour == Colour::Red;
  CHECK(red == 3);
  // Rooms 0 and 3 are the same room turned by 180 degrees, but for the white tile.
  const Room& a = maze.rooms[0];
  const Room& d = maze.rooms[3];
  int differences = 0;
  for (int dy = -1; dy <= a.y1 - a.y0 + 1; ++dy)
    for (int dx = -1; dx <= a.x1 - a.x0 + 1; ++dx)
      differences += !(maze.grid.at(a.x0 + dx, a.y0 + dy) == maze.grid.at(d.x1 - dx, d.y1 - dy));
  CHECK(differences == 1);
}

TEST_CASE("save then load gives the same maze, and format is stable", "[env][map]") {
  MazeConfig config;
  config.rooms_rows = 2;
  config.rooms_cols = 3;
  const Maze generated = generate_maze(config, 3);
  const std::string text = format_map(generated);
  const Maze loaded = parse_map(text);
  CHECK(loaded.grid == generated.grid);
  CHECK(loaded.start == generated.start);
  CHECK(loaded.rooms.size() == generated.rooms.size());
  CHECK(loaded.doors.size() == generated.doors.size());
  CHECK(format_map(loaded) == text);

  const std::string path = test::source_dir() + "/build/test_map_round_trip.map";
  ensure_directory(test::source_dir() + "/build");
  save_map(loaded, path);
  CHECK(read_file(path) == text);
}

TEST_CASE("malformed map files give an error naming the line", "[env][map]") {
  CHECK_NOTHROW(parse_map(kSmallMap, "small"));
  const std::string map = kSmallMap;
  CHECK_THROWS_WITH(parse_map("", "m"), Contains("expected the header"));
  CHECK_THROWS_WITH(parse_map(replace_line(map, 1, "haif-map 2"), "m"), Contains("m:1:") && Contains("header"));
  CHECK_THROWS_WITH(parse_map(replace_line(map, 2, "size 7"), "m"), Contains("m:2:"));
  CHECK_THROWS_WITH(parse_map(replace_line(map, 3, "start 3 2 up"), "m"), Contains("m:3:") && Contains("unknown direction"));
  CHECK_THROWS_WITH(parse_map(replace_line(map, 3, "start 1 0 west"), "m"), Contains("not a floor or door"));
  CHECK_THROWS_WITH(parse_map(replace_line(map, 5, "#rrrr#"), "m"), Contains("m:5:") && Contains("expected 7"));
  CHECK_THROWS_WITH(parse_map(replace_line(map, 6, "#rWrXr#"), "m"), Contains("m:6:") && Contains("unknown cell 'X'"));
  CHECK_THROWS_WITH(parse_map(replace_line(map, 7, "#rrrrr."), "m"), Contains("border"));
  CHECK_THROWS_WITH(parse_map(map.substr(0, map.rfind("#######")), "m"), Contains("truncated: 4 of 5"));
  CHECK_THROWS_WITH(parse_map(map + "#######\n", "m"), Contains("more than the 5 grid rows"));
  CHECK_THROWS_WITH(parse_map(replace_line(map, 2, "colour red"), "m"), Contains("m:2:") && Contains("'colour'"));
  CHECK_THROWS_AS(load_map(test::source_dir() + "/no/such/file.map"), Error);
}

TEST_CASE("a map's blocks are doors, kept by save and load, and a block off a door names its line", "[env][map]") {
  const std::string map =
      "haif-map 1\n"
      "size 9 5\n"
      "start 1 1 east\n"
      "block 4 2\n"
      "#########\n"
      "#rrr#ggg#\n"
      "#rrrDggg#\n"
      "#rrr#ggg#\n"
      "#########\n";
  const Maze maze = parse_map(map, "m");
  REQUIRE(maze.blocks.size() == 1);
  CHECK(maze.blocks[0] == Vec2{4, 2});
  CHECK(maze.doors.size() == 1);  // a block is a door until a suite walls it up
  CHECK(format_map(maze) == map);
  CHECK(parse_map(format_map(maze)).blocks == maze.blocks);
  CHECK_THROWS_WITH(parse_map(replace_line(map, 4, "block 2 2"), "m"), Contains("m:4:") && Contains("not a door cell"));
  CHECK_THROWS_WITH(parse_map(replace_line(map, 4, "block 4"), "m"), Contains("m:4:") && Contains("expected 'block <x> <y>'"));
  CHECK_THROWS_WITH(parse_map(replace_line(map, 4, "block 40 2"), "m"), Contains("not a door cell"));
}
