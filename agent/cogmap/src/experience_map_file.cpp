// The experience graph's sections of the save format (docs/COGNITIVE_MAP.md), next to the state
// they save.
#include <string>

#include "haif/cogmap/experience_map.hpp"
#include "map_json.hpp"

namespace haif::cogmap {
namespace {

using nlohmann::json;

json experience_json(const Experience& e) {
  json doors = json::array();
  for (const Pose2& d : e.doors) doors.push_back(pose_json(d));
  return {{"pose", pose_json(e.pose)},
          {"pose_cell", pose_cell_json(e.pose_cell)},
          {"view_cells", e.view_cells},
          {"doors", doors},
          {"links", e.links},
          {"observations", e.observations},
          {"last_visit", e.last_visit},
          {"visits", e.visits}};
}

json link_json(const Link& l) {
  json out = {{"a", l.a},
              {"b", l.b},
              {"delta", pose_json(l.delta)},
              {"traversals", l.traversals},
              {"confidence", l.confidence},
              {"door_a", optional_pose_json(l.door_a)},
              {"door_b", optional_pose_json(l.door_b)}};
  if (l.closed) out["closed"] = true;  // absent in maps saved before closing existed
  return out;
}

Experience read_experience(ConfigReader f, int id, int n_views, int n_links) {
  f.only_keys({"pose", "pose_cell", "view_cells", "doors", "links", "observations", "last_visit", "visits"});
  Experience e;
  e.id = id;
  e.pose = read_pose(f.required("pose"));
  e.pose_cell = read_pose_cell(f.required("pose_cell"));
  e.view_cells = read_ids(f.required("view_cells"), n_views);
  const ConfigReader doors = f.required("doors");
  for (std::size_t k = 0; k < doors.size(); ++k) e.doors.push_back(read_pose(doors.at(k)));
  e.links = read_ids(f.required("links"), n_links);
  const ConfigReader tags = f.required("observations");
  for (std::size_t k = 0; k < tags.size(); ++k) e.observations.push_back(tags.at(k).text());
  e.last_visit = f.required("last_visit").integer(0, 1LL << 62);
  e.visits = static_cast<int>(f.required("visits").integer(0, 1 << 30));
  return e;
}

Link read_link(ConfigReader f, int id, int n_exps) {
  f.only_keys({"a", "b", "delta", "traversals", "confidence", "door_a", "door_b", "closed"});
  Link l;
  l.id = id;
  l.a = read_id(f.required("a"), n_exps);
  l.b = read_id(f.required("b"), n_exps);
  if (l.a == l.b) f.fail("a link joins two different places");
  l.delta = read_pose(f.required("delta"));
  l.traversals = static_cast<int>(f.required("traversals").integer(0, 1 << 30));
  l.confidence = f.required("confidence").number();
  if (l.confidence < 0.0 || l.confidence > 1.0) f.required("confidence").fail("must be in [0, 1]");
  l.door_a = read_optional_pose(f.required("door_a"));
  l.door_b = read_optional_pose(f.required("door_b"));
  if (f.has("closed")) l.closed = f.required("closed").boolean();
  return l;
}

}  // namespace

json ExperienceMap::to_json() const {
  json experiences = json::array();
  for (const Experience& e : experiences_) experiences.push_back(experience_json(e));
  json links = json::array();
  for (const Link& l : links_) links.push_back(link_json(l));
  return {{"experiences", experiences}, {"links", links}};
}

ExperienceMap ExperienceMap::from_json(ConfigReader& document, int view_cells, const ExperienceConfig& config) {
  const ConfigReader experiences = document.required("experiences");
  const ConfigReader links = document.required("links");
  const int n_exps = static_cast<int>(experiences.size());
  const int n_links = static_cast<int>(links.size());
  ExperienceMap out(config);
  for (std::size_t i = 0; i < experiences.size(); ++i) {
    out.experiences_.push_back(read_experience(experiences.at(i), static_cast<int>(i), view_cells, n_links));
  }
  for (std::size_t i = 0; i < links.size(); ++i) {
    const Link l = read_link(links.at(i), static_cast<int>(i), n_exps);
    // Both ends must list the link, or queries and relaxation would disagree.
    for (int end : {l.a, l.b}) {
      if (!lists(out.experience(end).links, l.id)) {
        links.at(i).fail("experience " + std::to_string(end) + " does not list link " + std::to_string(l.id));
      }
    }
    out.links_.push_back(l);
  }
  for (const Experience& e : out.experiences_) {
    for (int l : e.links) {
      if (out.link(l).a != e.id && out.link(l).b != e.id) {
        experiences.at(static_cast<std::size_t>(e.id)).fail("lists link " + std::to_string(l) + ", which does not touch it");
      }
    }
  }
  return out;
}

}  // namespace haif::cogmap
