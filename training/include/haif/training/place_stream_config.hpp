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
  // Training mazes are drawn from [first_maze_seed, first_maze_seed + mazes); validation uses
  // the next `validation_mazes` seeds. Both stay below the held-out seeds (>= 100000).
  std::uint64_t first_maze_seed = 0;
  int mazes = 99000;
  int validation_mazes = 1000;

  void validate() const;
  static PlaceStreamConfig from_json(const nlohmann::json& object, const std::string& where = "places");
  nlohmann::json to_json() const;
  // The collector config of one place sequence of `views` views.
  CollectConfig collect_config(int views) const;
};

}  // namespace haif::training
