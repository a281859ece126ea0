#include "place_routing.hpp"

namespace haif::active {

bool PlaceRouting::count_entry(int place) {
  if (place != place_) {
    doors_passed_.clear();
    place_ = place;
    looped_ = looped_ || ++entries_[place] > 2;
  }
  return !looped_;
}

std::optional<env::Vec2> PlaceRouting::next_door(const std::vector<PlaceHop>& hops, int current, const env::Pose& pose) {
  for (const PlaceHop& hop : hops) {
    if (hop.place < 0) return std::nullopt;
    if (hop.place == current) continue;  // another experience of this same place
    if (!hop.entry_door) return std::nullopt;
    const std::pair<int, int> door{hop.entry_door->x, hop.entry_door->y};
    if (door.first == pose.x && door.second == pose.y) doors_passed_.insert(door);
    if (doors_passed_.count(door)) continue;
    return hop.entry_door;
  }
  return std::nullopt;
}

}  // namespace haif::active
