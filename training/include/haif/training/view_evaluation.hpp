#pragma once
// `haif eval view`: how well the view reader names each cell of views it never trained on, at
// every perturbation level of its config: all cells, the cells the view shows, and the one mistake
// that misleads a map (a wall read as floor, a door or the goal, which a route would walk into).
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/models/view_reader.hpp"
#include "haif/training/view_trainer.hpp"

namespace haif::training {

struct ViewLevelScore {
  std::string perturb;
  std::int64_t cells = 0, right = 0;
  std::int64_t shown = 0, shown_right = 0;  // cells whose label is not Unseen
  std::int64_t walls = 0, walls_read_open = 0;
  std::int64_t floors = 0;
  double colour_error = 0.0;  // sum over floor cells of the mean absolute error, 0..255
  // Floor cells whose colour is off by more than 48 (L1 over RGB): where the agent's room cue
  // could take a corridor for a room or a room for another (the floor colours are 127 apart).
  std::int64_t colours_off = 0;
  std::int64_t unsure = 0;    // confidence below 0.9
};

struct ViewEvalConfig {
  std::uint64_t first_maze_seed = 100000;
  int mazes = 200;
  int walks = 50;  // per level
  std::uint64_t seed = 1;
};

std::vector<ViewLevelScore> evaluate_view_reader(const models::ViewReader& reader, const ViewTrainConfig& config, const ViewEvalConfig& eval);
// accuracy_L, shown_accuracy_L, wall_read_open_L, colour_error_L, colour_off_L, unsure_L per level L.
nlohmann::json view_scores_json(const std::vector<ViewLevelScore>& scores);

}  // namespace haif::training
