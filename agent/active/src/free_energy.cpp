#include "free_energy.hpp"

#include <algorithm>
#include <cmath>

namespace haif::active {

double expected_free_energy(const PolicyTerms& t, const AgentConfig& c) {
  return -(c.w_allo_gain * t.allo_gain + c.w_allo_model_gain * t.allo_model_gain + c.w_ego_gain * t.ego_gain + c.w_allo_preference * t.allo_preference +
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

}  // namespace haif::active
