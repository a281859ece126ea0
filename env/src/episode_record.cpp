#include "haif/env/episode_record.hpp"

#include "haif/core/files.hpp"
#include "haif/core/image_io.hpp"
#include "haif/env/render.hpp"

namespace haif::env {
namespace {

ImageRGB frame_of(const Observation& obs) {
  ImageRGB frame(kViewPixels, kViewPixels);
  std::copy(obs.rgb.begin(), obs.rgb.end(), frame.pixels.begin());
  return frame;
}

nlohmann::json step_json(const Environment& environment, int t, const Action* action) {
  const Observation& obs = environment.observation();
  const Pose& pose = environment.ground_truth().pose;
  nlohmann::json step = {{"t", t},
                         {"agent", {pose.x, pose.y, pose.dir}},
                         {"pose", {obs.odometry.x, obs.odometry.y, obs.odometry.heading}},
                         {"vel_ob", {obs.motion.forward, obs.motion.turn}}};
  step["action"] = action ? nlohmann::json(static_cast<int>(*action)) : nlohmann::json(nullptr);
  if (action) step["reward"] = obs.reward;
  return step;
}

}  // namespace

EpisodeRecorder::EpisodeRecorder(const Environment& environment) {
  const Maze& maze = environment.maze();
  const Grid grid = environment.current_grid();
  nlohmann::json rows = nlohmann::json::array();
  for (int y = 0; y < grid.height(); ++y) {
    std::string row;
    for (int x = 0; x < grid.width(); ++x) {
      const Cell c = grid.at(x, y);
      if (x) row += ' ';
      row += std::to_string(static_cast<int>(c.object)) + "," + std::to_string(static_cast<int>(c.colour)) + "," + std::to_string(c.state);
    }
    rows.push_back(row);
  }
  const auto goal = maze.main_goal();
  header_ = {{"env", std::to_string(maze.config.room_tiles) + "-tiles-ad-rooms"},
             {"room_interior_tiles", maze.config.room_tiles},
             {"rooms_in_row", maze.config.rooms_rows},
             {"rooms_in_col", maze.config.rooms_cols},
             {"seed", maze.seed},
             {"width", grid.width()},
             {"height", grid.height()},
             {"max_steps", maze.config.effective_max_steps()},
             {"agent_start", {maze.start.x, maze.start.y, maze.start.dir}},
             {"grid_rows", rows}};
  header_["goal"] = goal ? nlohmann::json{colour_name(goal->room_colour), goal->position.x, goal->position.y} : nlohmann::json(nullptr);
  steps_.push_back(step_json(environment, 0, nullptr));
  frames_.push_back(frame_of(environment.observation()));
}

void EpisodeRecorder::record(const Environment& environment, Action action) {
  steps_.push_back(step_json(environment, static_cast<int>(steps_.size()), &action));
  frames_.push_back(frame_of(environment.observation()));
}

nlohmann::json EpisodeRecorder::to_json() const {
  nlohmann::json out = header_;
  out["steps"] = steps_;
  return out;
}

void EpisodeRecorder::write(const Environment& environment, const std::string& directory, const std::string& name) const {
  ensure_directory(directory);
  const std::string base = directory + "/" + name;
  write_png(base + ".frames.png", stack_vertical(frames_));
  write_png(base + ".final_full.png", render_map(environment.current_grid(), environment.ground_truth().pose));
  nlohmann::json json = to_json();
  json["name"] = name;
  write_file_atomic(base + ".json", json.dump(1) + "\n");
}

}  // namespace haif::env
