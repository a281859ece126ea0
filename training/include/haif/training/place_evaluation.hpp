#pragma once
// `haif eval place`: how well a belief imagines its room (docs/ALLOCENTRIC_MODEL.md).
// 1. The paper's "prediction error of unvisited positions vs number of observations": per room
//    width, `mazes` x `runs` walks of `views` views inside one room (the place-sequence protocol:
//    a uniformly drawn start pose inside the room, the room walk); after each view, the mean
//    squared pixel error of the predicted views at every pose of the room not visited yet.
// 2. Room discrimination: pairs of rooms that differ only in floor colour, only in shape (one
//    corridor opening walled up) or only by a white tile; a belief is confused when the other
//    room's views, at the poses where the two rooms look different, are predicted at least as
//    well as its own room's.
// 3. Places with their corridors (place_walk_evaluation.hpp): the gain and the prediction error
//    at the poses of walks that start in a corridor, by room or corridor and times seen.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/core/image.hpp"
#include "haif/env/maze.hpp"
#include "haif/models/place_model.hpp"
#include "haif/training/place_walk_evaluation.hpp"

namespace haif::training {

struct PlaceEvalConfig {
  std::vector<int> room_widths = {4, 5, 6, 7, 8};
  int mazes = 25;
  int runs = 5;
  int views = 40;
  int confusion_pairs = 50;  // per width and kind of difference
  std::uint64_t first_maze_seed = 100000;  // held out
  std::uint64_t seed = 0;
  int rooms_rows = 3;
  int rooms_cols = 3;
  int goal_rooms = 3;
  double forward_probability = 0.7;
  // "inside": each walk starts at a uniformly drawn pose inside the room (the place-sequence
  // protocol); "door": just inside a uniformly drawn corridor opening, facing into the room, as
  // an agent that has entered through a door (the paper's protocol).
  std::string start = "inside";
  // The curve has flattened once it is within this share of its total fall (view 1 to the last).
  double plateau_tolerance = 0.1;
};

struct WidthCurve {
  int room_tiles = 0;
  int runs = 0;
  std::vector<double> mse;  // [k - 1]: after k views, mean over runs
  double mean_view_baseline = 0.0;  // predicting the training data's mean view everywhere
  int views_to_plateau = 0;
};

struct ConfusionCount {
  int trials = 0;    // beliefs tested (two per pair)
  int confused = 0;
  // confused / trials; null when nothing was tested (no pair of rooms differed).
  nlohmann::json rate() const { return trials > 0 ? nlohmann::json(static_cast<double>(confused) / trials) : nlohmann::json(); }
};

// The room-discrimination rule. `predicted` holds a belief's views ([i][56][56][3] in [0, 1]) at
// the poses where its room and the other room look different; `own[i]` and `other[i]` are the
// true views (RGB bytes) of the two rooms there. The belief is confused when its predictions are
// at least as close (mean squared error) to the other room's views as to its own room's.
bool belief_confused(const std::vector<float>& predicted, const std::vector<std::vector<std::uint8_t>>& own,
                     const std::vector<std::vector<std::uint8_t>>& other);

struct PlaceEvalResult {
  std::vector<WidthCurve> curves;
  std::map<std::string, ConfusionCount> confusion;  // "colour", "shape", "white_tile"
  PlaceWalkGains place_walks;
  double seconds = 0.0;
  // First walk of each width: the true views at 8 unvisited poses (top), then their predictions
  // after 1, 3 and 15 views.
  ImageRGB strip;
  nlohmann::json to_json() const;  // the keys of the issue and the model card
  std::string curve_csv() const;   // width,views,mse_unvisited,runs
};

int views_to_plateau(const std::vector<double>& curve, double tolerance);

// Mean squared error of one predicted 56x56x3 view (values in [0, 1]) against a true RGB view.
double view_error(const float* predicted, const std::uint8_t* truth);

// Maze `seed` of the evaluation's layout with rooms of `room_tiles` tiles, no step budget.
env::Maze place_eval_maze(const PlaceEvalConfig& config, int room_tiles, std::uint64_t seed);

PlaceEvalResult evaluate_places(models::PlaceModel& model, const PlaceEvalConfig& config, bool progress);

}  // namespace haif::training
