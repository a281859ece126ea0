// `haif play`: drive the agent by hand in a terminal. Shows the egocentric view, the map and the
// signals an agent receives; saves the episode in the reference fixture format, so that it can be
// replayed by the fixture tests (HAIF_REFERENCE_FIXTURES=DIR).
#include <cstdio>
#include <sstream>

#include "command_registry.hpp"
#include <spdlog/spdlog.h>

#include "haif/core/error.hpp"
#include "haif/env/coverage.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/episode_record.hpp"
#include "haif/env/render.hpp"
#include "maze_options.hpp"
#include "terminal.hpp"

namespace haif::tools {
namespace cmd_play {

struct PlayOptions {
  MazeOptions maze;
  std::string save_dir;
  std::string name = "episode";
  std::string keys;  // scripted keys instead of the keyboard
  bool quiet = false;
};

constexpr const char* kHelp = "keys: w/up forward, a/left turn left, d/right turn right, space no-op, q quit";

std::string screen(const env::Environment& environment, const env::CoverageTracker& coverage, const std::string& last_key) {
  const env::Observation& obs = environment.observation();
  ImageRGB view(env::kViewPixels, env::kViewPixels);
  std::copy(obs.rgb.begin(), obs.rgb.end(), view.pixels.begin());
  env::MapRenderOptions options;
  options.tile_size = 1;
  options.seen = &coverage.seen_mask();
  // At one pixel per cell the agent would vanish: mark its cell in red on a copy.
  ImageRGB map = env::render_map(environment.current_grid(), environment.ground_truth().pose, options);
  const env::Pose& pose = environment.ground_truth().pose;
  std::uint8_t* agent = map.pixel(pose.x, pose.y);
  agent[0] = 255;
  agent[1] = agent[2] = 0;
  std::ostringstream out;
  out << "\x1b[H\x1b[2J" << half_block_image(view) << half_block_image(upscale(map, 1));
  out << "step " << obs.step << "  action " << env::action_name(obs.action) << (obs.collision ? "  COLLISION" : "")
      << "  odometry (" << obs.odometry.x << ", " << obs.odometry.y << ", " << obs.odometry.heading << ")  motion ("
      << obs.motion.forward << ", " << obs.motion.turn << ")  reward " << obs.reward << "\n";
  out << "true pose (" << pose.x << ", " << pose.y << ", " << env::direction_name(pose.dir) << ")  room "
      << environment.ground_truth().room << "  seen " << static_cast<int>(100 * coverage.fraction_seen()) << " %  rooms entered "
      << coverage.rooms_entered() << "/" << environment.maze().rooms.size() << "  last key '" << last_key << "'\n"
      << kHelp << "\n";
  return out.str();
}

bool key_to_action(int key, env::Action& action) {
  switch (key) {
    case 'w':
    case 'U':
      action = env::Action::Forward;
      return true;
    case 'a':
    case 'L':
      action = env::Action::TurnLeft;
      return true;
    case 'd':
    case 'R':
      action = env::Action::TurnRight;
      return true;
    case ' ':
      action = env::Action::NoOp;
      return true;
    default:
      return false;
  }
}

void run_play(const PlayOptions& options) {
  for (char c : options.keys) {
    env::Action ignored;
    if (!key_to_action(c, ignored) && c != 'q') throw UsageError(std::string("--keys: unknown key '") + c + "' (" + kHelp + ")");
  }
  const env::Maze maze = options.maze.build();
  env::Environment environment(maze);
  const env::ObservableCells observable(maze);
  env::CoverageTracker coverage(maze, observable);
  coverage.update(environment.ground_truth());
  env::EpisodeRecorder recorder(environment);

  const bool scripted = !options.keys.empty();
  RawTerminal terminal;
  const bool show = !options.quiet && (scripted || terminal.interactive());
  if (!scripted && !terminal.interactive()) {
    spdlog::info("stdin is not a terminal: reading keys from it");
  }
  std::size_t next = 0;
  std::string last = "-";
  if (show) std::fputs(screen(environment, coverage, last).c_str(), stdout);
  while (true) {
    int key;
    if (scripted) {
      if (next >= options.keys.size()) break;
      key = options.keys[next++];
    } else {
      key = read_key();
      if (key < 0) break;
    }
    if (key == 'q') break;
    env::Action action;
    if (!key_to_action(key, action)) continue;
    environment.step(action);
    recorder.record(environment, action);
    coverage.update(environment.ground_truth());
    last = std::string(1, static_cast<char>(key));
    if (show) std::fputs(screen(environment, coverage, last).c_str(), stdout);
  }
  std::fflush(stdout);
  std::printf("%zu steps, %.1f %% of the observable cells seen, %d/%zu rooms entered\n", recorder.steps(),
              100 * coverage.fraction_seen(), coverage.rooms_entered(), maze.rooms.size());
  if (!options.save_dir.empty()) {
    recorder.write(environment, options.save_dir, options.name);
    std::printf("saved %s/%s.{json,frames.png,final_full.png}\n", options.save_dir.c_str(), options.name.c_str());
  }
}

void setup(CLI::App& app) {
  auto options = std::make_shared<PlayOptions>();
  add_maze_options(app, options->maze);
  app.add_option("--save", options->save_dir, "folder to save the episode in (reference fixture format)");
  app.add_option("--name", options->name, "file name stem of the saved episode")->capture_default_str();
  app.add_option("--keys", options->keys, "play these keys instead of reading the keyboard (w a d space q)");
  app.add_flag("--quiet", options->quiet, "do not draw the screen");
  app.footer(kHelp);
  app.callback([options] { run_play(*options); });
}

HAIF_REGISTER_COMMAND({{"play"}, "Drive the agent with the keyboard: view, map and signals in the terminal; save the episode", setup});

}  // namespace cmd_play
}  // namespace haif::tools
