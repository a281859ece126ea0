#pragma once
// Every knob of the haif agent, so that a sweep can vary any of them. Defaults live here, once;
// a JSON file (or repeated key=value overrides) changes only what it names and rejects unknown
// keys. Presets are named starting points: "haif" (the defaults) and "authors" (the original
// code's behaviour, REFERENCE.md §6.3: allocentric information gain only, lookahead 5).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace haif::active {

struct AgentConfig {
  std::string preset = "haif";

  // --- policies (REFERENCE.md §6.2) ---
  int lookahead = 4;       // L of the L-shaped policies
  int max_lookahead = 7;   // the grow_lookahead fallback stops here
  bool backward_quadrants = true;  // the two quadrants behind the agent as well as the two ahead
  bool collision_check = true;     // truncate policies at the first predicted collision
  double collision_threshold = 0.5;
  int ego_samples = 1;             // posterior samples of the egocentric imagination
  // Actions of a chosen policy executed before planning again (1: the paper's first action only,
  // which makes the agent dither between turns whose policies score alike). A collision, a place
  // transition, a newly seen goal or a wall now seen ahead ends the commitment early.
  int commit_steps = 4;

  // --- expected free energy: G = -(w1 allo gain + w2 ego gain + w3 allo pref + w4 ego pref) ---
  // The allocentric gain has two estimates: the occupancy map's (cells of unknown content the
  // policy's views would reveal, per action) and the allocentric model's (KL of the place belief
  // after fusing a predicted view). The model's does not fall in corridors, which it never saw in
  // training (docs/AGENT.md), so by default only the map's enters W1.
  double w_allo_gain = 1.0;
  double w_allo_model_gain = 0.0;
  double w_ego_gain = 0.05;      // the egocentric gain (3-6, with little spread) only breaks ties
  double w_allo_preference = 10.0;
  double w_ego_preference = 0.0;  // needs imagined views at every step (>= 80 ms); off by default
  double gamma = 20.0;            // P(policy) = softmax(-gamma G); sharp: a cell per action apart is decisive (validation: 1.42 -> 1.17 median steps over oracle from gamma 2)
  bool sample_policy = true;      // sample from P(policy); false: take the most probable
  // Route policies to the nearest unexplored poses join the candidates when no local policy
  // expects to learn more than this (the allocentric gain of a fully seen pose is 5-7).
  double stuck_gain = 0.25;
  int route_candidates = 4;

  // --- places (REFERENCE.md §4.3, §6.5) ---
  double boundary_error = 0.025;   // prediction error, before fusing, that marks a new place
  double recognition_error = 0.02; // a remembered place explains a view below this error
  bool remembered_places = true;   // off: every boundary starts a new place
  int min_place_views = 3;         // a place younger than this is never left by a boundary
  bool door_boundary = false;      // stepping off a door into a region no place claims also marks a boundary (validation: exploration localisation 0.99 -> 1.00, aliasing 0.88 -> 0.85)
  // Poses of each remembered place kept as hypotheses after a move, when map_relocation is off: a
  // square room looks the same from up to 8 poses, so fewer can drop the true one (validation
  // aliasing 99040..99239, with map_colour and relocation_recheck: 3 -> 8, success 0.980 -> 0.985).
  int doubt_poses_per_place = 8;
  double doubt_temperature = 0.01; // P(hypothesis) ~ exp(-summed error / temperature)
  double doubt_confidence = 0.95;  // resolve doubt when one hypothesis has this probability (map_relocation off)
  int max_doubt_steps = 12;        // then settle on the best hypothesis
  // While lost, error added per step to a hypothesis for the share of the view's known cells
  // that the occupancy map contradicts at its pose; the new-place hypothesis gets new_place_disagreement.
  double map_evidence = 1.0;       // validation aliasing 99000..99039: localisation 0.81 -> 0.85 from 0
  double new_place_disagreement = 0.25;
  // Floor cells whose colour differs from the one the map remembers count as contradicted too:
  // the occupancy map alone cannot tell a red room from a blue one.
  bool map_colour = true;
  // After a relocation settles, a view whose known cells the map contradicts by more than this
  // share reopens the doubt, at most twice per move (0 = never). Validation aliasing
  // 99040..99239: localisation 0.886 -> 0.935 with map_colour, success 0.98 either way; without
  // map_colour it never fires (the look-alike rooms agree in walls and doors).
  double relocation_recheck = 0.1;
  // Relocation by the occupancy map (false: by the place model, as the authors). The hypotheses
  // are the known poses whose first view the map contradicts least (within relocation_margin of
  // the best share); while two of them remain that some L-shaped policy of relocation_lookahead
  // would tell apart (their maps predict different views or bumps), the agent follows the policy
  // that separates most of them soonest, and it settles on the place model's favourite once none
  // does or max_doubt_steps are spent. A hypothesis is dropped when its summed map evidence
  // (map_evidence times the contradicted share, per view; a bump into a cell its map knows as
  // floor counts as a whole view) exceeds the best one's by relocation_margin. Validation aliasing
  // 99040..99239: localisation 0.935 -> 0.978, success 0.985 -> 0.995, steps over the oracle
  // 1.16 -> 1.00; the first settled pose was right in 185 of 199 moves instead of 123 of 200.
  bool map_relocation = true;
  int relocation_lookahead = 6;
  double relocation_margin = 0.02;
  int relocation_hypotheses = 64;  // the most candidate poses kept from the first view

  // --- stuck handling (REFERENCE.md §6.4), tried in this order when no policy is left ---
  std::vector<std::string> fallbacks = {"grow_lookahead", "least_recent_place", "ego_push"};

  // --- goal (REFERENCE.md §6.6): the preferred observation as a colour range on 0..255 ---
  std::vector<int> goal_colour_min = {235, 235, 235};
  std::vector<int> goal_colour_max = {275, 275, 275};

  int max_places = 64;  // one-hot place identities handed to the cognitive map

  void validate() const;
  nlohmann::json to_json() const;
  // Reads every key of `object` over `base`; ConfigError names an unknown or bad key.
  static AgentConfig from_json(const nlohmann::json& object, const std::string& where, AgentConfig base);
  static AgentConfig preset_named(const std::string& name);  // ConfigError for an unknown one
};

// A config from an optional file (its "agent" section, or the whole object) and "key=value"
// overrides (values parsed as JSON, else taken as strings). A "preset" key, in the file or the
// overrides, starts from that preset.
AgentConfig load_agent_config(const std::string& path, const std::vector<std::string>& overrides);

// A stable short hash of a config and the checkpoints it runs with, for result keys.
std::string config_fingerprint(const nlohmann::json& options);

}  // namespace haif::active
