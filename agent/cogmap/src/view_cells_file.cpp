// The view cells' section of the save format (docs/COGNITIVE_MAP.md), next to the state it saves.
#include <string>

#include "haif/cogmap/view_cells.hpp"
#include "map_json.hpp"

namespace haif::cogmap {

nlohmann::json ViewCells::to_json() const {
  nlohmann::json cells = nlohmann::json::array();
  for (int id = 0; id < size(); ++id) {
    const ViewCell& c = cell(id);
    nlohmann::json t = nlohmann::json::array();
    for (float v : template_of(id)) t.push_back(static_cast<double>(v));
    cells.push_back({{"decay", c.decay}, {"pose_cell", pose_cell_json(c.pose_cell)}, {"experiences", c.experiences}, {"template", t}});
  }
  return {{"dimension", dimension_}, {"cells", cells}};
}

ViewCells ViewCells::from_json(ConfigReader section, int experiences, const ViewCellConfig& config) {
  section.only_keys({"dimension", "cells"});
  const ConfigReader cells = section.required("cells");
  const int n_cells = static_cast<int>(cells.size());
  ViewCells out(config);
  out.dimension_ = static_cast<int>(section.required("dimension").integer(n_cells > 0 ? 1 : 0, 1 << 20));
  for (std::size_t i = 0; i < cells.size(); ++i) {
    ConfigReader c = cells.at(i);
    c.only_keys({"decay", "pose_cell", "experiences", "template"});
    ViewCell v;
    v.id = static_cast<int>(i);
    v.decay = c.required("decay").number();
    v.pose_cell = read_pose_cell(c.required("pose_cell"));
    v.experiences = read_ids(c.required("experiences"), experiences);
    const ConfigReader t = c.required("template");
    if (static_cast<int>(t.size()) != out.dimension_)
      t.fail("expected " + std::to_string(out.dimension_) + " values, got " + std::to_string(t.size()));
    for (std::size_t k = 0; k < t.size(); ++k) out.templates_.push_back(static_cast<float>(t.at(k).number()));
    out.cells_.push_back(std::move(v));
    out.norms_.push_back(0.0f);
    out.update_norm(static_cast<int>(i));
  }
  return out;
}

}  // namespace haif::cogmap
