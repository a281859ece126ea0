#include "haif/cogmap/config.hpp"

#include <string>

#include "haif/core/error.hpp"

namespace haif::cogmap {
namespace {

std::string str(double v) {
  nlohmann::json j = v;
  return j.dump();
}

void require_positive(double v, const std::string& where, const char* key) {
  require_config(v > 0.0, where + "." + key, "must be > 0, got " + str(v));
}
void require_non_negative(double v, const std::string& where, const char* key) {
  require_config(v >= 0.0, where + "." + key, "must be >= 0, got " + str(v));
}
void require_odd_width(int v, const std::string& where, const char* key) {
  require_config(v >= 1 && v % 2 == 1 && v <= 15, where + "." + key, "must be odd in 1..15, got " + std::to_string(v));
}

}  // namespace

void PoseCellConfig::validate(const std::string& where) const {
  require_config(dim_xy >= 4 && dim_xy <= 200, where + ".dim_xy", "must be in 4..200, got " + std::to_string(dim_xy));
  require_config(dim_th >= 4 && dim_th <= 360, where + ".dim_th", "must be in 4..360, got " + std::to_string(dim_th));
  require_positive(cell_size, where, "cell_size");
  require_odd_width(excite_width, where, "excite_width");
  require_odd_width(inhibit_width, where, "inhibit_width");
  require_config(excite_width <= dim_xy && excite_width <= dim_th && inhibit_width <= dim_xy && inhibit_width <= dim_th, where,
                 "kernel widths must not exceed dim_xy or dim_th");
  require_positive(excite_sigma, where, "excite_sigma");
  require_positive(inhibit_sigma, where, "inhibit_sigma");
  require_positive(excite_sigma_th, where, "excite_sigma_th");
  require_positive(inhibit_sigma_th, where, "inhibit_sigma_th");
  require_non_negative(global_inhibition, where, "global_inhibition");
  require_non_negative(inject_energy, where, "inject_energy");
  require_config(peak_window >= 0 && 2 * peak_window + 1 <= dim_xy && 2 * peak_window + 1 <= dim_th, where + ".peak_window",
                 "must be >= 0 with 2*peak_window+1 <= dim_xy and dim_th, got " + std::to_string(peak_window));
}

PoseCellConfig PoseCellConfig::from_json(ConfigReader& reader) {
  PoseCellConfig c;
  reader.read("dim_xy", c.dim_xy);
  reader.read("dim_th", c.dim_th);
  reader.read("cell_size", c.cell_size);
  reader.read("excite_width", c.excite_width);
  reader.read("excite_sigma", c.excite_sigma);
  reader.read("inhibit_width", c.inhibit_width);
  reader.read("inhibit_sigma", c.inhibit_sigma);
  reader.read("excite_sigma_th", c.excite_sigma_th);
  reader.read("inhibit_sigma_th", c.inhibit_sigma_th);
  reader.read("global_inhibition", c.global_inhibition);
  reader.read("inject_energy", c.inject_energy);
  reader.read("peak_window", c.peak_window);
  reader.finish();
  c.validate(reader.where());
  return c;
}

nlohmann::json PoseCellConfig::to_json() const {
  return {{"dim_xy", dim_xy},
          {"dim_th", dim_th},
          {"cell_size", cell_size},
          {"excite_width", excite_width},
          {"excite_sigma", excite_sigma},
          {"inhibit_width", inhibit_width},
          {"inhibit_sigma", inhibit_sigma},
          {"excite_sigma_th", excite_sigma_th},
          {"inhibit_sigma_th", inhibit_sigma_th},
          {"global_inhibition", global_inhibition},
          {"inject_energy", inject_energy},
          {"peak_window", peak_window}};
}

void ViewCellConfig::validate(const std::string& where) const {
  require_config(match_threshold >= 0.0 && match_threshold <= 1.0, where + ".match_threshold",
                 "must be in [0, 1], got " + str(match_threshold));
  require_non_negative(global_decay, where, "global_decay");
  require_non_negative(active_decay, where, "active_decay");
  require_config(template_rate > 0.0 && template_rate <= 1.0, where + ".template_rate",
                 "must be in (0, 1], got " + str(template_rate));
}

ViewCellConfig ViewCellConfig::from_json(ConfigReader& reader) {
  ViewCellConfig c;
  reader.read("match_threshold", c.match_threshold);
  reader.read("global_decay", c.global_decay);
  reader.read("active_decay", c.active_decay);
  reader.read("template_rate", c.template_rate);
  reader.finish();
  c.validate(reader.where());
  return c;
}

nlohmann::json ViewCellConfig::to_json() const {
  return {{"match_threshold", match_threshold},
          {"global_decay", global_decay},
          {"active_decay", active_decay},
          {"template_rate", template_rate}};
}

void ExperienceConfig::validate(const std::string& where) const {
  require_non_negative(new_place_distance, where, "new_place_distance");
  require_config(match_distance >= new_place_distance, where + ".match_distance",
                 "must be >= new_place_distance (" + str(new_place_distance) + "), got " + str(match_distance));
  require_non_negative(conflict_distance, where, "conflict_distance");
  require_non_negative(pc_gate_distance, where, "pc_gate_distance");
  require_non_negative(door_match_distance, where, "door_match_distance");
  require_config(first_link_confidence > 0.0 && first_link_confidence < 1.0, where + ".first_link_confidence",
                 "must be in (0, 1), got " + str(first_link_confidence));
  require_config(relax_loops >= 0 && relax_loops <= 10000, where + ".relax_loops",
                 "must be in 0..10000, got " + std::to_string(relax_loops));
  require_config(relax_correction > 0.0 && relax_correction <= 0.5, where + ".relax_correction",
                 "must be in (0, 0.5], got " + str(relax_correction));
}

ExperienceConfig ExperienceConfig::from_json(ConfigReader& reader) {
  ExperienceConfig c;
  reader.read("new_place_distance", c.new_place_distance);
  reader.read("match_distance", c.match_distance);
  reader.read("conflict_distance", c.conflict_distance);
  reader.read("pc_gate_distance", c.pc_gate_distance);
  reader.read("door_match_distance", c.door_match_distance);
  reader.read("first_link_confidence", c.first_link_confidence);
  reader.read("auto_doors", c.auto_doors);
  reader.read("relax_loops", c.relax_loops);
  reader.read("relax_correction", c.relax_correction);
  reader.finish();
  c.validate(reader.where());
  return c;
}

nlohmann::json ExperienceConfig::to_json() const {
  return {{"new_place_distance", new_place_distance},
          {"match_distance", match_distance},
          {"conflict_distance", conflict_distance},
          {"pc_gate_distance", pc_gate_distance},
          {"door_match_distance", door_match_distance},
          {"first_link_confidence", first_link_confidence},
          {"auto_doors", auto_doors},
          {"relax_loops", relax_loops},
          {"relax_correction", relax_correction}};
}

void PlannerConfig::validate(const std::string& where) const {
  require_non_negative(confidence_weight, where, "confidence_weight");
  require_non_negative(place_cost, where, "place_cost");
  require_config(unlinked_confidence >= 0.0 && unlinked_confidence <= 1.0, where + ".unlinked_confidence",
                 "must be in [0, 1], got " + str(unlinked_confidence));
  require_non_negative(unlinked_max_distance, where, "unlinked_max_distance");
}

PlannerConfig PlannerConfig::from_json(ConfigReader& reader) {
  PlannerConfig c;
  reader.read("confidence_weight", c.confidence_weight);
  reader.read("place_cost", c.place_cost);
  reader.read("unlinked_confidence", c.unlinked_confidence);
  reader.read("unlinked_max_distance", c.unlinked_max_distance);
  reader.finish();
  c.validate(reader.where());
  return c;
}

nlohmann::json PlannerConfig::to_json() const {
  return {{"confidence_weight", confidence_weight},
          {"place_cost", place_cost},
          {"unlinked_confidence", unlinked_confidence},
          {"unlinked_max_distance", unlinked_max_distance}};
}

CognitiveMapConfig CognitiveMapConfig::from_json(ConfigReader& reader) {
  CognitiveMapConfig c;
  if (reader.has("pose_cells")) {
    auto child = reader.child("pose_cells");
    c.pose_cells = PoseCellConfig::from_json(child);
  }
  if (reader.has("view_cells")) {
    auto child = reader.child("view_cells");
    c.view_cells = ViewCellConfig::from_json(child);
  }
  if (reader.has("experiences")) {
    auto child = reader.child("experiences");
    c.experiences = ExperienceConfig::from_json(child);
  }
  if (reader.has("planner")) {
    auto child = reader.child("planner");
    c.planner = PlannerConfig::from_json(child);
  }
  reader.finish();
  return c;
}

CognitiveMapConfig CognitiveMapConfig::from_json(const nlohmann::json& object, const std::string& where) {
  ConfigReader reader(object, where);
  return from_json(reader);
}

nlohmann::json CognitiveMapConfig::to_json() const {
  return {{"pose_cells", pose_cells.to_json()},
          {"view_cells", view_cells.to_json()},
          {"experiences", experiences.to_json()},
          {"planner", planner.to_json()}};
}

}  // namespace haif::cogmap
