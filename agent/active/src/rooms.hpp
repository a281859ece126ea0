#pragma once
// Where the agent stands, by the decoded floor: rooms are regions of coloured floor, corridors are
// black (REFERENCE.md §1.3), so a region of coloured floor joined without crossing black floor is
// one room, and a room seen through a door stays apart from the room it was seen from.
#include <functional>

#include "haif/baselines/local_map.hpp"
#include "haif/env/types.hpp"
#include "places.hpp"
#include "world/floor_colours.hpp"

namespace haif::active {

struct RoomCue {
  bool in_room = false;  // the agent stands on room floor (or the goal, which lies in a room)
  int owner = -1;        // the place that has stood on most cells of that room; -1: none has
};

// The place that has stood on most cells of the region joined to `start` through the cells
// `joins` accepts (`owner_of`: a cell's place, -1 for none); -1 when no place has.
int most_stood_place(const env::Pose& start, const std::function<bool(int, int)>& joins, const std::function<int(int, int)>& owner_of);

// The agent's own cell never shows its floor (the agent is drawn over it): a cell never seen from
// elsewhere (the start, after a move) says nothing, and the place stays as it is.
RoomCue room_cue(const baselines::LocalMap& map, const FloorColours& colours, const Places& places, const env::Pose& pose);

// The place that has stood on most cells of the region around `pose`: known free cells joined
// without crossing a door, which in these mazes is a room with the corridor ends next to it (on a
// door, the door's owner). -1 when no place has.
int region_claimant(const baselines::LocalMap& map, const Places& places, const env::Pose& pose);

}  // namespace haif::active
