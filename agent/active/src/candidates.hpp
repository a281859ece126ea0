#pragma once
// The policies the agent chooses among: local L-shaped policies, truncated where the egocentric
// model predicts a collision or the map shows a wall, and routes over known cells to the nearest
// poses that still have something to show.
#include <string>
#include <vector>

#include "free_energy.hpp"
#include "haif/baselines/local_map.hpp"
#include "haif/models/ego_imagination.hpp"
#include "policies.hpp"
#include "predicted_floor.hpp"

namespace haif::active {

enum class CandidateKind { Local, Route };
const char* kind_name(CandidateKind kind);  // "local", "route": steps.jsonl's policy_kind

struct Candidate {
  Policy actions;
  CandidateKind kind = CandidateKind::Local;
  PolicyTerms terms;
  double free_energy = 0.0;
};

// `policy` cut after `keep` actions (its first predicted collision) and before the first forward
// step into a wall the map knows; emptied when it starts forward against the wall a real
// collision just met; trailing turns dropped (they are scored at the cells they reach).
// `imagined` is how many of its steps the egocentric terms average over.
struct Truncation {
  Policy actions;
  int imagined = 0;
};
Truncation truncate_policy(const Policy& policy, int keep, const baselines::LocalMap& map, const env::Pose& start, bool collided);

// What the local policies are imagined and scored with.
struct LocalPolicyScene {
  const baselines::LocalMap& map;
  const models::EgoImaginer& ego;
  const AgentConfig& config;
  const GoalPreference& preference;
  bool seek_goal = false;  // a goal task: the preference terms count
  PredictedFloor* floor = nullptr;  // given: learns the floor from this imagination
};
// Distinct local policies of `lookahead` (ONE batched imagination), with their egocentric terms.
std::vector<Candidate> local_candidates(const LocalPolicyScene& scene, const env::Pose& pose, int lookahead, bool collided);

// Routes over known free cells to the `count` nearest poses whose view would certainly show
// unknown cells (frontier.hpp), far enough apart (Manhattan distance > 2) to be different choices.
std::vector<Candidate> route_candidates(const baselines::LocalMap& map, const env::Pose& pose, int count);
// Without decoded tiles: routes over the predicted floor to the nearest cells no one stood on.
std::vector<Candidate> route_candidates(const PredictedFloor& floor, const env::Pose& pose, int count);

}  // namespace haif::active
