#pragma once
// Parameters of a room maze (REFERENCE.md §1.1-1.3). Defaults are the reference's 3x3 maze of
// 4-tile rooms; every value is validated, and the JSON reader rejects unknown keys by name.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/core/config.hpp"
#include "haif/env/types.hpp"

namespace haif::env {

// Where the agent starts. Reference: on a door or one tile behind it, as the generator draws;
// the other two force one of the two (the draw still happens, so layouts do not change).
enum class StartMode { Reference, AtDoor, BehindDoor };

struct MazeConfig {
  int rooms_rows = 3;       // rooms stacked vertically (the reference's rooms_in_row), 1..10
  int rooms_cols = 3;       // rooms side by side (the reference's rooms_in_col), 1..10
  int room_tiles = 4;       // walkable interior width of a room, 3..12
  int corridor_length = 4;  // cells between two room walls, 2..12 (the door sits in its middle)
  int goal_rooms = 1;       // rooms holding one white goal tile, 0..rooms
  StartMode start = StartMode::Reference;
  // Floor colours drawn per room, uniformly; the reference's are red, green, blue, purple.
  std::vector<Colour> room_colours = {Colour::Red, Colour::Green, Colour::Blue, Colour::Purple};
  int max_steps = 0;  // reward and done horizon; 0 = the reference's (400, or 40 for 8-tile rooms)

  // Throws ConfigError naming the first bad value.
  void validate() const;
  int effective_max_steps() const;
  // The grid size the layout needs: room_outer*n + corridor*(n-1) + 1 (REFERENCE.md §9).
  int grid_width() const;
  int grid_height() const;
  int room_count() const { return rooms_rows * rooms_cols; }
  std::string label() const;  // "4x5"

  // Reads the keys above (start as "reference" | "at_door" | "behind_door", colours by name).
  static MazeConfig from_json(ConfigReader& reader);
  static MazeConfig from_json(const nlohmann::json& object, const std::string& where = "maze");
  nlohmann::json to_json() const;
};

const char* start_mode_name(StartMode mode);

// Parses "4x5" (rows x cols); throws UsageError otherwise.
void parse_room_layout(const std::string& text, int& rows, int& cols);

}  // namespace haif::env
