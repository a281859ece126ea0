#pragma once
// Every knob of the haif agent, so that a sweep can vary any of them. Defaults live here, once;
// the field table in agent_config.cpp names each knob's key and allowed values once, and drives
// validation, reading and writing. A JSON file (or repeated key=value overrides, "section.key" for
// a sectioned knob) changes only what it names and rejects unknown keys. Modes are enums, named
// in JSON as the table says. Presets are named starting points, each the defaults with its
// column of one table (agent_config.cpp): "haif" (the defaults), "authors" (the original code's
// behaviour, REFERENCE.md §6.3) and "paper" (the paper's agent on its learned models alone). A
// knob that one world alone reads lives in that world's section ("predicted.*"). docs/AGENT.md
// says what each knob does and why it has its default; the measurements behind the defaults are
// in docs/RESULTS.md with their commands.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace haif::active {

// What begins and ends a place: "room_floor", a place per room of coloured floor the tile reader
// decodes (corridors are black); "predicted_room", the same on the floor the egocentric model
// predicts, a room being floor in 2x2 blocks (corridors are one cell wide); "prediction", the place
// model's prediction error, as the authors' code (the knobs below); "none", one place for the
// whole episode (the ablation without place shifting).
enum class PlaceBoundary { RoomFloor, PredictedRoom, Prediction, None };
// A goal remembered in another place: "floor", the shortest route over the known floor to its
// cell; "places", Dijkstra over the cognitive map's places, the next place's entry door the
// sub-objective, the goal cell only in the goal's own place.
enum class GoalRoute { Floor, Places };
// W1' by "kl", KL(belief after fusing the predicted view || now), as the authors' code; or by
// "precision", the precision alone (falls as a place becomes known).
enum class AlloGain { Kl, Precision };
// "map": hypotheses from the occupancy map, actions that separate them (map_relocation.cpp);
// "place_model": hypotheses from the place model's best-matching poses, actions by G_doubt, as the
// authors (place_model_relocation.cpp).
enum class RelocationMethod { Map, PlaceModel };
// How the world of decoded tiles (control_reads_tiles true) reads a view's cells: "tiles", the
// exact tile reader (an 8x8 tile names its cell only as the renderer draws it); "learned", the
// view reader (weights/view.pt, docs/VIEW_READER.md), trained on perturbed views: no tile is
// decoded, so it reads what the exact reader cannot.
enum class CellReader { Tiles, Learned };
// When no policy is left: "grow_lookahead", "least_recent_place" (cognitive map), "ego_push".
enum class Fallback { GrowLookahead, LeastRecentPlace, EgoPush };

// The doubt after an unannounced move: how hypotheses are proposed, weighed and told apart.
struct RelocationConfig {
  RelocationMethod method = RelocationMethod::Map;
  int lookahead = 6;           // of the L-shaped policies that tell map hypotheses apart
  double margin = 0.02;        // map evidence a hypothesis may trail the best one by
  int max_candidates = 64;     // candidate poses kept from the first view
  double map_evidence = 1.0;   // error per step for the share of the view the map contradicts
  double new_place_disagreement = 0.25;  // that share for a place outside the map
  bool floor_colour = true;    // floor cells of another colour than remembered contradict the map
  // After settling, a view whose known cells (at least recheck_min_cells) the map contradicts by
  // more than this share reopens the doubt, at most max_rechecks times per move (0 = never).
  double recheck = 0.1;
  int recheck_min_cells = 6;
  int max_rechecks = 2;
  int poses_per_place = 8;     // place_model: best-matching poses per remembered place
  double temperature = 0.01;   // P(hypothesis) ~ exp(-summed error / temperature)
  double confidence = 0.95;    // place_model: settle when one hypothesis is this probable
  int max_steps = 12;          // settle on the best hypothesis after this many doubt steps
};

// What only the world the egocentric model predicts reads (control_reads_tiles false,
// world/predicted_world.hpp); under decoded tiles these must stay at their defaults.
struct PredictedWorldConfig {
  // A cell within this many cells (Chebyshev) of one stood on counts as reached, for W1
  // (unreached cells are scored by the prior) and for the routes (predicted_floor.hpp).
  int visit_reach = 1;
  // A floor cell a view from a pose stood on showed also counts as reached: the sensor's own
  // field (7x7 ahead) and occlusion, over the predicted floor, a cell nobody predicted floor
  // blocking the line (predicted_floor.hpp, look).
  bool view_reach = false;
  // Under "predicted_room" the room cue reads the cells fewer than this many cells off the
  // agent's in each axis (set it to the mazes' room size): a corridor the model saw from afar, its
  // side walls taken for floor, joins no rooms.
  int room_extent = 4;
  // Under "predicted_room" a cell not stood on is room floor only where the mean collision of
  // its last 4 probes from within 3 actions is below this (routes take collision_threshold on
  // the nearest prediction): one probe that calls a door's side wall floor makes no room.
  double room_floor_threshold = 0.5;
};

