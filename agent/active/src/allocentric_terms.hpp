#pragma once
// The allocentric terms of G for a set of candidates: W1 (the occupancy map's gain), and when
// asked, W1' (the place model's expected information gain) and W3 (the share of poses whose
// predicted view shows the goal). Each pose along a policy is asked of the place that owns its
// cell, of the prior once the path has crossed a door into cells no place owns, else of the
// current place; every place is asked once, for all its poses, in one batch.
#include <vector>

#include "candidates.hpp"
#include "free_energy.hpp"
#include "haif/baselines/local_map.hpp"
#include "places.hpp"
#include "predicted_floor.hpp"

namespace haif::active {

struct AllocentricScene {
  const baselines::LocalMap& map;
  const Places& places;
  double prior_gain = 0.0;              // the place model's gain at a pose of a place never seen
  // The place model is asked only when W1' or W3 counts; once asked, both terms are filled.
  bool model_gain = false;                     // W1' counts
  const GoalPreference* preference = nullptr;  // W3 counts, with this preference (nullptr: it does not)
  bool map_gain = true;  // false without decoded tiles: the map is empty and its gain means nothing
  bool precision_gain = false;  // W1' by the place model's precision gain instead of its KL
  // Given (without decoded tiles, where no door says where the current place ends): a pose on a
  // cell the floor has not reached is asked of the prior, its view being news to every belief.
  const PredictedFloor* floor = nullptr;
};

// Fills terms.map_gain (when the scene asks), and terms.allo_model_gain and terms.allo_preference when asked, of every
// candidate starting at `start`.
void score_allocentric(std::vector<Candidate>& candidates, const env::Pose& start, const AllocentricScene& scene);

}  // namespace haif::active
