#pragma once
// What is left to see on the occupancy map, by the environment's own occlusion on it
// (LocalMap::visible_from: no cell the real view would show is missed, so a pose that promises
// cells always delivers at least one of them). Routes and the end of exploration ask this, never
// the looser line-of-sight bound of map_gain: a target promising cells through leaks in that
// bound would be chased for ever.
#include <cstdint>
#include <vector>

#include "haif/baselines/local_map.hpp"
#include "policies.hpp"

namespace haif::active {

// View cells (bit EgoView::index(i, j)) of unknown content that a view from `pose` would show.
std::uint64_t unknown_in_view(const baselines::LocalMap& map, const env::Pose& pose);
// How many.
int cells_revealed_from(const baselines::LocalMap& map, const env::Pose& pose);
// Some pose reachable over known free cells (or `pose` itself) would show an unknown cell.
bool frontier_left(const baselines::LocalMap& map, const env::Pose& pose);
// Routes over known free cells to the `count` nearest poses that would show unknown cells, each
// target more than 2 cells (Manhattan) from the ones before it, so that they are different choices.
std::vector<Policy> exploration_routes(const baselines::LocalMap& map, const env::Pose& from, int count);

}  // namespace haif::active
