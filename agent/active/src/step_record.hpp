#pragma once
// What one decision of the haif agent records for steps.jsonl (docs/AGENT.md, "Diagnostics per
// step"), filled as the step goes and written once. Absent fields are not written; numbers are
// written to four decimals, so that the same seed gives the same bytes.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/env/types.hpp"

namespace haif::active {

// Four decimals: how steps.jsonl writes every number an agent computed.
double round4(double x);

struct StepRecord {
  // --- perception and places ---
  std::optional<env::Pose> believed;  // map frame
  std::optional<int> place;
  nlohmann::json place_probabilities;  // {place: p}; null: absent
  std::optional<double> place_error;
  std::optional<std::string> place_event;  // "new", "recognised"
  std::optional<int> experience;
  // --- relocation ---
  bool lost = false;
  nlohmann::json hypotheses;           // the relocation's description; null: absent
  nlohmann::json relocalised;          // the place settled on, or "new_map"; null: absent
  std::optional<double> recheck;       // the share that reopened the doubt
  bool pose_corrected = false;         // the map re-anchored a pose the odometry misreported
  std::optional<double> separation;
  // --- the decision ---
  std::string mechanism;
  std::optional<std::string> policy;       // F/L/R
  std::optional<std::string> policy_kind;  // "local", "route"
  std::optional<double> free_energy;       // G
  std::optional<double> probability;       // P
  std::optional<double> info_gain;         // the W1 gain planning used: the map's, or the place model's where W1 weighs the map by 0
  std::optional<double> map_gain;          // the world's view gain (the occupancy map's, or the predicted floor's), where it has one
  std::optional<double> model_gain, ego_gain, preference;
  std::optional<std::size_t> policies;     // candidates scored
  std::optional<int> lookahead;
  bool continued = false;                  // an action of a committed policy
  std::optional<std::vector<int>> place_route;
  // The places whose link a bump closed (a door on the place route found shut): [from, to].
  std::optional<std::vector<int>> link_closed;

  nlohmann::json to_json() const;
};

}  // namespace haif::active
