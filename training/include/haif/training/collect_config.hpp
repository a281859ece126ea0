#pragma once
// What `haif collect` generates (JSON section "collect"). Defaults follow the paper's egocentric
// data: 3x3 mazes of rooms 4..7 tiles wide, 100 mazes per width, the agent starting at or behind a
// door, one sequence of 400 steps per maze, the four behaviour policies in turn.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/core/config.hpp"
#include "haif/training/behaviour.hpp"

namespace haif::training {

struct CollectConfig {
  int rooms_rows = 3;
  int rooms_cols = 3;
  std::vector<int> room_widths = {4, 5, 6, 7};
  int mazes_per_width = 100;
  int steps = 400;                  // actions per sequence; the sequence holds steps + 1 frames
  std::uint64_t first_maze_seed = 0;  // mazes use seeds first, first + 1, ...; >= 100000 is held out
  std::uint64_t seed = 0;           // behaviour randomness
  std::vector<BehaviourKind> policies = {BehaviourKind::Random, BehaviourKind::ForwardRandom, BehaviourKind::Bounce,
                                         BehaviourKind::ShortestPath};
  double forward_probability = 0.7;  // of the forward-biased random walk
  int goal_rooms = 1;
  // "door": each sequence starts where the maze puts the agent (at or behind a door).
  // "room": at a uniformly drawn pose inside a uniformly drawn room (place sequences, with the
  // room_walk policy; docs/DATASETS.md).
  std::string start = "door";
  int sequences_per_maze = 1;  // sequences drawn from each maze (shards per maze)

  void validate() const;
  int shard_count() const { return static_cast<int>(room_widths.size()) * mazes_per_width * sequences_per_maze; }
  bool held_out() const { return first_maze_seed >= 100000; }
  static CollectConfig from_json(const nlohmann::json& object, const std::string& where = "collect");
  nlohmann::json to_json() const;
};

// The maze and policy of shard `index`: widths vary slowest, then mazes, then the sequences of
// one maze; with one sequence per maze, shard i of width w is maze (i mod mazes_per_width).
struct ShardPlan {
  int index = 0;
  int room_tiles = 0;
  std::uint64_t maze_seed = 0;
  BehaviourKind policy = BehaviourKind::Random;
  std::uint64_t behaviour_seed = 0;
};
ShardPlan plan_shard(const CollectConfig& config, int index);

}  // namespace haif::training
