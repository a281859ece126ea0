#pragma once
// The pieces of the save format (docs/COGNITIVE_MAP.md) that its sections share: poses and
// pose-cell points as [x, y, theta], an absent pose as null, and id lists whose ids are indices
// into another section. Readers throw the FormatError of the ConfigReader they are given.
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/cogmap/geometry.hpp"
#include "haif/cogmap/pose_cells.hpp"
#include "haif/core/config.hpp"

namespace haif::cogmap {

nlohmann::json pose_json(const Pose2& p);
nlohmann::json pose_cell_json(const PoseCellPoint& p);
nlohmann::json optional_pose_json(const std::optional<Pose2>& p);

Pose2 read_pose(const ConfigReader& r);
std::optional<Pose2> read_optional_pose(const ConfigReader& r);
PoseCellPoint read_pose_cell(const ConfigReader& r);
// An index into a section of `count` entries.
int read_id(const ConfigReader& r, int count);
std::vector<int> read_ids(const ConfigReader& r, int count);
// Whether `ids` holds `id`: each relation is saved from both sides, and loading checks both.
bool lists(const std::vector<int>& ids, int id);

}  // namespace haif::cogmap
