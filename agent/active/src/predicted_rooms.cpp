#include "predicted_rooms.hpp"

#include <algorithm>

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
  int x0 = pose.x, x1 = pose.x, y0 = pose.y, y1 = pose.y;  // the room's bounds so far
  const auto joins = [&](int x, int y) {
    const bool fits = std::max(x1, x) - std::min(x0, x) < extent && std::max(y1, y) - std::min(y0, y) < extent;
    if (!fits || !predicted_room_cell(floor, x, y)) return false;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    return true;
  };
  // Only cells stood on while in a room vote (Places::room_owner).
  cue.owner = most_stood_place(pose, joins, [&places](int x, int y) { return places.room_owner(x, y); });
  return cue;
}

}  // namespace haif::active
