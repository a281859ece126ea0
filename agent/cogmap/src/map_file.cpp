// Save format "haif-cognitive-map" version 1: one JSON document (docs/COGNITIVE_MAP.md). Doubles
// are written in their shortest round-trip form, so save -> load -> save is byte-identical.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "haif/cogmap/cognitive_map.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"

namespace haif::cogmap {
namespace {

constexpr const char* kFormat = "haif-cognitive-map";
constexpr int kVersion = 1;

using nlohmann::json;

json pose_json(const Pose2& p) { return json::array({p.x, p.y, p.theta}); }
json pc_json(const PoseCellPoint& p) { return json::array({p.x, p.y, p.th}); }
json optional_pose_json(const std::optional<Pose2>& p) { return p ? pose_json(*p) : json(nullptr); }

// Strict, path-aware reads: every failure is a FormatError naming the file and the field.
class Field {
 public:
  Field(const json& value, std::string source, std::string path)
      : value_(value), source_(std::move(source)), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& message) const { throw FormatError(source_ + ": " + path_ + ": " + message); }

  Field key(const char* name) const {
    if (!value_.is_object()) fail("expected an object");
    const auto it = value_.find(name);
    if (it == value_.end()) fail(std::string("missing key \"") + name + "\"");
    return Field(*it, source_, path_ + "." + name);
  }
  Field at(std::size_t i) const { return Field(value_[i], source_, path_ + "[" + std::to_string(i) + "]"); }
  void only_keys(std::initializer_list<const char*> names) const {
    if (!value_.is_object()) fail("expected an object");
    const std::set<std::string> allowed(names.begin(), names.end());
    for (auto it = value_.begin(); it != value_.end(); ++it) {
      if (allowed.count(it.key()) == 0) fail("unknown key \"" + it.key() + "\"");
    }
  }
  std::size_t size() const {
    if (!value_.is_array()) fail("expected an array");
    return value_.size();
  }
  bool is_null() const { return value_.is_null(); }
  double number() const {
    if (!value_.is_number()) fail("expected a number");
    const double v = value_.get<double>();
    if (!std::isfinite(v)) fail("not a finite number");
    return v;
  }
  long long integer(long long lo, long long hi) const {
    if (!value_.is_number_integer()) fail("expected an integer");
    const long long v = value_.get<long long>();
    if (v < lo || v > hi) fail("must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + std::to_string(v));
    return v;
  }
  int id(int count) const { return static_cast<int>(integer(0, count - 1)); }
  bool boolean() const {
    if (!value_.is_boolean()) fail("expected true or false");
    return value_.get<bool>();
  }
  std::string text() const {
    if (!value_.is_string()) fail("expected a string");
    return value_.get<std::string>();
  }
  Pose2 pose() const {
    if (size() != 3) fail("expected [x, y, theta]");
    return {at(0).number(), at(1).number(), at(2).number()};
  }
  std::optional<Pose2> optional_pose() const {
    if (is_null()) return std::nullopt;
    return pose();
  }
  PoseCellPoint pose_cell() const {
    if (size() != 3) fail("expected [x, y, theta] in cells");
    return {at(0).number(), at(1).number(), at(2).number()};
  }
  std::vector<int> ids(int count) const {
    std::vector<int> out;
    for (std::size_t i = 0; i < size(); ++i) out.push_back(at(i).id(count));
    return out;
  }
  const json& raw() const { return value_; }
  const std::string& path() const { return path_; }

 private:
  const json& value_;
  std::string source_;
  std::string path_;
};

}  // namespace

json CognitiveMap::to_json() const {
  json views = json::array();
  for (int id = 0; id < view_cells_.size(); ++id) {
    const ViewCell& c = view_cells_.cell(id);
    json t = json::array();
    for (float v : view_cells_.template_of(id)) t.push_back(static_cast<double>(v));
    views.push_back({{"decay", c.decay}, {"pose_cell", pc_json(c.pose_cell)}, {"experiences", c.experiences}, {"template", t}});
  }
  json experiences = json::array();
  for (const Experience& e : map_.experiences()) {
    json doors = json::array();
    for (const Pose2& d : e.doors) doors.push_back(pose_json(d));
    experiences.push_back({{"pose", pose_json(e.pose)},
                           {"pose_cell", pc_json(e.pose_cell)},
                           {"view_cells", e.view_cells},
                           {"doors", doors},
                           {"links", e.links},
                           {"observations", e.observations},
                           {"last_visit", e.last_visit},
                           {"visits", e.visits}});
  }
  json links = json::array();
  for (const Link& l : map_.links()) {
    links.push_back({{"a", l.a},
                     {"b", l.b},
                     {"delta", pose_json(l.delta)},
                     {"traversals", l.traversals},
                     {"confidence", l.confidence},
                     {"door_a", optional_pose_json(l.door_a)},
                     {"door_b", optional_pose_json(l.door_b)}});
  }
  json state = {{"step", step_},
                {"current", current_},
                {"offset", pose_json(offset_)},
                {"odometry", optional_pose_json(odometry_)},
                {"in_place", in_place_},
                {"last_local", optional_pose_json(last_local_)},
                {"exit_door", optional_pose_json(exit_door_)},
                {"lost", lost_},
                {"active_view", active_view_},
                {"pose_cell_peak", pc_json(peak_)}};
  return {{"format", kFormat},
          {"version", kVersion},
          {"config", config_.to_json()},
          {"state", state},
          {"view_cells", {{"dimension", view_cells_.dimension()}, {"cells", views}}},
          {"experiences", experiences},
          {"links", links}};
}

std::string CognitiveMap::to_text() const { return to_json().dump(1) + "\n"; }

CognitiveMap CognitiveMap::from_json(const json& document, const std::string& source) {
  const Field root(document, source, "map");
  root.only_keys({"format", "version", "config", "state", "view_cells", "experiences", "links"});
  if (root.key("format").text() != kFormat) root.key("format").fail(std::string("expected \"") + kFormat + "\"");
  const long long version = root.key("version").integer(0, 1 << 30);
  if (version != kVersion)
    root.key("version").fail("version " + std::to_string(version) + " is not supported (this build reads " +
                             std::to_string(kVersion) + ")");

  CognitiveMapConfig config;
  try {
    config = CognitiveMapConfig::from_json(root.key("config").raw(), source + ": config");
  } catch (const ConfigError& e) {
    throw FormatError(e.what());
  }
  CognitiveMap map(config);

  const Field views = root.key("view_cells");
  views.only_keys({"dimension", "cells"});
  const Field cells = views.key("cells");
  const Field experiences = root.key("experiences");
  const Field links = root.key("links");
  const int n_views = static_cast<int>(cells.size());
  const int n_exps = static_cast<int>(experiences.size());
  const int n_links = static_cast<int>(links.size());
  const int dimension = static_cast<int>(views.key("dimension").integer(n_views > 0 ? 1 : 0, 1 << 20));

  std::vector<ViewCell> view_list;
  std::vector<float> templates;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Field c = cells.at(i);
    c.only_keys({"decay", "pose_cell", "experiences", "template"});
    ViewCell v;
    v.id = static_cast<int>(i);
    v.decay = c.key("decay").number();
    v.pose_cell = c.key("pose_cell").pose_cell();
    v.experiences = c.key("experiences").ids(n_exps);
    const Field t = c.key("template");
    if (static_cast<int>(t.size()) != dimension)
      t.fail("expected " + std::to_string(dimension) + " values, got " + std::to_string(t.size()));
    for (std::size_t k = 0; k < t.size(); ++k) templates.push_back(static_cast<float>(t.at(k).number()));
    view_list.push_back(std::move(v));
  }

