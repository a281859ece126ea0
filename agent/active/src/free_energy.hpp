#pragma once
// Expected free energy of a policy (the paper's Eq. AIF_nav, the preference entering with the
// sign that makes preferred outcomes more probable under softmax(-gamma G)), each of its terms as
// a function of what it needs, and the choice among policies.
#include <array>
#include <cstdint>
#include <vector>

#include "haif/active/agent_config.hpp"
#include "haif/baselines/local_map.hpp"
#include "haif/core/rng.hpp"
#include "haif/env/observation.hpp"
#include "haif/models/ego_imagination.hpp"
#include "policies.hpp"

namespace haif::active {

// Values of one predicted view [56][56][3]: a float per byte of a real one.
inline constexpr std::size_t kViewFloats = env::kViewBytes;

struct PolicyTerms {
  double map_gain = 0.0;         // unknown map cells the policy's views reveal, per action (W1)
  double allo_model_gain = 0.0;  // mean allocentric-model information gain over its poses (W1')
  double ego_gain = 0.0;         // mean egocentric information gain over its imagined steps (W2)
  double allo_preference = 0.0;  // share of its poses whose predicted view shows the goal (W3)
  double ego_preference = 0.0;   // the same in the egocentric imagined views (W4)
};

// G = -(w1 map_gain + w1' allo_model_gain + w2 ego_gain + w3 allo_preference + w4 ego_preference).
double expected_free_energy(const PolicyTerms& terms, const AgentConfig& config);

// softmax(-gamma G), computed stably.
std::vector<double> policy_probabilities(const std::vector<double>& free_energy, double gamma);

// A draw from `probabilities` (sample) or the most probable index (ties: the first).
int choose_policy(const std::vector<double>& probabilities, bool sample, Rng& rng);

// --- W1: the occupancy map's gain ---
// Cells of unknown content that the views from `poses` (a policy's, one per action) might show,
// each counted once, per action: an upper bound where a view cell counts unless a known wall lies on the
// straight line to it, so the cells behind doors and round corners draw the agent towards them
// (the exact occlusion here explored more slowly: docs/RESULTS.md, "Why the defaults").
double map_gain(const baselines::LocalMap& map, const std::vector<env::Pose>& poses);
// No known wall on the segment from the agent's view cell (3, 6) to view cell (i, j) at `pose`.
bool in_line_of_sight(const baselines::LocalMap& map, const env::Pose& pose, int i, int j);

// --- W3 / W4: the preferred observation, a tile whose mean colour lies in a range ---
class GoalPreference {
 public:
  GoalPreference(const std::vector<int>& colour_min, const std::vector<int>& colour_max);
  // A tile mean colour (0..255; a model's prediction may overshoot, so it is clamped first).
  bool preferred(const std::array<float, 3>& rgb) const;
  // Any tile of a float view [56][56][3] in [0, 1] is preferred.
  bool shown_in(const float* view) const;
  // The view cells (i, j) of a real 56x56x3 view whose tile is preferred: where the goal is seen.
  std::vector<env::Vec2> cells_in(const std::uint8_t* rgb) const;

 private:
  std::array<float, 3> min_{}, max_{};
};

// --- W2 / W4: the egocentric terms of imagined policy `index`, over its first `kept` steps ---
struct EgoTerms {
  double gain = 0.0;
  double preference = 0.0;
};
// `preference` is consulted only when the imagination holds views.
EgoTerms egocentric_terms(const models::Imagination& imagination, int index, int kept, const GoalPreference& preference);

}  // namespace haif::active
