// Save format "haif-cognitive-map" version 1: one JSON document (docs/COGNITIVE_MAP.md). Doubles
// are written in their shortest round-trip form, so save -> load -> save is byte-identical. This
// file holds the document's header, config and the façade's own state; the view cells and the
// experience graph save and load their sections themselves.
#include <string>

#include "haif/cogmap/cognitive_map.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "map_json.hpp"

namespace haif::cogmap {
namespace {

constexpr const char* kFormat = "haif-cognitive-map";
constexpr int kVersion = 1;

using nlohmann::json;

void read_header(ConfigReader& root) {
  if (root.required("format").text() != kFormat) root.required("format").fail(std::string("expected \"") + kFormat + "\"");
  const long long version = root.required("version").integer(0, 1 << 30);
  if (version != kVersion)
    root.required("version").fail("version " + std::to_string(version) + " is not supported (this build reads " +
                                  std::to_string(kVersion) + ")");
}

CognitiveMapConfig read_config(ConfigReader& root, const std::string& source) {
  try {
    return CognitiveMapConfig::from_json(root.required("config").value(), source + ": config");
  } catch (const ConfigError& e) {
    throw FormatError(e.what());
  }
}

// The view cell <-> experience relation is stored from both sides; both must agree.
void check_views_match_experiences(const ViewCells& views, const ExperienceMap& map, ConfigReader& root) {
  const ConfigReader cells = root.required("view_cells").required("cells");
  for (int v = 0; v < views.size(); ++v) {
    const ViewCell& cell = views.cell(v);
    if (cell.experiences.empty()) cells.at(static_cast<std::size_t>(v)).fail("a view cell must belong to at least one experience");
    for (int e : cell.experiences) {
      if (!lists(map.experience(e).view_cells, v)) {
        cells.at(static_cast<std::size_t>(v)).fail("lists experience " + std::to_string(e) + ", which does not list it");
      }
    }
  }
  const ConfigReader experiences = root.required("experiences");
  for (int e = 0; e < map.size(); ++e) {
    for (int v : map.experience(e).view_cells) {
      if (!lists(views.cell(v).experiences, e)) {
        experiences.at(static_cast<std::size_t>(e)).fail("lists view cell " + std::to_string(v) + ", which does not list it");
      }
    }
  }
}

}  // namespace

json CognitiveMap::state_json() const {
  return {{"step", step_},
          {"current", current_},
          {"offset", pose_json(offset_)},
          {"odometry", optional_pose_json(odometry_)},
          {"in_place", in_place_},
          {"last_local", optional_pose_json(last_local_)},
          {"exit_door", optional_pose_json(exit_door_)},
          {"lost", lost_},
          {"active_view", active_view_},
          {"pose_cell_peak", pose_cell_json(peak_)}};
}

void CognitiveMap::read_state(ConfigReader state) {
  state.only_keys(
      {"step", "current", "offset", "odometry", "in_place", "last_local", "exit_door", "lost", "active_view", "pose_cell_peak"});
  step_ = state.required("step").integer(0, 1LL << 62);
  current_ = static_cast<int>(state.required("current").integer(-1, map_.size() - 1));
  offset_ = read_pose(state.required("offset"));
  odometry_ = read_optional_pose(state.required("odometry"));
  in_place_ = state.required("in_place").boolean();
  last_local_ = read_optional_pose(state.required("last_local"));
  exit_door_ = read_optional_pose(state.required("exit_door"));
  lost_ = state.required("lost").boolean();
  active_view_ = static_cast<int>(state.required("active_view").integer(-1, view_cells_.size() - 1));
  peak_ = read_pose_cell(state.required("pose_cell_peak"));
  // The activity itself is not saved: a single packet at the saved peak is what a freshly
  // re-localised network holds too.
  pose_cells_.reset(peak_);
}

json CognitiveMap::to_json() const {
  json document = map_.to_json();
  document["format"] = kFormat;
  document["version"] = kVersion;
  document["config"] = config_.to_json();
  document["state"] = state_json();
  document["view_cells"] = view_cells_.to_json();
  return document;
}

std::string CognitiveMap::to_text() const { return to_json().dump(1) + "\n"; }

CognitiveMap CognitiveMap::from_json(const json& document, const std::string& source) {
  ConfigReader root = ConfigReader::for_file(document, source, "map");
  root.only_keys({"format", "version", "config", "state", "view_cells", "experiences", "links"});
  read_header(root);
  CognitiveMap map(read_config(root, source));
  // View cells name experiences by index, so the experiences are counted before either is read.
  const int n_exps = static_cast<int>(root.required("experiences").size());
  map.view_cells_ = ViewCells::from_json(root.required("view_cells"), n_exps, map.config_.view_cells);
  map.map_ = ExperienceMap::from_json(root, map.view_cells_.size(), map.config_.experiences);
  check_views_match_experiences(map.view_cells_, map.map_, root);
  map.read_state(root.required("state"));
  return map;
}

void CognitiveMap::save(const std::string& path) const { write_file_atomic(path, to_text()); }

CognitiveMap CognitiveMap::load(const std::string& path) {
  const std::string text = read_file(path);
  json document;
  try {
    document = json::parse(text);
  } catch (const json::parse_error& e) {
    throw FormatError(path + ": not a cognitive map (JSON error at byte " + std::to_string(e.byte) + "; truncated or corrupt?)");
  } catch (const json::exception& e) {
    throw FormatError(path + ": not a cognitive map (" + std::string(e.what()) + ")");
  }
  return from_json(document, path);
}

}  // namespace haif::cogmap
