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

RoomCue room_cue(const baselines::LocalMap& map, const FloorColours& colours, const Places& places, const env::Pose& pose) {
  RoomCue cue;
  if (floor_at(map, colours, pose.x, pose.y) != Floor::Room) return cue;
  cue.in_room = true;
  // Far more cells than the largest room the config allows: a bound on the search only.
  constexpr std::size_t kMaxRoomCells = 400;
  std::set<std::pair<int, int>> reached{{pose.x, pose.y}};
  std::vector<std::pair<int, int>> frontier{{pose.x, pose.y}};
  std::map<int, int> stood;  // place -> cells of the room it first stood on
  for (std::size_t k = 0; k < frontier.size() && reached.size() < kMaxRoomCells; ++k) {
    const auto [x, y] = frontier[k];
    if (const int owner = places.owner(x, y); owner >= 0) ++stood[owner];
    for (const env::Vec2 d : env::kDirectionVectors) {
      const std::pair<int, int> q{x + d.x, y + d.y};
      if (floor_at(map, colours, q.first, q.second) != Floor::Room || !reached.insert(q).second) continue;
      frontier.push_back(q);
    }
  }
  int most = 0;
  for (const auto& [place, cells] : stood) {
    if (cells > most) cue.owner = place, most = cells;
  }
  return cue;
}

}  // namespace haif::active
