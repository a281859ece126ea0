#pragma once
// The settings of generated place sequences (place_data.hpp), apart from the LibTorch batches so
// that the command line reads them without LibTorch.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/training/collect_config.hpp"

namespace haif::training {

// What the on-the-fly source generates (JSON section "places").
struct PlaceStreamConfig {
  int rooms_rows = 3;
  int rooms_cols = 3;
  std::vector<int> room_widths = {4, 5, 6, 7};
  int goal_rooms = 3;  // rooms with a white tile, so that the model sees them often
  double forward_probability = 0.7;
  // Each sequence draws one: room_walk starts inside a room and stays there; place_walk starts
  // in a corridor facing a room (the maze's start) and walks that room and the corridors leaving
  // it, as a place of the agent holds them. One walk draws nothing, so its streams stay as before.
  std::vector<BehaviourKind> walks = {BehaviourKind::RoomWalk};
  // Training mazes are drawn from [first_maze_seed, first_maze_seed + mazes); validation uses
  // the next `validation_mazes` seeds. Both stay below the held-out seeds (>= 100000).
  std::uint64_t first_maze_seed = 0;
  int mazes = 99000;
  int validation_mazes = 1000;

  void validate() const;
  static PlaceStreamConfig from_json(const nlohmann::json& object, const std::string& where = "places");
  nlohmann::json to_json() const;
  // The collector config of one place sequence of `views` views walked by `walk`.
  CollectConfig collect_config(int views, BehaviourKind walk = BehaviourKind::RoomWalk) const;
};

}  // namespace haif::training
