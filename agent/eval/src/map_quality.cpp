#include "haif/eval/map_quality.hpp"

#include <algorithm>

namespace haif::eval {

std::optional<int> reported_place(const nlohmann::json& diagnostics) {
  if (!diagnostics.is_object() || !diagnostics.contains("place") || !diagnostics["place"].is_number_integer()) return std::nullopt;
  return diagnostics["place"].get<int>();
}

void MapQuality::observe(int room, std::optional<int> place) {
  if (room >= 0) {
    if (last_room_ >= 0 && room != last_room_) room_edges_.insert(edge(last_room_, room));
    last_room_ = room;
    places_of_room_[room];
  }
  if (!place) return;
  reported_ = true;
  rooms_of_place_[*place];
  if (room >= 0) {
    places_of_room_[room].insert(*place);
    rooms_of_place_[*place].insert(room);
  }
  if (last_place_ && *last_place_ != *place) place_edges_.insert(edge(*last_place_, *place));
  last_place_ = place;
}

int MapQuality::rooms_merged() const {
  int merged = 0;
  for (const auto& [room, places] : places_of_room_) {
    bool shared = false;
    for (int p : places) shared = shared || rooms_of_place_.at(p).size() > 1;
    merged += shared;
  }
  return merged;
}

int MapQuality::rooms_split() const {
  int split = 0;
  for (const auto& [room, places] : places_of_room_) split += places.size() > 1;
  return split;
}

bool MapQuality::place_graph_equal() const {
  // One place per room and one room per place, every place in a room: the rooms name the places.
  std::map<int, int> room_of;
  for (const auto& [place, rooms] : rooms_of_place_) {
    if (rooms.size() != 1) return false;
    room_of[place] = *rooms.begin();
  }
  for (const auto& [room, places] : places_of_room_) {
    if (places.size() != 1) return false;
  }
  std::set<Edge> mapped;
  for (const auto& [a, b] : place_edges_) mapped.insert(edge(room_of.at(a), room_of.at(b)));
  return mapped == room_edges_;
}

bool MapQuality::walked(int room_count, const std::set<std::pair<int, int>>& links) const {
  return rooms_visited() == room_count && std::includes(room_edges_.begin(), room_edges_.end(), links.begin(), links.end());
}

void MapQuality::write(nlohmann::json& r) const {
  if (!reported_) return;
  r["rooms_visited"] = rooms_visited();
  r["rooms_merged"] = rooms_merged();
  r["rooms_split"] = rooms_split();
  r["place_graph_equal"] = place_graph_equal();
}

std::set<int> MapQuality::rooms_of(int place) const {
  const auto it = rooms_of_place_.find(place);
  return it == rooms_of_place_.end() ? std::set<int>{} : it->second;
}

}  // namespace haif::eval
