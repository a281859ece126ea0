#pragma once
// The allocentric terms of G for a set of candidates: W1 (the occupancy map's gain, where the
// world keeps one), and when asked, W1' (the place model's expected information gain) and W3 (the
// share of poses whose predicted view shows the goal). Each pose along a policy is asked of the
// place that owns its cell, of the prior once the path has crossed a door into cells no place
// owns or stands on a cell exploration has not reached, else of the current place; every place
// is asked once, for all its poses, in one batch.
#include <vector>

#include "candidates.hpp"
#include "free_energy.hpp"
#include "places.hpp"
#include "world/world.hpp"

namespace haif::active {

struct AllocentricScene {
  const World& world;
  const Places& places;
  double prior_gain = 0.0;              // the place model's gain at a pose of a place never seen
  // The place model is asked only when W1' or W3 counts; once asked, both terms are filled.
  bool model_gain = false;                     // W1' counts
  const GoalPreference* preference = nullptr;  // W3 counts, with this preference (nullptr: it does not)
  bool precision_gain = false;  // W1' by the place model's precision gain instead of its KL
};

// Fills terms.map_gain (where the world keeps an occupancy map), and terms.allo_model_gain and
// terms.allo_preference when asked, of every candidate.
void score_allocentric(std::vector<Candidate>& candidates, const AllocentricScene& scene);

}  // namespace haif::active
