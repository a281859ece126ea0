#pragma once
// Tunable values of the cognitive map, one struct per component, defaults here and only here.
// Every reader rejects unknown keys by name; docs/COGNITIVE_MAP.md lists the keys with units.
#include <nlohmann/json.hpp>
#include <string>

#include "haif/core/config.hpp"

namespace haif::cogmap {

// Continuous attractor network over (x, y, theta) (REFERENCE.md §5.5). The theta axis spans a
// full turn; 8 layers make the grid's quarter turns exact (the reference's 10 did not).
struct PoseCellConfig {
  int dim_xy = 20;
  int dim_th = 8;
  double cell_size = 1.0;      // grid cells of travel per pose cell
  int excite_width = 7;        // kernel side, cells (odd)
  double excite_sigma = 1.0;   // cells
  int inhibit_width = 5;       // kernel side, cells (odd)
  double inhibit_sigma = 2.0;  // cells
  // Theta has its own widths: 8 layers are 45 degrees each, and a packet as wide in theta as in
  // x, y would smear the heading and slow path integration down (cos of the spread).
  double excite_sigma_th = 0.5;     // theta cells
  double inhibit_sigma_th = 1.0;    // theta cells
  double global_inhibition = 2e-5;  // activity units (the network sums to 1)
  double inject_energy = 0.15;      // view-cell injection of a freshly seen view (decay 0)
  int peak_window = 3;              // half width of the decoding window around the peak, cells

  void validate(const std::string& where) const;
  static PoseCellConfig from_json(ConfigReader& reader);
  nlohmann::json to_json() const;
};

// Place templates (REFERENCE.md §5.4).
struct ViewCellConfig {
  double match_threshold = 0.10;  // a template matches when 1 - |cos| <= this
  double global_decay = 0.1;      // decay lost per step by every cell
  double active_decay = 1.0;      // decay gained by a cell each step it is active
  double template_rate = 1.0;     // share of the newest descriptor blended into a kept template (1 = replace)

  void validate(const std::string& where) const;
  static ViewCellConfig from_json(ConfigReader& reader);
  nlohmann::json to_json() const;
};

// Experience graph (REFERENCE.md §5.6); distances in grid cells between place origins.
struct ExperienceConfig {
  double new_place_distance = 3.0;     // an unknown view this close to a place is that place
  double match_distance = 6.0;         // a known view farther than this from its places is a new place
  double conflict_distance = 3.0;      // ... unless another place is this close: then odometry is wrong (re-localise)
  double pc_gate_distance = 3.0;       // pose cells: closer than this to the current place = not moved (cells)
  double door_match_distance = 2.0;    // a door query matches a recorded crossing this close
  double first_link_confidence = 0.5;  // confidence after one traversal; n traversals: 1 - (1 - c)^n
  bool auto_doors = true;              // record the entry and exit poses of a place as its doors
  int relax_loops = 20;                // relaxation sweeps per step (0 = never relax, the original)
  double relax_correction = 0.5;       // share of a link's error corrected per sweep at each end

  void validate(const std::string& where) const;
  static ExperienceConfig from_json(ConfigReader& reader);
  nlohmann::json to_json() const;
};

// Dijkstra over places (REFERENCE.md §6.7): an edge costs d * (1 + confidence_weight * (1 - c))
// + place_cost, with c the link confidence; a large weight is conservative (confirmed links),
// 0 is greedy (shortest).
struct PlannerConfig {
  double confidence_weight = 100.0;
  double place_cost = 0.0;             // cells added per place on the route
  double unlinked_confidence = 0.01;   // confidence of a hypothetical edge between unlinked places
  double unlinked_max_distance = 0.0;  // cells; 0 = only real links (the original: every pair)

  void validate(const std::string& where) const;
  static PlannerConfig from_json(ConfigReader& reader);
  nlohmann::json to_json() const;
};

struct CognitiveMapConfig {
  PoseCellConfig pose_cells;
  ViewCellConfig view_cells;
  ExperienceConfig experiences;
  PlannerConfig planner;

  // Keys: pose_cells, view_cells, experiences, planner (each optional).
  static CognitiveMapConfig from_json(ConfigReader& reader);
  static CognitiveMapConfig from_json(const nlohmann::json& object, const std::string& where = "cognitive_map");
  nlohmann::json to_json() const;
};

}  // namespace haif::cogmap
