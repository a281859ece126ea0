// Maze configs: strict JSON (unknown or mistyped keys are named), ranges, layouts, and the
// needed-size formula.
#include <catch2/catch.hpp>

#include "haif/core/error.hpp"
#include "haif/env/maze.hpp"

using namespace haif;
using namespace haif::env;
using Catch::Matchers::Contains;
using nlohmann::json;

TEST_CASE("maze configs read from JSON with defaults for missing keys", "[env][config]") {
  const MazeConfig config = MazeConfig::from_json(json{{"rooms_rows", 4}, {"rooms_cols", 5}, {"start", "behind_door"}});
  CHECK(config.rooms_rows == 4);
  CHECK(config.rooms_cols == 5);
  CHECK(config.room_tiles == 4);
  CHECK(config.start == StartMode::BehindDoor);
  CHECK(config.label() == "4x5");
  CHECK(MazeConfig::from_json(config.to_json()).to_json() == config.to_json());
  // room_outer * n + corridor * (n - 1) + 1, with room_outer = tiles + 1
  CHECK(config.grid_width() == 5 * 5 + 4 * 4 + 1);
  CHECK(config.grid_height() == 5 * 4 + 4 * 3 + 1);
}

TEST_CASE("bad maze configs are rejected with the key named", "[env][config]") {
  CHECK_THROWS_WITH(MazeConfig::from_json(json{{"room_tile", 5}}), Contains("room_tile") && Contains("room_tiles"));
  CHECK_THROWS_WITH(MazeConfig::from_json(json{{"rooms_rows", "three"}}), Contains("rooms_rows"));
  CHECK_THROWS_WITH(MazeConfig::from_json(json{{"rooms_rows", 11}}), Contains("rooms_rows"));
  CHECK_THROWS_WITH(MazeConfig::from_json(json{{"room_tiles", 2}}), Contains("room_tiles"));
  CHECK_THROWS_WITH(MazeConfig::from_json(json{{"corridor_length", 1}}), Contains("corridor_length"));
  CHECK_THROWS_WITH(MazeConfig::from_json(json{{"goal_rooms", 10}}), Contains("goal_rooms"));
  CHECK_THROWS_WITH(MazeConfig::from_json(json{{"start", "door"}}), Contains("at_door"));
  CHECK_THROWS_WITH(MazeConfig::from_json(json{{"room_colours", {"red", "mauve"}}}), Contains("mauve"));
  CHECK_THROWS_AS(MazeConfig::from_json(json{{"max_steps", -1}}), ConfigError);
  MazeConfig bad;
  bad.rooms_cols = 0;
  CHECK_THROWS_AS(generate_maze(bad, 0), ConfigError);
  bad.rooms_cols = 2;
  bad.room_colours = {Colour::White};
  CHECK_THROWS_WITH(generate_maze(bad, 0), Contains("reserved"));
}

TEST_CASE("room layouts parse as ROWSxCOLS", "[env][config]") {
  int rows = 0, cols = 0;
  parse_room_layout("4x5", rows, cols);
  CHECK(rows == 4);
  CHECK(cols == 5);
  for (const char* bad : {"4", "4x", "x5", "4by5", "-4x5", "4x5x6", ""}) CHECK_THROWS_AS(parse_room_layout(bad, rows, cols), UsageError);
}
