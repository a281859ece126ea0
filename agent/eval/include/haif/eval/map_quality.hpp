#pragma once
// How well the places an agent reports (its "place" diagnostic) make a map of the maze, one place
// per room: per episode, the rooms it stood in, the rooms that share a place with another room
// (merged), the rooms given more than one place (split), and whether its place graph (places
// linked where the reported place changed) is the graph of the rooms it visited linked by the
// moves between them. Corridors belong to no room: steps there add no room, and a place that only
// ever stood in corridors is a place no room has.
#include <map>
#include <optional>
#include <set>
#include <utility>

#include <nlohmann/json.hpp>

namespace haif::eval {

class MapQuality {
 public:
  // One step: the true room (-1 in a corridor) and the place the agent reported, if any.
  void observe(int room, std::optional<int> place);
  // The agent was carried off (a teleport): the next room and place join no edge to the last ones,
  // for neither adjacency was walked.
  void carried_off() {
    last_room_ = -1;
    last_place_.reset();
  }

  int rooms_visited() const { return static_cast<int>(places_of_room_.size()); }
  int rooms_merged() const;
  int rooms_split() const;
  bool place_graph_equal() const;
  bool reported() const { return reported_; }
  // The rooms `place` was reported in (empty for a place never reported).
  std::set<int> rooms_of(int place) const;
  // Every one of `room_count` rooms visited and every link of `links` (room pairs, smaller id
  // first) walked, whatever the agent reported.
  bool walked(int room_count, const std::set<std::pair<int, int>>& links) const;
  // The place graph holds the whole maze, rightly: walked, and the place graph equal.
  bool holds(int room_count, const std::set<std::pair<int, int>>& links) const { return walked(room_count, links) && place_graph_equal(); }
  // Every one of `room_count` rooms visited, and the place graph equal.
  bool holds_rooms(int room_count) const { return rooms_visited() == room_count && place_graph_equal(); }
  // rooms_visited, rooms_merged, rooms_split, place_graph_equal; nothing when no place was reported.
  void write(nlohmann::json& r) const;

 private:
  using Edge = std::pair<int, int>;  // smaller id first
  static Edge edge(int a, int b) { return a < b ? Edge{a, b} : Edge{b, a}; }

  bool reported_ = false;
  std::map<int, std::set<int>> places_of_room_;  // every room stood in, with the places reported there
  std::map<int, std::set<int>> rooms_of_place_;  // every place reported, with the rooms it was reported in
  std::set<Edge> room_edges_, place_edges_;
  int last_room_ = -1;
  std::optional<int> last_place_;
};

// The place an agent reported in its diagnostics ("place", an integer), if any.
std::optional<int> reported_place(const nlohmann::json& diagnostics);

}  // namespace haif::eval
