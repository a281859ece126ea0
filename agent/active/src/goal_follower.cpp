#include "goal_follower.hpp"

#include "step_output.hpp"

namespace haif::active {

std::optional<agent::StepOutput> GoalFollower::follow(MapMemory& memory, Relocation& relocation, const env::Pose& pose, bool collided,
                                                      StepRecord& record) const {
  World& world = *memory.world;
  const std::optional<SeenGoal> goal = world.goal();
  if (!goal) return std::nullopt;
  std::vector<int> place_route;
  const std::optional<env::Vec2> door = route_by_places_ ? next_door_to(memory, relocation, goal->cell, pose, place_route) : std::nullopt;
  const std::optional<Policy> path = door ? world.route_to(pose, *door) : world.route_to_goal(pose);
  if (!path) return std::nullopt;
  // The bump is already on the floor (the route now goes round it); it still says the pose or
  // the maze is not what the map believes.
  if (goal->remembered && collided) return bumped(memory, relocation, pose, record);
  if (path->empty()) {
    // Standing where a remembered goal was seen, and the episode goes on: the memory was wrong
    // (a wrong relocation moved it). The real view's preference is trusted again from here.
    if (goal->remembered) {
      world.forget_goal();
      return std::nullopt;
    }
    record.mechanism = "goal_reached";
    return finish();
  }
  record.mechanism = door ? "place_route" : "goal_route";
  record.policy = policy_text(*path);
  if (!route_by_places_) {
    const std::vector<int> goal_places = memory.cognitive_map.places_with_observation("goal");
    if (!goal_places.empty()) place_route = memory.cognitive_map.route_to(goal_places.front()).places;
  }
  record.place_route = place_route;
  return act_by(path->front());
}

std::optional<env::Vec2> GoalFollower::next_door_to(MapMemory& memory, const Relocation& relocation, const env::Vec2& goal, const env::Pose& pose,
                                                    std::vector<int>& place_route) const {
  const int current = memory.places.current();
  if (!memory.place_routing.count_entry(current)) return std::nullopt;
  const int goal_place = memory.world->room(memory.places, env::Pose{goal.x, goal.y, 0}).owner;
  if (goal_place < 0 || goal_place == current || relocation.lost()) return std::nullopt;
  const std::optional<int> goal_experience = memory.experience_of(goal_place);
  if (!goal_experience) return std::nullopt;
  return memory.place_routing.next_door(memory.hops_to(*goal_experience, place_route), current, pose);
}

std::optional<agent::StepOutput> GoalFollower::bumped(MapMemory& memory, Relocation& relocation, const env::Pose& pose, StepRecord& record) const {
  // After an unannounced move the pose is likely not what the map believes (the relocation
  // settled wrong): doubt again, and trust the goal's memory no more (its frame was the wrong
  // one; the next sight of it sets it anew). Otherwise the floor was mispredicted: the bump
  // corrects it and the route is planned again.
  if (memory.relocated) {
    memory.world->forget_goal();
    relocation.moved();
    return act_by(env::Action::TurnLeft);
  }
  memory.world->bumped(pose);
  return follow(memory, relocation, pose, false, record);
}

}  // namespace haif::active