  std::vector<Experience> exp_list;
  for (std::size_t i = 0; i < experiences.size(); ++i) {
    const Field f = experiences.at(i);
    f.only_keys({"pose", "pose_cell", "view_cells", "doors", "links", "observations", "last_visit", "visits"});
    Experience e;
    e.id = static_cast<int>(i);
    e.pose = f.key("pose").pose();
    e.pose_cell = f.key("pose_cell").pose_cell();
    e.view_cells = f.key("view_cells").ids(n_views);
    const Field doors = f.key("doors");
    for (std::size_t k = 0; k < doors.size(); ++k) e.doors.push_back(doors.at(k).pose());
    e.links = f.key("links").ids(n_links);
    const Field tags = f.key("observations");
    for (std::size_t k = 0; k < tags.size(); ++k) e.observations.push_back(tags.at(k).text());
    e.last_visit = f.key("last_visit").integer(0, 1LL << 62);
    e.visits = static_cast<int>(f.key("visits").integer(0, 1 << 30));
    exp_list.push_back(std::move(e));
  }

  std::vector<Link> link_list;
  for (std::size_t i = 0; i < links.size(); ++i) {
    const Field f = links.at(i);
    f.only_keys({"a", "b", "delta", "traversals", "confidence", "door_a", "door_b"});
    Link l;
    l.id = static_cast<int>(i);
    l.a = f.key("a").id(n_exps);
    l.b = f.key("b").id(n_exps);
    if (l.a == l.b) f.fail("a link joins two different places");
    l.delta = f.key("delta").pose();
    l.traversals = static_cast<int>(f.key("traversals").integer(0, 1 << 30));
    l.confidence = f.key("confidence").number();
    if (l.confidence < 0.0 || l.confidence > 1.0) f.key("confidence").fail("must be in [0, 1]");
    l.door_a = f.key("door_a").optional_pose();
    l.door_b = f.key("door_b").optional_pose();
    // Both ends must list the link, or queries and relaxation would disagree.
    for (int end : {l.a, l.b}) {
      const auto& listed = exp_list[static_cast<std::size_t>(end)].links;
      if (std::find(listed.begin(), listed.end(), l.id) == listed.end()) {
        f.fail("experience " + std::to_string(end) + " does not list link " + std::to_string(l.id));
      }
    }
    link_list.push_back(l);
  }
  for (const Experience& e : exp_list) {
    for (int l : e.links) {
      if (link_list[static_cast<std::size_t>(l)].a != e.id && link_list[static_cast<std::size_t>(l)].b != e.id) {
        experiences.at(static_cast<std::size_t>(e.id)).fail("lists link " + std::to_string(l) + ", which does not touch it");
      }
    }
  }

