#include "haif/vector_env/env_spec.hpp"

#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/env/map_file.hpp"

namespace haif::vector_env {

ObservationKind parse_observation_kind(const std::string& name) {
  if (name == "rgb") return ObservationKind::Rgb;
  if (name == "symbolic") return ObservationKind::Symbolic;
  if (name == "both") return ObservationKind::Both;
  throw UsageError("observation: expected 'rgb', 'symbolic' or 'both', got '" + name + "'");
}

namespace {

env::MazeConfig config_from_file(const std::string& path) {
  // A config file of the command line (--config) holds the maze keys in its "maze" section, beside
  // other sections; a file without one must be a bare maze object, whose unknown keys are errors.
  const auto json = load_json_file(path);
  ConfigReader top(json, path);
  if (!top.has("maze")) return env::MazeConfig::from_json(top);
  ConfigReader maze = top.child("maze");
  return env::MazeConfig::from_json(maze);
}

}  // namespace

EnvSpec make_env_spec(const EnvArguments& a) {
  EnvSpec spec;
  spec.observation = parse_observation_kind(a.observation);
  spec.terminate_on_goal = a.terminate_on_goal;
  if (a.perturb) spec.perturb = perturb::parse_perturb_spec(*a.perturb, "perturb");
  if (a.max_steps && *a.max_steps < 1) throw ConfigError("max_steps: expected at least 1, got " + std::to_string(*a.max_steps));
  if (a.map_path) {
    if (a.rows || a.cols || a.room_size || a.config_object || a.config_path) {
      throw UsageError("map loads a whole maze: it cannot be combined with rows, cols, room_size or config");
    }
    env::Maze maze = env::load_map(*a.map_path);
    if (a.max_steps) maze.config.max_steps = *a.max_steps;
    spec.config = maze.config;
    spec.map = std::move(maze);
    return spec;
  }
  if (a.config_object) spec.config = env::MazeConfig::from_json(*a.config_object, "config");
  if (a.config_path) spec.config = config_from_file(*a.config_path);
  if (a.rows) spec.config.rooms_rows = *a.rows;
  if (a.cols) spec.config.rooms_cols = *a.cols;
  if (a.room_size) spec.config.room_tiles = *a.room_size;
  if (a.max_steps) spec.config.max_steps = *a.max_steps;
  spec.config.validate();
  return spec;
}

}  // namespace haif::vector_env