struct AgentConfig {
  std::string preset = "haif";
  // false (preset paper): the control path decides from the learned models and the cognitive
  // map alone; the tile reader refuses to decode, so no occupancy map, floor colour or exact
  // occlusion reaches a decision, and the knobs that need them must be off (validate says which).
  bool control_reads_tiles = true;
  CellReader cell_reader = CellReader::Tiles;  // with control_reads_tiles true
  // A cell the view reader names with less confidence than this is read as unseen.
  double learned_cell_confidence = 0.8;
  // Where the world keeps an occupancy map, a view it contradicts at the odometry's pose but not
  // at the pose a misreported step would have reached re-anchors the map there (drift).
  bool track_pose = true;

  // --- policies (REFERENCE.md §6.2) ---
  int lookahead = 4;       // L of the L-shaped policies
  int max_lookahead = 7;   // the grow_lookahead fallback stops here
  bool backward_quadrants = true;  // the two quadrants behind the agent as well as the two ahead
  bool collision_check = true;     // truncate policies at the first predicted collision
  double collision_threshold = 0.5;  // a predicted collision probability above this blocks a step
  int ego_samples = 1;             // posterior samples of the egocentric imagination
  // Actions of a chosen policy executed before planning again (1: the paper's first action only).
  // A collision, a place transition, a newly seen goal or a wall now seen ahead ends it early.
  int commit_steps = 4;
  // A chosen route is followed to its end (same interruptions); off, it commits commit_steps.
  bool commit_routes = false;

  // --- expected free energy: G = -(w1 map gain + w1' allo model gain + w2 ego gain + w3 allo
  //     preference + w4 ego preference) (free_energy.hpp) ---
  double w_map_gain = 1.0;         // unknown occupancy-map cells the policy's views reveal
  double w_allo_model_gain = 0.0;  // the place model's expected information gain
  AlloGain allo_gain = AlloGain::Kl;
  double w_ego_gain = 0.05;
  double w_allo_preference = 10.0;
  double w_ego_preference = 0.0;
  double gamma = 20.0;             // P(policy) = softmax(-gamma G)
  bool sample_policy = true;       // sample from P(policy); false: take the most probable
  // Routes to the nearest unexplored poses replace the local policies when no local policy
  // expects a W1 gain above this; with none left to route to, exploration is finished.
  double routes_below_gain = 0.25;
  // This many decisions running on one cell is a plateau too, whatever the local gain: two
  // turns that each expect a gain the other undoes never reach it (0: never).
  int plateau_after_turns = 0;
  int route_candidates = 4;
  GoalRoute goal_route = GoalRoute::Floor;  // "places" needs control_reads_tiles false

  // --- places (REFERENCE.md §4.3, §6.5) ---
  PlaceBoundary place_boundary = PlaceBoundary::RoomFloor;
  double boundary_error = 0.025;   // prediction error, before fusing, that marks a new place
  double recognition_error = 0.02; // a remembered place explains a view below this error
  bool remembered_places = true;   // off: every boundary starts a new place
  int min_place_views = 3;         // a place younger than this is never left by a boundary
  bool door_boundary = false;      // stepping off a door into a region no place claims is a boundary
  int max_places = 64;             // one-hot place identities handed to the cognitive map

  RelocationConfig relocation;
  PredictedWorldConfig predicted;

  // --- stuck handling (REFERENCE.md §6.4), tried in this order when no policy is left ---
  std::vector<Fallback> fallbacks = {Fallback::GrowLookahead, Fallback::LeastRecentPlace, Fallback::EgoPush};

  // --- goal (REFERENCE.md §6.6): the preferred observation as a tile's mean colour, 0..255 ---
  std::vector<int> goal_colour_min = {235, 235, 235};
  std::vector<int> goal_colour_max = {255, 255, 255};

  bool map_relocation() const { return relocation.method == RelocationMethod::Map; }

  void validate() const;
  nlohmann::json to_json() const;
  // Reads every key of `object` over `base`; ConfigError names an unknown or bad key.
  static AgentConfig from_json(const nlohmann::json& object, const std::string& where, AgentConfig base);
  static AgentConfig preset_named(const std::string& name);  // ConfigError for an unknown one
  // Every knob's key ("section.key" for a sectioned one), in the table's order.
  static std::vector<std::string> keys();
};

// A config from an optional file (its "agent" section, or the whole object) and "key=value"
// overrides (values parsed as JSON, else taken as strings; "relocation.margin=0.03" sets a
// sectioned knob). A "preset" key, in the file or the overrides, starts from that preset.
AgentConfig load_agent_config(const std::string& path, const std::vector<std::string>& overrides);

// A stable short hash of a config and the checkpoints it runs with, for result keys.
std::string config_fingerprint(const nlohmann::json& options);

}  // namespace haif::active
