#include "maze_options.hpp"

#include <sstream>

#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/env/map_file.hpp"
#include "seed_check.hpp"

namespace haif::tools {

void add_maze_options(CLI::App& app, MazeOptions& options) {
  app.add_option("--rooms", options.rooms, "room layout ROWSxCOLS, e.g. 4x5 (default 3x3)");
  app.add_option("--room-size", options.room_size, "walkable tiles per room side, 3..12 (default 4)");
  app.add_option("--seed", options.seed, "maze seed (reference-compatible)")->capture_default_str()->check(kSeedNumber);
  app.add_option("--config", options.config_path, "JSON config file; its \"maze\" section sets the maze");
  app.add_option("--map", options.map_path, "text map file (docs/MAP_FORMAT.md) instead of a generated maze");
  app.add_option("--start", options.start, "start: reference, at_door or behind_door");
}

env::MazeConfig MazeOptions::config() const {
  env::MazeConfig config;
  if (!config_path.empty()) {
    const auto json = load_json_file(config_path);
    ConfigReader top(json, config_path);
    ConfigReader maze = top.child("maze");
    config = env::MazeConfig::from_json(maze);
    top.finish();
  }
  if (!rooms.empty()) env::parse_room_layout(rooms, config.rooms_rows, config.rooms_cols);
  if (room_size != 0) config.room_tiles = room_size;
  if (!start.empty()) {
    nlohmann::json patch = config.to_json();
    patch["start"] = start;
    config = env::MazeConfig::from_json(patch, "--start");
  }
  config.validate();
  return config;
}

env::Maze MazeOptions::build() const {
  if (!map_path.empty()) {
    if (!rooms.empty() || room_size != 0 || !config_path.empty()) {
      throw UsageError("--map loads a whole maze: it cannot be combined with --rooms, --room-size or --config");
    }
    return env::load_map(map_path);
  }
  return env::generate_maze(config(), seed);
}

std::string describe_maze(const env::Maze& maze, const env::ObservableCells& observable) {
  std::ostringstream out;
  const auto& c = maze.config;
  if (c.rooms_rows > 0 && maze.rooms.size() == static_cast<std::size_t>(c.room_count()) && c.room_count() > 0 && maze.rooms.front().row >= 0) {
    out << "maze:      " << c.label() << " rooms of " << c.room_tiles << " tiles, seed " << maze.seed << "\n";
  } else {
    out << "maze:      hand-made map, " << maze.rooms.size() << " rooms\n";
  }
  out << "grid:      " << maze.grid.width() << "x" << maze.grid.height() << " cells\n";
  out << "start:     (" << maze.start.x << ", " << maze.start.y << ") facing " << env::direction_name(maze.start.dir) << "\n";
  if (const auto goal = maze.main_goal()) {
    out << "goal:      white tile at (" << goal->position.x << ", " << goal->position.y << ") in a " << env::colour_name(goal->room_colour)
        << " room\n";
  } else {
    out << "goal:      none\n";
  }
  out << "rooms:     " << maze.rooms.size() << " (";
  for (std::size_t i = 0; i < maze.rooms.size(); ++i) out << (i ? " " : "") << env::colour_name(maze.rooms[i].colour);
  out << ")\n";
  out << "doors:     " << maze.doors.size() << "\n";
  out << "observable " << observable.count() << " cells from " << observable.reachable_poses().size() << " reachable poses\n";
  return out.str();
}

}  // namespace haif::tools
