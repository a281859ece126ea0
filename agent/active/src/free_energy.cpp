#include "free_energy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

#include "haif/active/tile_reader.hpp"
#include "haif/env/observation.hpp"
#include "haif/env/view.hpp"

namespace haif::active {

using baselines::Occupancy;

double expected_free_energy(const PolicyTerms& t, const AgentConfig& c) {
  return -(c.w_map_gain * t.map_gain + c.w_allo_model_gain * t.allo_model_gain + c.w_ego_gain * t.ego_gain + c.w_allo_preference * t.allo_preference +
           c.w_ego_preference * t.ego_preference);
}

std::vector<double> policy_probabilities(const std::vector<double>& free_energy, double gamma) {
  std::vector<double> p(free_energy.size(), 0.0);
  if (free_energy.empty()) return p;
  const double best = *std::min_element(free_energy.begin(), free_energy.end());
  double total = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) total += p[i] = std::exp(-gamma * (free_energy[i] - best));
  for (double& x : p) x /= total;
  return p;
}

int choose_policy(const std::vector<double>& probabilities, bool sample, Rng& rng) {
  if (probabilities.empty()) return -1;
  if (!sample) return static_cast<int>(std::max_element(probabilities.begin(), probabilities.end()) - probabilities.begin());
  double u = rng.uniform();
  for (std::size_t i = 0; i < probabilities.size(); ++i) {
    u -= probabilities[i];
    if (u < 0.0) return static_cast<int>(i);
  }
  return static_cast<int>(probabilities.size()) - 1;
}

bool in_line_of_sight(const baselines::LocalMap& map, const env::Pose& p, int i, int j) {
  const int steps = std::max(std::abs(i - 3), std::abs(j - 6));
  for (int k = 1; k < steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    const int vi = static_cast<int>(std::lround(3 + (i - 3) * t)), vj = static_cast<int>(std::lround(6 + (j - 6) * t));
    const env::Vec2 w = env::view_to_world(p, vi, vj);
    if (map.at(w.x, w.y) == Occupancy::Blocked) return false;
  }
  return true;
}

double map_gain(const baselines::LocalMap& map, const std::vector<env::Pose>& poses) {
  std::set<std::pair<int, int>> revealed;
  for (const env::Pose& p : poses) {
    for (int i = 0; i < env::kViewTiles; ++i) {
      for (int j = 0; j < env::kViewTiles; ++j) {
        const env::Vec2 w = env::view_to_world(p, i, j);
        if (map.at(w.x, w.y) == Occupancy::Unknown && in_line_of_sight(map, p, i, j)) revealed.insert({w.x, w.y});
      }
    }
  }
  return static_cast<double>(revealed.size()) / std::max<std::size_t>(poses.size(), 1);
}

GoalPreference::GoalPreference(const std::vector<int>& colour_min, const std::vector<int>& colour_max) {
  for (std::size_t c = 0; c < 3; ++c) {
    min_[c] = static_cast<float>(colour_min.at(c));
    max_[c] = static_cast<float>(colour_max.at(c));
  }
}

bool GoalPreference::preferred(const std::array<float, 3>& rgb) const {
  for (std::size_t c = 0; c < 3; ++c) {
    const float v = std::min(rgb[c], 255.0f);
    if (v < min_[c] || v > max_[c]) return false;
  }
  return true;
}

bool GoalPreference::shown_in(const float* view) const {
  for (int i = 0; i < env::kViewTiles; ++i)
    for (int j = 0; j < env::kViewTiles; ++j)
      if (preferred(tile_mean(view, i, j))) return true;
  return false;
}

std::vector<env::Vec2> GoalPreference::cells_in(const std::uint8_t* rgb) const {
  std::vector<env::Vec2> out;
  for (int i = 0; i < env::kViewTiles; ++i)
    for (int j = 0; j < env::kViewTiles; ++j)
      if (preferred(tile_mean(rgb, i, j))) out.push_back({i, j});
  return out;
}

EgoTerms egocentric_terms(const models::Imagination& im, int index, int kept, const GoalPreference& preference) {
  const std::size_t row = static_cast<std::size_t>(index) * static_cast<std::size_t>(im.steps);
  double gain = 0.0, shown = 0.0;
  for (int t = 0; t < kept && t < im.steps; ++t) {
    gain += im.info_gain[row + static_cast<std::size_t>(t)];
    if (im.has_views && preference.shown_in(im.views.data() + (row + static_cast<std::size_t>(t)) * kViewFloats)) shown += 1.0;
  }
  return {gain / std::max(kept, 1), shown / std::max(kept, 1)};
}

}  // namespace haif::active
