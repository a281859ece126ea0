#include "haif/eval/suite.hpp"

#include "haif/core/error.hpp"
#include "haif/core/hash.hpp"
#include "haif/core/rng.hpp"
#include "haif/env/coverage.hpp"
#include "haif/env/map_file.hpp"

namespace haif::eval {

const char* suite_name(Suite suite) {
  switch (suite) {
    case Suite::Exploration:
      return "exploration";
    case Suite::Goal:
      return "goal";
    case Suite::GoalWithPrior:
      return "goal-with-prior";
    case Suite::Aliasing:
      return "aliasing";
    case Suite::ExploreThenGoal:
      return "explore-then-goal";
    case Suite::Repaint:
      return "repaint";
    case Suite::DoorCloses:
      return "door-closes";
    case Suite::Detour:
      return "detour";
  }
  return "?";
}

Suite parse_suite(const std::string& name) {
  for (const Suite s : {Suite::Exploration, Suite::Goal, Suite::GoalWithPrior, Suite::Aliasing, Suite::ExploreThenGoal, Suite::Repaint,
                        Suite::DoorCloses, Suite::Detour}) {
    if (name == suite_name(s)) return s;
  }
  throw UsageError("unknown suite '" + name + "' (known: exploration, goal, goal-with-prior, aliasing, explore-then-goal, repaint, door-closes, detour)");
}

bool has_exploration_phase(Suite suite) { return suite != Suite::Goal; }
bool has_goal_phase(Suite suite) { return suite != Suite::Exploration; }
int goal_walks(Suite suite) {
  if (!has_goal_phase(suite)) return 0;
  return suite == Suite::Detour ? 3 : 1;
}

int step_budget(const env::Maze& maze) {
  const auto& c = maze.config;
  const bool generated = !maze.rooms.empty() && maze.rooms.front().row >= 0 && static_cast<int>(maze.rooms.size()) == c.room_count();
  if (generated) return c.rooms_rows * c.rooms_cols * c.room_tiles * 18;
  int side = 0;
  for (const auto& room : maze.rooms) side = std::max(side, room.x1 - room.x0 + 1);
  return std::max<int>(1, static_cast<int>(maze.rooms.size()) * side * 18);
}

std::string default_aliasing_map() { return std::string(HAIF_MAP_DIR) + "/aliased_2x2.map"; }

std::vector<std::string> default_detour_maps() {
  const std::string dir = HAIF_MAP_DIR;
  return {dir + "/tolman_detour.map", dir + "/tolman_detour_a.map", dir + "/tolman_detour_b.map"};
}

std::vector<std::string> default_maps(Suite suite) {
  if (suite == Suite::Aliasing) return {default_aliasing_map()};
  if (suite == Suite::Detour) return default_detour_maps();
  return {};
}

env::Pose random_pose_in_room(const env::Maze& maze, int room, std::uint64_t seed) {
  const env::ObservableCells observable(maze);
  std::vector<env::Pose> candidates;
  for (const env::Pose& p : observable.reachable_poses()) {
    const int at = maze.room_at(p.x, p.y);
    if (at >= 0 && (room < 0 || at == room) && maze.grid.at(p.x, p.y).object != env::Object::Goal) candidates.push_back(p);
  }
  if (candidates.empty()) throw Error(room < 0 ? "the maze has no reachable pose inside a room" : "the start room has no reachable pose");
  Rng rng(seed);
  return candidates[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(candidates.size()) - 1))];
}

env::Pose random_room_pose(const env::Maze& maze, std::uint64_t seed) { return random_pose_in_room(maze, -1, seed); }

env::Maze build_maze(const MazeSource& source, std::uint64_t seed, Suite suite) {
  if (source.map_path.empty()) return env::generate_maze(source.config, seed);
  env::Maze maze = env::load_map(source.map_path);
  maze.seed = seed;
  if (seed == 0) return maze;
  if (suite == Suite::Detour) {
    const int room = maze.room_at(maze.start.x, maze.start.y);
    if (room < 0) throw Error(source.map_path + ": the start must lie in a room (the detour suite starts there)");
    maze.start = random_pose_in_room(maze, room, derive_seed(seed, 1));
  } else {
    maze.start = random_room_pose(maze, derive_seed(seed, 1));
  }
  return maze;
}

std::string config_label(const MazeSource& maze, const perturb::PerturbSpec& perturb) {
  return perturb.active() ? maze.label + "~" + perturb.tag() : maze.label;
}

std::string episode_key(const std::string& agent, Suite suite, const std::string& config, std::uint64_t seed,
                        const std::string& variant) {
  return agent + (variant.empty() ? "" : "@" + variant) + "/" + suite_name(suite) + "/" + config + "/" + std::to_string(seed);
}

std::string options_variant(const nlohmann::json& options) {
  if (options.is_null() || options.empty()) return "";
  return sha256_hex(options.dump()).substr(0, 10);
}

std::vector<std::uint64_t> parse_seed_range(const std::string& text) {
  auto number = [&](const std::string& part) {
    if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos || part.size() > 18) {
      throw UsageError("--seeds: '" + text + "' is not a seed or a range FIRST:END (END excluded)");
    }
    return static_cast<std::uint64_t>(std::stoull(part));
  };
  const auto colon = text.find(':');
  if (colon == std::string::npos) return {number(text)};
  const std::uint64_t first = number(text.substr(0, colon));
  const std::uint64_t end = number(text.substr(colon + 1));
  if (end <= first) throw UsageError("--seeds: the range '" + text + "' is empty (END is excluded)");
  if (end - first > 1000000) throw UsageError("--seeds: the range '" + text + "' has more than a million seeds");
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t s = first; s < end; ++s) seeds.push_back(s);
  return seeds;
}

std::uint64_t name_hash(const std::string& name) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : name) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace haif::eval
