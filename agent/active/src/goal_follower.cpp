#include "goal_follower.hpp"

#include "step_output.hpp"

namespace haif::active {

std::optional<agent::StepOutput> GoalFollower::follow(MapMemory& memory, Relocation& relocation, const env::Pose& pose, bool collided,
                                                      StepRecord& record) const {
  World& world = *memory.world;
  const std::optional<SeenGoal> goal = world.goal();
  if (!goal) return std::nullopt;
  std::vector<int> place_route;
  const std::optional<Policy> over_floor = world.route_to_goal(pose);
  const std::optional<env::Vec2> door =
      route_by_places_ ? next_door_to(memory, relocation, goal->cell, pose, over_floor, place_route) : std::nullopt;
  const std::optional<Policy> path = door ? world.route_to(pose, *door) : over_floor;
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
                                                    const std::optional<Policy>& over_floor, std::vector<int>& place_route) const {
  const int current = memory.places.current();
  if (!memory.place_routing.count_entry(current)) return std::nullopt;
  const int goal_place = memory.world->room(memory.places, env::Pose{goal.x, goal.y, 0}).owner;
  if (goal_place < 0 || goal_place == current || relocation.lost()) return std::nullopt;
  const std::optional<int> goal_experience = memory.experience_of(goal_place);
  if (!goal_experience) return std::nullopt;
  // The places' graph holds only the doors crossed while exploring: where the floor knows a way
  // no longer than Dijkstra's (its cost in cells), the floor's is taken.
  const cogmap::Route route = memory.cognitive_map.route_to(*goal_experience);
  if (over_floor && static_cast<double>(over_floor->size()) <= route.cost) return std::nullopt;
  return memory.place_routing.next_door(memory.hops_along(route, place_route), current, pose);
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

// A bump into a cell once walked, the pose trusted (no unannounced move): the maze changed there
// (a door walled up). The cognitive map's link from the current place to the place beyond that
// cell is closed, so the place routes go round it (or, with no other way known, the floor
// alone takes the agent on).
void GoalFollower::sensed_bump(MapMemory& m, const env::Pose& pose, StepRecord& record) const {
  if (!route_by_places_) return;
  const env::Pose ahead = advance(pose, env::Action::Forward);
  if (m.relocated || m.world->free_cells().count({ahead.x, ahead.y}) == 0) return;
  // The place beyond: the first cell on, within a room's reach, that a place other than the
  // current one stood on first (a room's first cells past its door may still be the corridor's
  // place). Measured on validation door-closes (3x3, 4x4, 90000..90009): 5 of the 5 episodes
  // that bumped into the walled-up door after walking it closed its link (4 without the links
  // from the cognitive map's current experience; 2 reading this side's place from the cells
  // behind the agent).
  const int here = m.places.current();
  int there = -1;
  env::Pose beyond = ahead;
  for (int k = 0; k < 3 && (there < 0 || there == here); ++k) {
    beyond = advance(beyond, env::Action::Forward);
    there = m.places.owner(beyond.x, beyond.y);
  }
  if (here < 0 || there < 0 || there == here) return;
  // A place may hold several experiences: every link between the two places closes, and every
  // link from the cognitive map's current experience (which may trail the places) to the place
  // beyond.
  bool closed = false;
  const int current = m.cognitive_map.current();
  std::vector<std::pair<int, int>> pairs;
  for (const cogmap::Link& link : m.cognitive_map.experiences().links()) {
    const int pa = m.place_of(link.a), pb = m.place_of(link.b);
    const bool between = (pa == here && pb == there) || (pa == there && pb == here);
    const bool from_current = (link.a == current && pb == there) || (link.b == current && pa == there);
    if (between || from_current) pairs.push_back({link.a, link.b});
  }
  for (const auto& [a, b] : pairs) closed = m.cognitive_map.close_link(a, b) || closed;
  if (closed) record.link_closed = std::vector<int>{here, there};
}

}  // namespace haif::active
