#include "haif/cogmap/config.hpp"

#include <string>
#include <type_traits>

#include "haif/core/error.hpp"
#include "haif/core/knobs.hpp"

namespace haif::cogmap {
namespace {

const char* const kPositive = "must be > 0";
const char* const kNonNegative = "must be >= 0";
const char* const kOddWidth = "must be odd in 1..15";
const char* const kPeakWindow = "must be >= 0 with 2*peak_window+1 <= dim_xy and dim_th";

// The components' field tables: every knob once, with its key and rule, in the file's order.
template <class Config, class Visit>
void for_each_component_knob(Config& c, Visit&& visit) {
  using Component = std::remove_const_t<Config>;
  if constexpr (std::is_same_v<Component, PoseCellConfig>) {
    visit("dim_xy", c.dim_xy, knobs::closed(4, 200, "must be in 4..200"));
    visit("dim_th", c.dim_th, knobs::closed(4, 360, "must be in 4..360"));
    visit("cell_size", c.cell_size, knobs::above(0, kPositive));
    visit("excite_width", c.excite_width, knobs::odd_in(1, 15, kOddWidth));
    visit("excite_sigma", c.excite_sigma, knobs::above(0, kPositive));
    visit("inhibit_width", c.inhibit_width, knobs::odd_in(1, 15, kOddWidth));
    visit("inhibit_sigma", c.inhibit_sigma, knobs::above(0, kPositive));
    visit("excite_sigma_th", c.excite_sigma_th, knobs::above(0, kPositive));
    visit("inhibit_sigma_th", c.inhibit_sigma_th, knobs::above(0, kPositive));
    visit("global_inhibition", c.global_inhibition, knobs::at_least(0, kNonNegative));
    visit("inject_energy", c.inject_energy, knobs::at_least(0, kNonNegative));
    visit("peak_window", c.peak_window, knobs::at_least(0, kPeakWindow));  // and within the dimensions, after the table
  } else if constexpr (std::is_same_v<Component, ViewCellConfig>) {
    visit("match_threshold", c.match_threshold, knobs::closed(0, 1, "must be in [0, 1]"));
    visit("global_decay", c.global_decay, knobs::at_least(0, kNonNegative));
    visit("active_decay", c.active_decay, knobs::at_least(0, kNonNegative));
    visit("template_rate", c.template_rate, knobs::open_closed(0, 1, "must be in (0, 1]"));
  } else if constexpr (std::is_same_v<Component, ExperienceConfig>) {
    visit("new_place_distance", c.new_place_distance, knobs::at_least(0, kNonNegative));
    visit("match_distance", c.match_distance, knobs::anything());  // >= new_place_distance, after the table
    visit("conflict_distance", c.conflict_distance, knobs::at_least(0, kNonNegative));
    visit("pc_gate_distance", c.pc_gate_distance, knobs::at_least(0, kNonNegative));
    visit("door_match_distance", c.door_match_distance, knobs::at_least(0, kNonNegative));
    visit("first_link_confidence", c.first_link_confidence, knobs::open(0, 1, "must be in (0, 1)"));
    visit("auto_doors", c.auto_doors, knobs::anything());
    visit("relax_loops", c.relax_loops, knobs::closed(0, 10000, "must be in 0..10000"));
    visit("relax_correction", c.relax_correction, knobs::open_closed(0, 0.5, "must be in (0, 0.5]"));
  } else {
    static_assert(std::is_same_v<Component, PlannerConfig>);
    visit("confidence_weight", c.confidence_weight, knobs::at_least(0, kNonNegative));
    visit("place_cost", c.place_cost, knobs::at_least(0, kNonNegative));
    visit("unlinked_confidence", c.unlinked_confidence, knobs::closed(0, 1, "must be in [0, 1]"));
    visit("unlinked_max_distance", c.unlinked_max_distance, knobs::at_least(0, kNonNegative));
  }
}

template <class Component>
void check_knobs(const Component& c, const std::string& where) {
  for_each_component_knob(c, knobs::Checker{where + "."});
}

// Reads the knobs `reader` names (rejecting any other key) and checks the result.
template <class Component>
Component read_knobs(ConfigReader& reader) {
  Component c;
  knobs::Reader read(reader);
  for_each_component_knob(c, read);
  read.finish();
  c.validate(reader.where());
  return c;
}

template <class Component>
nlohmann::json write_knobs(const Component& c) {
  nlohmann::json out = nlohmann::json::object();
  for_each_component_knob(c, knobs::Writer{out});
  return out;
}

std::string number_json(double v) { return nlohmann::json(v).dump(); }

}  // namespace

void PoseCellConfig::validate(const std::string& where) const {
  check_knobs(*this, where);
  require_config(excite_width <= dim_xy && excite_width <= dim_th && inhibit_width <= dim_xy && inhibit_width <= dim_th, where,
                 "kernel widths must not exceed dim_xy or dim_th");
  require_config(2 * peak_window + 1 <= dim_xy && 2 * peak_window + 1 <= dim_th, where + ".peak_window",
                 std::string(kPeakWindow) + ", got " + std::to_string(peak_window));
}

PoseCellConfig PoseCellConfig::from_json(ConfigReader& reader) { return read_knobs<PoseCellConfig>(reader); }

nlohmann::json PoseCellConfig::to_json() const { return write_knobs(*this); }

void ViewCellConfig::validate(const std::string& where) const { check_knobs(*this, where); }

ViewCellConfig ViewCellConfig::from_json(ConfigReader& reader) { return read_knobs<ViewCellConfig>(reader); }

nlohmann::json ViewCellConfig::to_json() const { return write_knobs(*this); }

void ExperienceConfig::validate(const std::string& where) const {
  check_knobs(*this, where);
  require_config(match_distance >= new_place_distance, where + ".match_distance",
                 "must be >= new_place_distance (" + number_json(new_place_distance) + "), got " + number_json(match_distance));
}

ExperienceConfig ExperienceConfig::from_json(ConfigReader& reader) { return read_knobs<ExperienceConfig>(reader); }

nlohmann::json ExperienceConfig::to_json() const { return write_knobs(*this); }

void PlannerConfig::validate(const std::string& where) const { check_knobs(*this, where); }

PlannerConfig PlannerConfig::from_json(ConfigReader& reader) { return read_knobs<PlannerConfig>(reader); }

nlohmann::json PlannerConfig::to_json() const { return write_knobs(*this); }

namespace {

// The sections of a map's config, each a component above.
template <class Config, class Visit>
void for_each_section(Config& c, Visit&& visit) {
  visit("pose_cells", c.pose_cells);
  visit("view_cells", c.view_cells);
  visit("experiences", c.experiences);
  visit("planner", c.planner);
}

}  // namespace

CognitiveMapConfig CognitiveMapConfig::from_json(ConfigReader& reader) {
  CognitiveMapConfig c;
  for_each_section(c, [&reader](const char* key, auto& component) {
    if (!reader.has(key)) return;
    auto child = reader.child(key);
    component = std::decay_t<decltype(component)>::from_json(child);
  });
  reader.finish();
  return c;
}

CognitiveMapConfig CognitiveMapConfig::from_json(const nlohmann::json& object, const std::string& where) {
  ConfigReader reader(object, where);
  return from_json(reader);
}

nlohmann::json CognitiveMapConfig::to_json() const {
  nlohmann::json out = nlohmann::json::object();
  for_each_section(*this, [&out](const char* key, const auto& component) { out[key] = component.to_json(); });
  return out;
}

}  // namespace haif::cogmap
