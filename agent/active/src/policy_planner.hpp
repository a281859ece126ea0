#pragma once
// Planning by expected free energy over one decision: the local L-shaped policies (one batched
// egocentric imagination), their allocentric terms, the world's routes on a gain plateau, and the
// draw from softmax(-gamma G).
#include <vector>

#include "candidates.hpp"
#include "free_energy.hpp"
#include "haif/core/rng.hpp"
#include "places.hpp"
#include "world/world.hpp"

namespace haif::active {

class PolicyPlanner {
 public:
  // `prior_gain`: the place model's gain at a pose of a place never seen. All references outlive
  // the planner.
  PolicyPlanner(const AgentConfig& config, const models::EgoImaginer& ego, const GoalPreference& preference, double prior_gain);

  // The candidates of a decision and the best W1 gain among the local ones.
  struct Evaluation {
    std::vector<Candidate> candidates;
    double best_local_gain = 0.0;
  };
  struct Choice {
    int index = -1;
    double probability = 0.0;
  };

  // Local policies of `lookahead`, scored; replaced by the world's routes when no local policy
  // expects a W1 gain of routes_below_gain, or on a `plateau` whatever the gain (beside them the
  // local policies' only pull would be the egocentric gain: agents wandered on it to the budget,
  // docs/RESULTS.md, "Why the defaults").
  Evaluation evaluate(World& world, const Places& places, const env::Pose& pose, int lookahead, bool collided, bool seek_goal, bool plateau) const;
  // Local policies of `lookahead`, scored, no routes (the grow_lookahead fallback).
  std::vector<Candidate> local_policies(World& world, const Places& places, const env::Pose& pose, int lookahead, bool collided, bool seek_goal) const;
  // G of every candidate, and one drawn from softmax(-gamma G) (or the most probable).
  Choice choose(std::vector<Candidate>& candidates, Rng& rng) const;
  // The gain W1 plans by: the map's, or the place model's when the map's weighs nothing.
  double w1_gain(const PolicyTerms& t) const { return config_.w_map_gain > 0.0 ? t.map_gain : t.allo_model_gain; }

 private:
  void score(std::vector<Candidate>& candidates, const World& world, const Places& places, bool seek_goal) const;

  const AgentConfig& config_;
  const models::EgoImaginer& ego_;
  const GoalPreference& preference_;
  double prior_gain_;
  bool precision_gain_;
};

}  // namespace haif::active
