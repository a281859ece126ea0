#pragma once
// A goal seen on a goal task: the shortest known route to it, from the world's plan. With routing
// by places (goal_route "places"), while the goal lies in another place, the next place's entry
// door is the sub-objective (place_routing.hpp). A remembered sight can be wrong: a wall where its
// route leads, or standing on it while the episode goes on, says so (world.hpp, SeenGoal).
#include <optional>

#include "haif/agent/agent.hpp"
#include "map_memory.hpp"
#include "relocation/relocation.hpp"
#include "step_record.hpp"

namespace haif::active {

class GoalFollower {
 public:
  explicit GoalFollower(bool route_by_places) : route_by_places_(route_by_places) {}

  // The step towards a goal the world knows; nullopt when it knows none or no way to it (the
  // step goes on). `collided`: the last step, this follower's, bumped.
  std::optional<agent::StepOutput> follow(MapMemory& memory, Relocation& relocation, const env::Pose& pose, bool collided, StepRecord& record) const;
  // A real bump at `pose` (before the world hears of it). With routing by places, a bump into a
  // cell once walked, the pose trusted, says the maze changed there (a door walled up): the
  // cognitive map's links to the place beyond are closed (Link::closed), so the place routes go
  // round it; the step records them (`link_closed`).
  void sensed_bump(MapMemory& memory, const env::Pose& pose, StepRecord& record) const;

 private:
  // The goal's place is the one whose room holds its cell (the room cue's vote of the cells stood
  // on around it, as for the agent's own cell); nullopt: route straight to the goal (it is in
  // this place or in no place yet, the map knows no way, no door is left, routing looped, or
  // `over_floor`, the floor's route to the goal, is no longer than Dijkstra's cost in cells).
  std::optional<env::Vec2> next_door_to(MapMemory& memory, const Relocation& relocation, const env::Vec2& goal, const env::Pose& pose,
                                        const std::optional<Policy>& over_floor, std::vector<int>& place_route) const;
  // A wall where the remembered floor leads.
  std::optional<agent::StepOutput> bumped(MapMemory& memory, Relocation& relocation, const env::Pose& pose, StepRecord& record) const;

  bool route_by_places_;
};

}  // namespace haif::active
