#include "policy_planner.hpp"

#include <algorithm>

#include "allocentric_terms.hpp"

namespace haif::active {

PolicyPlanner::PolicyPlanner(const AgentConfig& config, const models::EgoImaginer& ego, const GoalPreference& preference, double prior_gain)
    : config_(config), ego_(ego), preference_(preference), prior_gain_(prior_gain), precision_gain_(config.allo_gain == AlloGain::Precision) {}

std::vector<Candidate> PolicyPlanner::local_policies(World& world, const Places& places, const env::Pose& pose, int lookahead, bool collided, bool seek_goal) const {
  std::vector<Candidate> candidates = local_candidates(LocalPolicyScene{world, ego_, config_, preference_, seek_goal}, pose, lookahead, collided);
  score(candidates, world, places, seek_goal);
  return candidates;
}

void PolicyPlanner::score(std::vector<Candidate>& candidates, const World& world, const Places& places, bool seek_goal) const {
  const bool preference = seek_goal && config_.w_allo_preference > 0.0;
  score_allocentric(candidates, AllocentricScene{world, places, prior_gain_, config_.w_allo_model_gain > 0.0, preference ? &preference_ : nullptr, precision_gain_});
}

PolicyPlanner::Evaluation PolicyPlanner::evaluate(World& world, const Places& places, const env::Pose& pose, int lookahead, bool collided, bool seek_goal,
                                                  bool plateau) const {
  Evaluation e;
  e.candidates = local_policies(world, places, pose, lookahead, collided, seek_goal);
  for (const Candidate& c : e.candidates) e.best_local_gain = std::max(e.best_local_gain, w1_gain(c.terms));
  if (plateau) e.best_local_gain = 0.0;
  if (e.best_local_gain < config_.routes_below_gain) {
    std::vector<Candidate> routes = route_candidates(world, pose, config_.route_candidates);
    if (!routes.empty()) {
      score(routes, world, places, seek_goal);
      e.candidates = std::move(routes);
    }
  }
  return e;
}

PolicyPlanner::Choice PolicyPlanner::choose(std::vector<Candidate>& candidates, Rng& rng) const {
  std::vector<double> g;
  for (Candidate& c : candidates) g.push_back(c.free_energy = expected_free_energy(c.terms, config_));
  const std::vector<double> p = policy_probabilities(g, config_.gamma);
  const int chosen = choose_policy(p, config_.sample_policy, rng);
  return {chosen, p[static_cast<std::size_t>(chosen)]};
}

}  // namespace haif::active
