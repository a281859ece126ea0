#pragma once
// The mazes an episode command (haif run, haif eval) runs on, from its flags: a map file (--map),
// or a generated layout (--rooms, --room-size). Bad input is a UsageError naming the flag.
#include <filesystem>
#include <string>

#include "haif/core/error.hpp"
#include "haif/env/maze_config.hpp"
#include "haif/eval/suite.hpp"

namespace haif::tools {

inline eval::MazeSource map_source(const std::string& path) {
  if (!std::filesystem::exists(path)) throw UsageError("--map: no such map file: " + path);
  eval::MazeSource source;
  source.map_path = path;
  source.label = std::filesystem::path(path).stem().string();
  return source;
}

inline eval::MazeSource layout_source(const std::string& layout, int room_size) {
  eval::MazeSource source;
  env::parse_room_layout(layout, source.config.rooms_rows, source.config.rooms_cols);
  source.config.room_tiles = room_size;
  source.config.validate();
  source.label = source.config.label();
  return source;
}

}  // namespace haif::tools
