#pragma once
// Expected free energy of a policy from its four terms (the paper's Eq. AIF_nav, with the
// preference entering with the sign that makes preferred outcomes more probable under
// softmax(-gamma G)), and the choice among policies.
#include <vector>

#include "haif/active/agent_config.hpp"
#include "haif/core/rng.hpp"

namespace haif::active {

struct PolicyTerms {
  double allo_gain = 0.0;        // unknown map cells the policy's views reveal, per action
  double allo_model_gain = 0.0;  // mean allocentric-model information gain over its poses
  double ego_gain = 0.0;         // mean egocentric information gain over its imagined steps
  double allo_preference = 0.0;  // share of its poses whose predicted view shows the preferred colour
  double ego_preference = 0.0;   // the same in the egocentric imagined views
};

// G = -(w1 allo_gain + w1' allo_model_gain + w2 ego_gain + w3 allo_preference + w4 ego_preference).
double expected_free_energy(const PolicyTerms& terms, const AgentConfig& config);

// softmax(-gamma G), computed stably.
std::vector<double> policy_probabilities(const std::vector<double>& free_energy, double gamma);

// A draw from `probabilities` (sample) or the most probable index (ties: the first).
int choose_policy(const std::vector<double>& probabilities, bool sample, Rng& rng);

}  // namespace haif::active
