#include "haif/env/maze_config.hpp"

#include <cctype>

#include "haif/core/error.hpp"

namespace haif::env {

const char* start_mode_name(StartMode mode) {
  switch (mode) {
    case StartMode::Reference:
      return "reference";
    case StartMode::AtDoor:
      return "at_door";
    case StartMode::BehindDoor:
      return "behind_door";
  }
  return "?";
}

void MazeConfig::validate() const {
  const std::string where = "maze";
  require_config(rooms_rows >= 1 && rooms_rows <= 10, where + ".rooms_rows", "must be in 1..10, got " + std::to_string(rooms_rows));
  require_config(rooms_cols >= 1 && rooms_cols <= 10, where + ".rooms_cols", "must be in 1..10, got " + std::to_string(rooms_cols));
  require_config(room_tiles >= 3 && room_tiles <= 12, where + ".room_tiles", "must be in 3..12, got " + std::to_string(room_tiles));
  require_config(corridor_length >= 2 && corridor_length <= 12, where + ".corridor_length",
                 "must be in 2..12, got " + std::to_string(corridor_length));
  require_config(goal_rooms >= 0 && goal_rooms <= room_count(), where + ".goal_rooms",
                 "must be in 0.." + std::to_string(room_count()) + " for " + label() + " rooms, got " + std::to_string(goal_rooms));
  require_config(!room_colours.empty(), where + ".room_colours", "must name at least one colour");
  for (Colour c : room_colours) {
    require_config(c != Colour::Black && c != Colour::White && c != Colour::WhiteFloor, where + ".room_colours",
                   std::string("'") + colour_name(c) + "' is reserved (black: corridors, white: goal tiles)");
  }
  require_config(max_steps >= 0, where + ".max_steps", "must be >= 0 (0 = the reference's), got " + std::to_string(max_steps));
}

int MazeConfig::effective_max_steps() const {
  if (max_steps > 0) return max_steps;
  return room_tiles == 8 ? 40 : 400;  // the reference's 8-tile class really has 40
}

int MazeConfig::grid_width() const { return (room_tiles + 1) * rooms_cols + corridor_length * (rooms_cols - 1) + 1; }
int MazeConfig::grid_height() const { return (room_tiles + 1) * rooms_rows + corridor_length * (rooms_rows - 1) + 1; }
std::string MazeConfig::label() const { return std::to_string(rooms_rows) + "x" + std::to_string(rooms_cols); }

MazeConfig MazeConfig::from_json(ConfigReader& reader) {
  MazeConfig config;
  reader.read("rooms_rows", config.rooms_rows);
  reader.read("rooms_cols", config.rooms_cols);
  reader.read("room_tiles", config.room_tiles);
  reader.read("corridor_length", config.corridor_length);
  reader.read("goal_rooms", config.goal_rooms);
  reader.read("max_steps", config.max_steps);
  std::string start = start_mode_name(config.start);
  reader.read("start", start);
  if (start == "reference") {
    config.start = StartMode::Reference;
  } else if (start == "at_door") {
    config.start = StartMode::AtDoor;
  } else if (start == "behind_door") {
    config.start = StartMode::BehindDoor;
  } else {
    throw ConfigError(reader.path("start") + ": expected reference, at_door or behind_door, got '" + start + "'");
  }
  std::vector<std::string> colours;
  for (Colour c : config.room_colours) colours.push_back(colour_name(c));
  reader.read("room_colours", colours);
  config.room_colours.clear();
  for (const auto& name : colours) {
    const auto colour = parse_colour(name);
    if (!colour) throw ConfigError(reader.path("room_colours") + ": unknown colour '" + name + "'");
    config.room_colours.push_back(*colour);
  }
  reader.finish();
  config.validate();
  return config;
}

MazeConfig MazeConfig::from_json(const nlohmann::json& object, const std::string& where) {
  ConfigReader reader(object, where);
  return from_json(reader);
}

nlohmann::json MazeConfig::to_json() const {
  nlohmann::json colours = nlohmann::json::array();
  for (Colour c : room_colours) colours.push_back(colour_name(c));
  return {{"rooms_rows", rooms_rows},   {"rooms_cols", rooms_cols}, {"room_tiles", room_tiles},
          {"corridor_length", corridor_length}, {"goal_rooms", goal_rooms}, {"start", start_mode_name(start)},
          {"room_colours", colours},    {"max_steps", max_steps}};
}

void parse_room_layout(const std::string& text, int& rows, int& cols) {
  const auto x = text.find('x');
  auto all_digits = [](const std::string& s) {
    if (s.empty() || s.size() > 3) return false;
    for (char c : s)
      if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    return true;
  };
  if (x == std::string::npos || !all_digits(text.substr(0, x)) || !all_digits(text.substr(x + 1))) {
    throw UsageError("room layout '" + text + "': expected ROWSxCOLS, e.g. 4x5");
  }
  rows = std::stoi(text.substr(0, x));
  cols = std::stoi(text.substr(x + 1));
}

}  // namespace haif::env
