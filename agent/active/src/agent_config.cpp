#include "haif/active/agent_config.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <type_traits>
#include <utility>

#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/hash.hpp"

namespace haif::active {
namespace {

// What a knob may hold. Integers and reals are checked against a range (each end open or
// closed), strings against a list; lists of strings or integers check every element.
struct Rule {
  double lo = -1e300, hi = 1e300;
  bool open_lo = false, open_hi = false;
  std::vector<std::string> choices;
  std::size_t size = 0;  // a list of exactly this many elements (0: any)
  std::string text;      // the expectation, as an error states it
  bool omitted_at_default = false;  // to_json leaves it out at its default (below)
};

Rule closed(double lo, double hi, std::string text) { return Rule{lo, hi, false, false, {}, 0, std::move(text)}; }
Rule open(double lo, double hi, std::string text) { return Rule{lo, hi, true, true, {}, 0, std::move(text)}; }
Rule at_least(double lo, std::string text = "") { return Rule{lo, 1e300, false, false, {}, 0, text.empty() ? "expected >= " + std::to_string(static_cast<int>(lo)) : std::move(text)}; }
Rule above(double lo, std::string text) { return Rule{lo, 1e300, true, false, {}, 0, std::move(text)}; }
Rule one_of(std::vector<std::string> choices) {
  std::string text = "expected ";
  for (std::size_t k = 0; k < choices.size(); ++k) text += (k ? (k + 1 == choices.size() ? " or " : ", ") : "") + ("\"" + choices[k] + "\"");
  return Rule{-1e300, 1e300, false, false, std::move(choices), 0, std::move(text)};
}
Rule anything() { return Rule{}; }
Rule omitted_at_default(Rule rule) {
  rule.omitted_at_default = true;
  return rule;
}
Rule colour() { return Rule{0, 255, false, false, {}, 3, "expected 3 values (RGB) in 0..255"}; }

const std::string kWeight = "a weight must be >= 0";

// Each mode's names in JSON, the first its default's place in the docs' order.
template <class E>
using NameTable = std::vector<std::pair<E, const char*>>;
const NameTable<PlaceBoundary>& names(PlaceBoundary) {
  static const NameTable<PlaceBoundary> t{{PlaceBoundary::RoomFloor, "room_floor"},
                                          {PlaceBoundary::PredictedRoom, "predicted_room"},
                                          {PlaceBoundary::Prediction, "prediction"},
                                          {PlaceBoundary::None, "none"}};
  return t;
}
const NameTable<CellReader>& names(CellReader) {
  static const NameTable<CellReader> t{{CellReader::Tiles, "tiles"}, {CellReader::Learned, "learned"}};
  return t;
}
const NameTable<GoalRoute>& names(GoalRoute) {
  static const NameTable<GoalRoute> t{{GoalRoute::Floor, "floor"}, {GoalRoute::Places, "places"}};
  return t;
}
const NameTable<AlloGain>& names(AlloGain) {
  static const NameTable<AlloGain> t{{AlloGain::Kl, "kl"}, {AlloGain::Precision, "precision"}};
  return t;
}
const NameTable<RelocationMethod>& names(RelocationMethod) {
  static const NameTable<RelocationMethod> t{{RelocationMethod::Map, "map"}, {RelocationMethod::PlaceModel, "place_model"}};
  return t;
}
const NameTable<Fallback>& names(Fallback) {
  static const NameTable<Fallback> t{
      {Fallback::GrowLookahead, "grow_lookahead"}, {Fallback::LeastRecentPlace, "least_recent_place"}, {Fallback::EgoPush, "ego_push"}};
  return t;
}

template <class E>
Rule named() {
  std::vector<std::string> choices;
  for (const auto& [value, name] : names(E{})) choices.emplace_back(name);
  return one_of(std::move(choices));
}

template <class E>
std::string name_of(E value) {
  for (const auto& [e, name] : names(value)) {
    if (e == value) return name;
  }
  return "?";
}

// The field table: every knob once, with its key and rule. `visit(key, member, rule)` is called
// for each, in this order; a key "section.name" lives in the JSON object "section".
template <class Config, class Visit>
void for_each_knob(Config& c, Visit&& visit) {
  visit("preset", c.preset, one_of({"haif", "authors", "paper", "learned"}));
  visit("control_reads_tiles", c.control_reads_tiles, anything());
  visit("cell_reader", c.cell_reader, omitted_at_default(named<CellReader>()));
  visit("learned_cell_confidence", c.learned_cell_confidence, omitted_at_default(open(0, 1, "expected a probability in (0, 1)")));
  visit("track_pose", c.track_pose, omitted_at_default(anything()));
  visit("lookahead", c.lookahead, closed(1, 10, "expected 1..10"));
  visit("max_lookahead", c.max_lookahead, closed(1, 12, "expected lookahead..12"));
  visit("backward_quadrants", c.backward_quadrants, anything());
  visit("collision_check", c.collision_check, anything());
  visit("collision_threshold", c.collision_threshold, open(0, 1, "expected a probability in (0, 1)"));
  visit("ego_samples", c.ego_samples, closed(1, 32, "expected 1..32"));
  visit("commit_steps", c.commit_steps, closed(1, 32, "expected 1..32"));
  visit("commit_routes", c.commit_routes, anything());
  visit("w_map_gain", c.w_map_gain, at_least(0, kWeight));
  visit("w_allo_model_gain", c.w_allo_model_gain, at_least(0, kWeight));
  visit("allo_gain", c.allo_gain, named<AlloGain>());
  visit("w_ego_gain", c.w_ego_gain, at_least(0, kWeight));
  visit("w_allo_preference", c.w_allo_preference, at_least(0, kWeight));
  visit("w_ego_preference", c.w_ego_preference, at_least(0, kWeight));
  visit("gamma", c.gamma, above(0, "expected > 0"));
  visit("sample_policy", c.sample_policy, anything());
  visit("routes_below_gain", c.routes_below_gain, at_least(0, "expected >= 0"));
  visit("plateau_after_turns", c.plateau_after_turns, closed(0, 100, "expected 0..100"));
  visit("route_candidates", c.route_candidates, closed(1, 32, "expected 1..32"));
  visit("goal_route", c.goal_route, named<GoalRoute>());
  visit("place_boundary", c.place_boundary, named<PlaceBoundary>());
  visit("boundary_error", c.boundary_error, open(0, 1, "expected a mean squared error in (0, 1)"));
  visit("recognition_error", c.recognition_error, open(0, 1, "expected a mean squared error in (0, 1)"));
  visit("remembered_places", c.remembered_places, anything());
  visit("min_place_views", c.min_place_views, at_least(1));
  visit("door_boundary", c.door_boundary, anything());
  visit("max_places", c.max_places, closed(2, 4096, "expected 2..4096"));
  visit("relocation.method", c.relocation.method, named<RelocationMethod>());
  visit("relocation.lookahead", c.relocation.lookahead, closed(1, 12, "expected 1..12"));
  visit("relocation.margin", c.relocation.margin, at_least(0, "expected >= 0"));
  visit("relocation.max_candidates", c.relocation.max_candidates, closed(1, 512, "expected 1..512"));
  visit("relocation.map_evidence", c.relocation.map_evidence, at_least(0, "expected >= 0"));
  visit("relocation.new_place_disagreement", c.relocation.new_place_disagreement, closed(0, 1, "expected a share in [0, 1]"));
  visit("relocation.floor_colour", c.relocation.floor_colour, anything());
  visit("relocation.recheck", c.relocation.recheck, closed(0, 1, "expected 0..1"));
  visit("relocation.recheck_min_cells", c.relocation.recheck_min_cells, closed(1, 48, "expected 1..48"));
  visit("relocation.max_rechecks", c.relocation.max_rechecks, closed(0, 16, "expected 0..16"));
  visit("relocation.poses_per_place", c.relocation.poses_per_place, closed(1, 64, "expected 1..64"));
  visit("relocation.temperature", c.relocation.temperature, above(0, "expected > 0"));
  visit("relocation.confidence", c.relocation.confidence, open(0.5, 1, "expected (0.5, 1)"));
  visit("relocation.max_steps", c.relocation.max_steps, at_least(1));
  visit("predicted.visit_reach", c.predicted.visit_reach, closed(0, 3, "expected 0..3"));
  visit("predicted.view_reach", c.predicted.view_reach, anything());
  visit("predicted.room_extent", c.predicted.room_extent, closed(2, 12, "expected 2..12"));
  visit("predicted.room_floor_threshold", c.predicted.room_floor_threshold, open(0, 1, "expected a probability in (0, 1)"));
  Rule fallbacks = named<Fallback>();
  fallbacks.text = "unknown fallback (known: grow_lookahead, least_recent_place, ego_push)";
  visit("fallbacks", c.fallbacks, fallbacks);
  visit("goal_colour_min", c.goal_colour_min, colour());
  visit("goal_colour_max", c.goal_colour_max, colour());
}

// Keys of earlier versions, with what replaced them: an old config fails with the new name.
const std::map<std::string, std::string> kRenamed = {
    {"w_allo_gain", "w_map_gain"},
    {"stuck_gain", "routes_below_gain"},
    {"map_relocation", "relocation.method (\"map\" or \"place_model\")"},
    {"relocation_lookahead", "relocation.lookahead"},
    {"relocation_margin", "relocation.margin"},
    {"relocation_hypotheses", "relocation.max_candidates"},
    {"relocation_recheck", "relocation.recheck"},
    {"map_evidence", "relocation.map_evidence"},
    {"map_colour", "relocation.floor_colour"},
    {"new_place_disagreement", "relocation.new_place_disagreement"},
    {"doubt_poses_per_place", "relocation.poses_per_place"},
    {"doubt_temperature", "relocation.temperature"},
    {"doubt_confidence", "relocation.confidence"},
    {"max_doubt_steps", "relocation.max_steps"},
    {"visit_reach", "predicted.visit_reach"},
    {"room_extent", "predicted.room_extent"},
    {"room_floor_threshold", "predicted.room_floor_threshold"},
};

std::pair<std::string, std::string> split_key(const std::string& key) {
  const auto dot = key.find('.');
  return dot == std::string::npos ? std::make_pair(std::string(), key) : std::make_pair(key.substr(0, dot), key.substr(dot + 1));
}

std::string number_text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

[[noreturn]] void reject(const std::string& key, const std::string& message) { throw ConfigError("agent." + key + ": " + message); }

void check(const std::string& key, double value, const Rule& r) {
  const bool low = r.open_lo ? value <= r.lo : value < r.lo;
  const bool high = r.open_hi ? value >= r.hi : value > r.hi;
  if (low || high) reject(key, r.text + ", got " + number_text(value));
}
void check(const std::string& key, int value, const Rule& r) { check(key, static_cast<double>(value), r); }
void check(const std::string&, bool, const Rule&) {}
void check(const std::string& key, const std::string& value, const Rule& r) {
  if (!r.choices.empty() && std::find(r.choices.begin(), r.choices.end(), value) == r.choices.end()) reject(key, r.text + ", got \"" + value + "\"");
}
void check(const std::string& key, const std::vector<int>& values, const Rule& r) {
  if (r.size != 0 && values.size() != r.size) reject(key, r.text);
  for (int v : values) check(key, v, r);
}
// A mode holds one of its names by construction: reading checked it.
template <class E, class = std::enable_if_t<std::is_enum_v<E>>>
void check(const std::string&, E, const Rule&) {}
template <class E, class = std::enable_if_t<std::is_enum_v<E>>>
void check(const std::string&, const std::vector<E>&, const Rule&) {}

// A knob as JSON: a mode by its name.
template <class T>
nlohmann::json json_of(const T& value) {
  if constexpr (std::is_enum_v<T>) {
    return name_of(value);
  } else {
    return value;
  }
}
template <class E>
nlohmann::json json_of(const std::vector<E>& values) {
  if constexpr (std::is_enum_v<E>) {
    nlohmann::json out = nlohmann::json::array();
    for (const E v : values) out.push_back(name_of(v));
    return out;
  } else {
    return values;
  }
}

template <class E>
E parse_name(const std::string& key, const std::string& text, const Rule& r) {
  for (const auto& [value, name] : names(E{})) {
    if (text == name) return value;
  }
  reject(key, r.text + ", got \"" + text + "\"");
}

// Reads `name` of `reader` into a knob, when the object names it; a mode from one of its names.
template <class T>
void read_knob(ConfigReader& reader, const std::string& key, const std::string& name, T& value, const Rule& r) {
  if constexpr (std::is_enum_v<T>) {
    if (!reader.has(name.c_str())) return;
    std::string text;
    reader.read(name.c_str(), text);
    value = parse_name<T>(key, text, r);
  } else {
    reader.read(name.c_str(), value);
  }
}
template <class E>
void read_knob(ConfigReader& reader, const std::string& key, const std::string& name, std::vector<E>& values, const Rule& r) {
  if constexpr (std::is_enum_v<E>) {
    if (!reader.has(name.c_str())) return;
    std::vector<std::string> texts;
    reader.read(name.c_str(), texts);
    values.clear();
    for (const std::string& text : texts) values.push_back(parse_name<E>(key, text, r));
  } else {
    reader.read(name.c_str(), values);
  }
}

}  // namespace

namespace {

// Without decoded tiles there is no occupancy map, no floor colour and no exact occlusion: every
// knob that reads them must be off, or the control path would quietly run on nothing.
void check_model_only_control(const AgentConfig& c) {
  const auto needs_tiles = [](const char* key, const std::string& why) {
    reject(key, why + ": it reads decoded tiles, and control_reads_tiles is false");
  };
  if (c.w_map_gain > 0.0 && !c.predicted.view_reach) needs_tiles("w_map_gain", "expected 0 (or predicted.view_reach true: the gain over the predicted floor)");
  if (c.place_boundary == PlaceBoundary::RoomFloor) needs_tiles("place_boundary", "expected \"predicted_room\", \"prediction\" or \"none\"");
  if (c.door_boundary) needs_tiles("door_boundary", "expected false");
  if (c.relocation.method != RelocationMethod::PlaceModel) needs_tiles("relocation.method", "expected \"place_model\"");
  if (c.relocation.map_evidence > 0.0) needs_tiles("relocation.map_evidence", "expected 0");
  if (c.relocation.floor_colour) needs_tiles("relocation.floor_colour", "expected false");
  if (c.relocation.recheck > 0.0) needs_tiles("relocation.recheck", "expected 0");
}

// A knob of the predicted world's section changes nothing under decoded tiles: setting it there is
// a mistake worth naming.
void check_predicted_world_untouched(const AgentConfig& c) {
  const PredictedWorldConfig defaults;
  const auto unread = [](const char* key) { reject(key, "read only by the world the egocentric model predicts (control_reads_tiles false)"); };
  if (c.predicted.visit_reach != defaults.visit_reach) unread("predicted.visit_reach");
  if (c.predicted.view_reach != defaults.view_reach) unread("predicted.view_reach");
  if (c.predicted.room_extent != defaults.room_extent) unread("predicted.room_extent");
  if (c.predicted.room_floor_threshold != defaults.room_floor_threshold) unread("predicted.room_floor_threshold");
}

}  // namespace

void AgentConfig::validate() const {
  for_each_knob(*this, [](const char* key, const auto& value, const Rule& rule) { check(key, value, rule); });
  if (max_lookahead < lookahead) reject("max_lookahead", "expected lookahead..12, got " + std::to_string(max_lookahead));
  for (std::size_t k = 0; k < 3; ++k) {
    if (goal_colour_min[k] > goal_colour_max[k]) reject("goal_colour_min", "each value must be <= goal_colour_max's");
  }
  if (!control_reads_tiles) check_model_only_control(*this);
  if (!control_reads_tiles && cell_reader != CellReader::Tiles) {
    reject("cell_reader", "reads the cells of the world of decoded tiles, and control_reads_tiles is false");
  }
  if (cell_reader != CellReader::Learned && learned_cell_confidence != AgentConfig{}.learned_cell_confidence) {
    reject("learned_cell_confidence", "read only by cell_reader \"learned\"");
  }
  // The predicted floor is only drawn while the control path imagines without tiles.
  if (control_reads_tiles && place_boundary == PlaceBoundary::PredictedRoom) {
    reject("place_boundary", "\"predicted_room\" reads the floor the egocentric model predicts, which only control_reads_tiles false draws");
  }
  if (control_reads_tiles && goal_route == GoalRoute::Places) {
    reject("goal_route", "\"places\" routes over the floor the egocentric model predicts, which only control_reads_tiles false draws");
  }
  if (control_reads_tiles) check_predicted_world_untouched(*this);
}

nlohmann::json AgentConfig::to_json() const {
  nlohmann::json out = nlohmann::json::object();
  static const nlohmann::json defaults = [] {
    nlohmann::json d = nlohmann::json::object();
    AgentConfig c;
    for_each_knob(c, [&d](const char* key, const auto& value, const Rule&) { d[key] = json_of(value); });
    return d;
  }();
  for_each_knob(*this, [&out](const char* key, const auto& value, const Rule& rule) {
    const nlohmann::json written = json_of(value);
    // A knob added after results were recorded stays out of the record at its default, so that
    // the episode keys of every config without it (which hash this record) stay as they were.
    if (rule.omitted_at_default && written == defaults[key]) return;
    const auto [section, name] = split_key(key);
    (section.empty() ? out : out[section])[name] = written;
  });
  return out;
}

std::vector<std::string> AgentConfig::keys() {
  std::vector<std::string> out;
  AgentConfig c;
  for_each_knob(c, [&out](const char* key, const auto&, const Rule&) { out.emplace_back(key); });
  return out;
}

namespace {

// The presets, one column each: every knob a preset sets apart from the defaults (the haif
// preset, agent_config.hpp), as JSON text; a blank cell keeps the default. So a preset is the
// defaults with its column, nothing inherited from another preset.
//   authors: the original code's behaviour (REFERENCE.md §6.3): W1 = the place model's gain
//            only, lookahead 5, gamma 100 (its curiosity temperature), boundaries by prediction
//            error at 0.05, the first action only, hypotheses weighed by the place model alone.
//   paper:   the paper's agent on the learned models alone: the authors' planning with the
//            paper's W2 and W3 (haif's weights), no decoded tile anywhere in control; W1 the
//            cells the views would show that none has, over the floor the egocentric model
//            predicts (predicted.view_reach), beside a tenth of the place model's precision gain
//            (validation 90000..90009, 3x3 + 4x4: 1.88x the oracle against 2.40x with the place
//            model's gain alone; docs/AGENT.md); routes over
//            the predicted floor on a gain plateau (below 0.25 cells an action, or after 6
//            decisions on one cell) followed
//            to their end (replanned each step, the nearest targets swapped places and the agent
//            turned in place), one place per room of that floor, a room cell by the mean of its
//            last 4 probes below 0.3 (a door's side wall the model calls floor, 1 probe in 15 at
//            validation doors, rarely stays floor over 4), a remembered goal by the places
//            (docs/AGENT.md, "The paper preset").
//   learned: the haif agent with every perception learned (docs/VIEW_READER.md): the view reader
//            (weights/view.pt, trained on exact and perturbed views) names each view's cells for
//            the occupancy map, no tile is decoded; its planning is haif's with the authors'
//            lookahead of 5 (validation 90000..90019: median steps over the oracle 1.29 -> 1.19
//            on 3x4, 1.40 -> 1.29 in rooms of 7 tiles; 6 was worse, 1.24 and 1.43).
struct PresetCells {
  const char* key;
  const char* authors;
  const char* paper;
  const char* learned = "";
};
const PresetCells kPresetTable[] = {
    {"control_reads_tiles", "", "false"},
    {"cell_reader", "", "", "\"learned\""},
    {"lookahead", "5", "5", "5"},
    {"max_lookahead", "8", "8", "8"},
    {"commit_steps", "1", "1"},
    {"commit_routes", "", "true"},
    {"w_map_gain", "0", "1"},
    {"w_allo_model_gain", "1", "0.1"},
    {"allo_gain", "", "\"precision\""},
    {"w_ego_gain", "0", ""},
    {"w_allo_preference", "0", ""},
    {"gamma", "100", "100"},
    {"routes_below_gain", "0", "0.25"},
    {"plateau_after_turns", "", "6"},
    {"goal_route", "", "\"places\""},
    {"place_boundary", "\"prediction\"", "\"predicted_room\""},
    {"boundary_error", "0.05", "0.05"},
    {"relocation.method", "\"place_model\"", "\"place_model\""},
    {"relocation.map_evidence", "0", "0"},
    {"relocation.floor_colour", "false", "false"},
    {"relocation.recheck", "0", "0"},
    {"relocation.poses_per_place", "3", "3"},
    {"predicted.view_reach", "", "true"},
    {"predicted.room_floor_threshold", "", "0.3"},
};

AgentConfig from_preset_column(const std::string& name, const char* PresetCells::*column) {
  nlohmann::json object = {{"preset", name}};
  for (const PresetCells& row : kPresetTable) {
    const std::string cell = row.*column;
    if (cell.empty()) continue;
    const auto [section, key] = split_key(row.key);
    (section.empty() ? object : object[section])[key] = nlohmann::json::parse(cell);
  }
  return AgentConfig::from_json(object, "preset " + name, AgentConfig{});
}

}  // namespace

AgentConfig AgentConfig::preset_named(const std::string& name) {
  if (name == "haif") return AgentConfig{};
  if (name == "authors") return from_preset_column(name, &PresetCells::authors);
  if (name == "paper") return from_preset_column(name, &PresetCells::paper);
  if (name == "learned") return from_preset_column(name, &PresetCells::learned);
  reject("preset", "expected \"haif\", \"authors\", \"paper\" or \"learned\", got \"" + name + "\"");
}

AgentConfig AgentConfig::from_json(const nlohmann::json& object, const std::string& where, AgentConfig c) {
  if (object.is_object()) {
    for (const auto& [old_key, new_key] : kRenamed) {
      if (object.contains(old_key)) throw ConfigError(where + "." + old_key + ": renamed to " + new_key);
    }
  }
  ConfigReader top(object, where);
  std::map<std::string, ConfigReader> sections;
  for_each_knob(c, [&](const char* key, auto& value, const Rule& rule) {
    const auto [section, name] = split_key(key);
    if (section.empty()) return read_knob(top, key, name, value, rule);
    auto it = sections.find(section);
    if (it == sections.end()) it = sections.emplace(section, top.child(section.c_str())).first;
    read_knob(it->second, key, name, value, rule);
  });
  for (const auto& [section, reader] : sections) reader.finish();
  top.finish();
  c.validate();
  return c;
}

AgentConfig load_agent_config(const std::string& path, const std::vector<std::string>& overrides) {
  nlohmann::json merged = nlohmann::json::object();
  std::string where = "agent";
  if (!path.empty()) {
    const nlohmann::json file = load_json_file(path);
    if (!file.is_object()) throw ConfigError(path + ": expected a JSON object");
    merged = file.contains("agent") ? file.at("agent") : file;
    if (file.contains("agent") && file.size() != 1) throw ConfigError(path + ": only an \"agent\" section is expected beside it");
    where = path + ": agent";
    if (!merged.is_object()) throw ConfigError(where + ": expected a JSON object");
  }
  for (const auto& item : overrides) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) throw UsageError("--set: expected key=value, got '" + item + "'");
    const std::string key = item.substr(0, eq), text = item.substr(eq + 1);
    nlohmann::json value = nlohmann::json::parse(text, nullptr, false);
    if (value.is_discarded()) value = text;
    const auto [section, name] = split_key(key);
    if (section.empty()) {
      merged[key] = value;
    } else {
      if (name.empty() || name.find('.') != std::string::npos) throw UsageError("--set: expected key=value or section.key=value, got '" + item + "'");
      if (merged.contains(section) && !merged[section].is_object()) throw ConfigError(where + "." + section + ": expected a JSON object");
      merged[section][name] = value;
    }
  }
  const std::string preset = merged.contains("preset") && merged["preset"].is_string() ? merged["preset"].get<std::string>() : "haif";
  return AgentConfig::from_json(merged, where, AgentConfig::preset_named(preset));
}

std::string config_fingerprint(const nlohmann::json& options) { return sha256_hex(options.dump()).substr(0, 10); }

}  // namespace haif::active
