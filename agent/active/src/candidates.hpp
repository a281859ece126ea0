#pragma once
// The policies the agent chooses among: local L-shaped policies, truncated where the egocentric
// model predicts a collision or the views showed a wall, and routes over the world's known floor
// to the nearest poses that still have something to show.
#include <functional>
#include <string>
#include <vector>

#include "free_energy.hpp"
#include "haif/models/ego_imagination.hpp"
#include "policies.hpp"
#include "world/world.hpp"

namespace haif::active {

enum class CandidateKind { Local, Route };
const char* kind_name(CandidateKind kind);  // "local", "route": steps.jsonl's policy_kind

struct Candidate {
  Policy actions;
  // The pose after each action from the decision's pose: computed once, read by every term.
  std::vector<env::Pose> poses;
  CandidateKind kind = CandidateKind::Local;
  PolicyTerms terms;
  double free_energy = 0.0;
};

// A candidate of `actions` from `start`, its poses walked once.
Candidate make_candidate(const env::Pose& start, Policy actions, CandidateKind kind);

// `policy` cut after `keep` actions (its first predicted collision) and before the first forward
// step into a wall the views showed (`wall_shown`); emptied when it starts forward against the
// wall a real collision just met; trailing turns dropped (they are scored at the cells they
// reach). `imagined` is how many of its steps the egocentric terms average over.
struct Truncation {
  Policy actions;
  int imagined = 0;
};
Truncation truncate_policy(const Policy& policy, int keep, const std::function<bool(int, int)>& wall_shown, const env::Pose& start, bool collided);

// What the local policies are imagined and scored with.
struct LocalPolicyScene {
  World& world;  // told of the imagination (the predicted world maps its floor from it)
  const models::EgoImaginer& ego;
  const AgentConfig& config;
  const GoalPreference& preference;
  bool seek_goal = false;  // a goal task: the preference terms count
};
// Distinct local policies of `lookahead` (ONE batched imagination), with their egocentric terms.
std::vector<Candidate> local_candidates(const LocalPolicyScene& scene, const env::Pose& pose, int lookahead, bool collided);

// The world's routes to the `count` nearest poses with something left to see.
std::vector<Candidate> route_candidates(const World& world, const env::Pose& pose, int count);

}  // namespace haif::active
