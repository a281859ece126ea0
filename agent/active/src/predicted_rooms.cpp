#include "predicted_rooms.hpp"

#include <algorithm>
#include <cstdlib>

namespace haif::active {

bool predicted_room_cell(const PredictedFloor& floor, int x, int y) {
  if (!floor.room_floor(x, y)) return false;
  for (const int dx : {-1, 1}) {
    for (const int dy : {-1, 1}) {
      if (floor.room_floor(x + dx, y) && floor.room_floor(x, y + dy) && floor.room_floor(x + dx, y + dy)) return true;
    }
  }
  return false;
}

bool place_has_predicted_room(const PredictedFloor& floor, const Places& places, int place) {
  for (const auto& [x, y] : places.room_cells(place)) {
    if (predicted_room_cell(floor, x, y)) return true;
  }
  return false;
}

RoomCue predicted_room_cue(const PredictedFloor& floor, const Places& places, const env::Pose& pose, int extent) {
  RoomCue cue;
  if (!predicted_room_cell(floor, pose.x, pose.y)) return cue;
  cue.in_room = true;
  const auto joins = [&](int x, int y) {
    const bool near = std::abs(x - pose.x) < extent && std::abs(y - pose.y) < extent;
    return near && predicted_room_cell(floor, x, y);
  };
  // Only cells stood on while in a room vote (Places::room_owner).
  cue.owner = most_stood_place(pose, joins, [&places](int x, int y) { return places.room_owner(x, y); });
  return cue;
}

}  // namespace haif::active
