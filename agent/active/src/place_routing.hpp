#pragma once
// A goal remembered in another place, reached place by place (goal_route "places"): Dijkstra over
// the cognitive map's places names the places on the way, and the door by which each next place
// was entered is the sub-objective, the next cell to route to over the floor. A door stood on is
// passed (its place's cue may not switch there: a door remembered one cell short of the room),
// and routing back to it would loop; a place entered a third time while routing is a loop (a
// goal's place voted wrong, a door that leads back), and the floor alone takes the agent to the
// goal from then on.
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "haif/env/types.hpp"

namespace haif::active {

// One hop of the cognitive map's route, in places: the place entered (-1: an experience no place
// has) and the door it was first entered by, in the map frame (nullopt: none recorded).
struct PlaceHop {
  int place = -1;
  std::optional<env::Vec2> entry_door;
};

class PlaceRouting {
 public:
  // The agent stands in `place` now: a change of place clears the doors passed and counts an
  // entry of `place`. False once routing has looped.
  bool count_entry(int place);
  // The next door to route to from `pose` in place `current` along `hops`; nullopt: route
  // straight to the goal (no door left, or the map knows no way).
  std::optional<env::Vec2> next_door(const std::vector<PlaceHop>& hops, int current, const env::Pose& pose);

 private:
  std::set<std::pair<int, int>> doors_passed_;  // since the place last changed
  int place_ = -1;
  std::map<int, int> entries_;  // per place, how often it was entered while routing
  bool looped_ = false;
};

}  // namespace haif::active
