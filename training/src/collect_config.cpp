#include "haif/training/collect_config.hpp"

#include "haif/core/error.hpp"
#include "haif/core/rng.hpp"

namespace haif::training {

void CollectConfig::validate() const {
  const std::string where = "collect";
  require_config(rooms_rows >= 1 && rooms_rows <= 10, where + ".rooms_rows", "must be in 1..10");
  require_config(rooms_cols >= 1 && rooms_cols <= 10, where + ".rooms_cols", "must be in 1..10");
  require_config(!room_widths.empty(), where + ".room_widths", "must name at least one width");
  for (int w : room_widths) require_config(w >= 3 && w <= 12, where + ".room_widths", "widths must be in 3..12, got " + std::to_string(w));
  require_config(mazes_per_width >= 1, where + ".mazes_per_width", "must be >= 1");
  require_config(steps >= 1 && steps <= 100000, where + ".steps", "must be in 1..100000");
  require_config(!policies.empty(), where + ".policies", "must name at least one policy");
  require_config(forward_probability >= 0.0 && forward_probability <= 1.0, where + ".forward_probability", "must be in [0, 1]");
  require_config(start == "door" || start == "room", where + ".start", "must be \"door\" or \"room\", got \"" + start + "\"");
  require_config(sequences_per_maze >= 1 && sequences_per_maze <= 10000, where + ".sequences_per_maze", "must be in 1..10000");
  require_config(goal_rooms >= 0 && goal_rooms <= rooms_rows * rooms_cols, where + ".goal_rooms", "must be in 0..rooms");
  const std::uint64_t last = first_maze_seed + static_cast<std::uint64_t>(mazes_per_width) - 1;
  require_config(held_out() || last < 100000, where + ".first_maze_seed",
                 "training mazes must stay below the held-out seeds (>= 100000); start at 100000 for a held-out set");
}

ShardPlan plan_shard(const CollectConfig& config, int index) {
  ShardPlan plan;
  plan.index = index;
  const int per_width = config.mazes_per_width * config.sequences_per_maze;
  plan.room_tiles = config.room_widths[static_cast<std::size_t>(index / per_width)];
  plan.maze_seed = config.first_maze_seed + static_cast<std::uint64_t>((index % per_width) / config.sequences_per_maze);
  plan.policy = config.policies[static_cast<std::size_t>(index) % config.policies.size()];
  plan.behaviour_seed = derive_seed(config.seed, static_cast<std::uint64_t>(index));
  return plan;
}

CollectConfig CollectConfig::from_json(const nlohmann::json& object, const std::string& where) {
  CollectConfig config;
  ConfigReader reader(object, where);
  reader.read("rooms_rows", config.rooms_rows);
  reader.read("rooms_cols", config.rooms_cols);
  reader.read("room_widths", config.room_widths);
  reader.read("mazes_per_width", config.mazes_per_width);
  reader.read("steps", config.steps);
  reader.read("first_maze_seed", config.first_maze_seed);
  reader.read("seed", config.seed);
  std::vector<std::string> names;
  for (BehaviourKind kind : config.policies) names.push_back(behaviour_name(kind));
  reader.read("policies", names);
  config.policies.clear();
  for (const auto& name : names) {
    const auto kind = parse_behaviour(name);
    if (!kind) throw ConfigError(reader.path("policies") + ": unknown policy '" + name + "' (random, forward_random, bounce, shortest_path, room_walk, place_walk)");
    config.policies.push_back(*kind);
  }
  reader.read("forward_probability", config.forward_probability);
  reader.read("goal_rooms", config.goal_rooms);
  reader.read("start", config.start);
  reader.read("sequences_per_maze", config.sequences_per_maze);
  reader.finish();
  config.validate();
  return config;
}

nlohmann::json CollectConfig::to_json() const {
  nlohmann::json names = nlohmann::json::array();
  for (BehaviourKind kind : policies) names.push_back(behaviour_name(kind));
  nlohmann::json out = {{"rooms_rows", rooms_rows},   {"rooms_cols", rooms_cols}, {"room_widths", room_widths},
          {"mazes_per_width", mazes_per_width}, {"steps", steps}, {"first_maze_seed", first_maze_seed},
          {"seed", seed},               {"policies", names},        {"forward_probability", forward_probability},
          {"goal_rooms", goal_rooms}};
  // Written only when set, so that datasets collected before these keys existed still resume.
  if (start != "door") out["start"] = start;
  if (sequences_per_maze != 1) out["sequences_per_maze"] = sequences_per_maze;
  return out;
}

}  // namespace haif::training
