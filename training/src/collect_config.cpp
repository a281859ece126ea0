#include "haif/training/collect_config.hpp"

#include "behaviour_knobs.hpp"
#include "haif/core/error.hpp"
#include "haif/core/knobs.hpp"
#include "haif/core/rng.hpp"

namespace haif::training {
namespace {

// The field table of `haif collect`'s config: every knob once, with its key and rule.
template <class Config, class Visit>
void for_each_collect_knob(Config& c, Visit&& visit) {
  visit("rooms_rows", c.rooms_rows, knobs::closed(1, 10, "must be in 1..10"));
  visit("rooms_cols", c.rooms_cols, knobs::closed(1, 10, "must be in 1..10"));
  visit("room_widths", c.room_widths, knobs::closed(3, 12, "widths must be in 3..12"));
  visit("mazes_per_width", c.mazes_per_width, knobs::at_least(1, "must be >= 1"));
  visit("steps", c.steps, knobs::closed(1, 100000, "must be in 1..100000"));
  visit("first_maze_seed", c.first_maze_seed, knobs::anything());  // below the held-out seeds, or all held out: below
  visit("seed", c.seed, knobs::anything());
  visit("policies", c.policies, knobs::anything());
  visit("forward_probability", c.forward_probability, knobs::closed(0, 1, "must be in [0, 1]"));
  visit("goal_rooms", c.goal_rooms, knobs::at_least(0, "must be in 0..rooms"));  // and at most the rooms, below
  // Written only when set, so that datasets collected before these keys existed still resume.
  visit("start", c.start, knobs::omitted_at_default(knobs::one_of({"door", "room"})));
  visit("sequences_per_maze", c.sequences_per_maze, knobs::omitted_at_default(knobs::closed(1, 10000, "must be in 1..10000")));
}

}  // namespace

void CollectConfig::validate() const {
  const std::string where = "collect";
  for_each_collect_knob(*this, BehaviourKnobChecker{knobs::Checker{where + "."}});
  require_config(!room_widths.empty(), where + ".room_widths", "must name at least one width");
  require_config(!policies.empty(), where + ".policies", "must name at least one policy");
  require_config(goal_rooms <= rooms_rows * rooms_cols, where + ".goal_rooms", "must be in 0..rooms, got " + std::to_string(goal_rooms));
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
  ConfigReader top(object, where);
  knobs::Reader reader(top);
  for_each_collect_knob(config, BehaviourKnobReader(reader, "policy", "random, forward_random, bounce, shortest_path, room_walk, place_walk"));
  reader.finish();
  config.validate();
  return config;
}

nlohmann::json CollectConfig::to_json() const {
  const CollectConfig default_config;
  nlohmann::json defaults = nlohmann::json::object();
  for_each_collect_knob(default_config, BehaviourKnobWriter{knobs::Writer{defaults}});
  nlohmann::json out = nlohmann::json::object();
  for_each_collect_knob(*this, BehaviourKnobWriter{knobs::Writer{out, &defaults}});
  return out;
}

}  // namespace haif::training
