#include "rooms.hpp"

#include <map>
#include <set>
#include <vector>

namespace haif::active {
namespace {

enum class Floor { Unknown, Corridor, Room };

// Black floor as a view shows it: every visible tile is drawn highlighted (REFERENCE.md §2).
constexpr Colour kCorridorFloor{76, 76, 76};

Floor floor_at(const baselines::LocalMap& map, const FloorColours& colours, int x, int y) {
  if (map.at(x, y) == baselines::Occupancy::Goal) return Floor::Room;
  const auto it = colours.find({x, y});
  if (it == colours.end()) return Floor::Unknown;
  return colours_differ(it->second, kCorridorFloor) ? Floor::Room : Floor::Corridor;
}

}  // namespace

int most_stood_place(const env::Pose& start, const std::function<bool(int, int)>& joins, const std::function<int(int, int)>& owner_of) {
  // Far more cells than the largest room the config allows: a bound on the search only.
  constexpr std::size_t kMaxRoomCells = 400;
  std::set<std::pair<int, int>> reached{{start.x, start.y}};
  std::vector<std::pair<int, int>> frontier{{start.x, start.y}};
  std::map<int, int> stood;  // place -> cells of the region it stood on
  for (std::size_t k = 0; k < frontier.size() && reached.size() < kMaxRoomCells; ++k) {
    const auto [x, y] = frontier[k];
    if (const int owner = owner_of(x, y); owner >= 0) ++stood[owner];
    for (const env::Vec2 d : env::kDirectionVectors) {
      const std::pair<int, int> q{x + d.x, y + d.y};
      if (reached.count(q) > 0 || !joins(q.first, q.second)) continue;
      reached.insert(q);
      frontier.push_back(q);
    }
  }
  int best = -1, most = 0;
  for (const auto& [place, cells] : stood) {
    if (cells > most) best = place, most = cells;
  }
  return best;
}

RoomCue room_cue(const baselines::LocalMap& map, const FloorColours& colours, const Places& places, const env::Pose& pose) {
  RoomCue cue;
  if (floor_at(map, colours, pose.x, pose.y) != Floor::Room) return cue;
  cue.in_room = true;
  const auto joins = [&](int x, int y) { return floor_at(map, colours, x, y) == Floor::Room; };
  cue.owner = most_stood_place(pose, joins, [&places](int x, int y) { return places.owner(x, y); });
  return cue;
}

int region_claimant(const baselines::LocalMap& map, const Places& places, const env::Pose& pose) {
  using baselines::Occupancy;
  if (map.at(pose.x, pose.y) == Occupancy::Door) return places.owner(pose.x, pose.y);
  const auto joins = [&map](int x, int y) {
    const Occupancy o = map.at(x, y);
    return o == Occupancy::Free || o == Occupancy::Goal;
  };
  return most_stood_place(pose, joins, [&places](int x, int y) { return places.owner(x, y); });
}

}  // namespace haif::active
