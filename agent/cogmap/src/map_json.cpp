#include "map_json.hpp"

#include <algorithm>

namespace haif::cogmap {

using nlohmann::json;

json pose_json(const Pose2& p) { return json::array({p.x, p.y, p.theta}); }
json pose_cell_json(const PoseCellPoint& p) { return json::array({p.x, p.y, p.th}); }
json optional_pose_json(const std::optional<Pose2>& p) { return p ? pose_json(*p) : json(nullptr); }

Pose2 read_pose(const ConfigReader& r) {
  if (r.size() != 3) r.fail("expected [x, y, theta]");
  return {r.at(0).number(), r.at(1).number(), r.at(2).number()};
}

std::optional<Pose2> read_optional_pose(const ConfigReader& r) {
  if (r.is_null()) return std::nullopt;
  return read_pose(r);
}

PoseCellPoint read_pose_cell(const ConfigReader& r) {
  if (r.size() != 3) r.fail("expected [x, y, theta] in cells");
  return {r.at(0).number(), r.at(1).number(), r.at(2).number()};
}

int read_id(const ConfigReader& r, int count) { return static_cast<int>(r.integer(0, count - 1)); }

std::vector<int> read_ids(const ConfigReader& r, int count) {
  std::vector<int> out;
  for (std::size_t i = 0; i < r.size(); ++i) out.push_back(read_id(r.at(i), count));
  return out;
}

bool lists(const std::vector<int>& ids, int id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); }

}  // namespace haif::cogmap