  // The view cell <-> experience relation is stored from both sides; both must agree.
  for (const ViewCell& v : view_list) {
    if (v.experiences.empty())
      cells.at(static_cast<std::size_t>(v.id)).fail("a view cell must belong to at least one experience");
    for (int e : v.experiences) {
      const auto& back = exp_list[static_cast<std::size_t>(e)].view_cells;
      if (std::find(back.begin(), back.end(), v.id) == back.end()) {
        cells.at(static_cast<std::size_t>(v.id)).fail("lists experience " + std::to_string(e) + ", which does not list it");
      }
    }
  }
  for (const Experience& e : exp_list) {
    for (int v : e.view_cells) {
      const auto& back = view_list[static_cast<std::size_t>(v)].experiences;
      if (std::find(back.begin(), back.end(), e.id) == back.end()) {
        experiences.at(static_cast<std::size_t>(e.id)).fail("lists view cell " + std::to_string(v) + ", which does not list it");
      }
    }
  }

  const Field state = root.key("state");
  state.only_keys(
      {"step", "current", "offset", "odometry", "in_place", "last_local", "exit_door", "lost", "active_view", "pose_cell_peak"});
  map.step_ = state.key("step").integer(0, 1LL << 62);
  map.current_ = static_cast<int>(state.key("current").integer(-1, n_exps - 1));
  map.offset_ = state.key("offset").pose();
  map.odometry_ = state.key("odometry").optional_pose();
  map.in_place_ = state.key("in_place").boolean();
  map.last_local_ = state.key("last_local").optional_pose();
  map.exit_door_ = state.key("exit_door").optional_pose();
  map.lost_ = state.key("lost").boolean();
  map.active_view_ = static_cast<int>(state.key("active_view").integer(-1, n_views - 1));
  map.peak_ = state.key("pose_cell_peak").pose_cell();
  // The activity itself is not saved: a single packet at the saved peak is what a freshly
  // re-localised network holds too.
  map.pose_cells_.reset(map.peak_);

  map.view_cells_.restore(dimension, std::move(view_list), std::move(templates));
  map.map_.restore(std::move(exp_list), std::move(link_list));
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
