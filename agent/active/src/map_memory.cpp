#include "map_memory.hpp"

#include <cmath>
#include <string>

#include "haif/core/error.hpp"
#include "haif/models/place_frame.hpp"

namespace haif::active {

MapMemory::MapMemory(models::PlaceModel& model, const AgentConfig& config, std::unique_ptr<World> world_in, const env::Odometry& at)
    : world(std::move(world_in)), places(model, config), cognitive_map(cogmap::CognitiveMapConfig{}), anchor_odometry{at.x, at.y, at.heading} {}

env::Pose MapMemory::map_pose(const env::Odometry& o) const {
  const env::Pose relative = models::to_place_frame(anchor_odometry, env::Pose{o.x, o.y, o.heading});
  return models::from_place_frame(anchor_map, relative);
}

void MapMemory::anchor(const env::Odometry& at, const env::Pose& map) {
  anchor_odometry = env::Pose{at.x, at.y, at.heading};
  anchor_map = map;
}

void MapMemory::feed_cognitive_map(const env::Pose& pose, int place, int max_places) {
  // One-hot identities keep places apart in the view cells; a shared one would merge two.
  if (place >= max_places) {
    throw Error("haif agent: more places than max_places (" + std::to_string(max_places) + "): raise agent.max_places");
  }
  cogmap::PlaceObservation observation;
  observation.descriptor.assign(static_cast<std::size_t>(max_places), 0.0f);
  observation.descriptor[static_cast<std::size_t>(place)] = 1.0f;
  const env::Pose local = places.local(place, pose);
  observation.local_pose = cogmap::grid_pose(local.x, local.y, local.dir);
  const cogmap::StepResult r = cognitive_map.on_step(cogmap::grid_pose(pose.x, pose.y, pose.dir), observation);
  if (r.experience >= 0) place_of_experience.emplace(r.experience, place);
}

int MapMemory::place_of(int experience) const {
  const auto it = place_of_experience.find(experience);
  return it == place_of_experience.end() ? -1 : it->second;
}

std::optional<int> MapMemory::experience_of(int place) const {
  std::optional<int> last;
  for (const auto& [experience, owner] : place_of_experience) {
    if (owner == place) last = experience;
  }
  return last;
}

std::vector<PlaceHop> MapMemory::hops_along(const cogmap::Route& route, std::vector<int>& places_on_route) const {
  for (const int e : route.places) places_on_route.push_back(place_of(e));
  std::vector<PlaceHop> hops;
  for (const cogmap::RouteStep& step : route.steps) {
    PlaceHop hop{place_of(step.next), std::nullopt};
    if (hop.place >= 0 && step.entry_door) {
      // The door by which the next place was first entered, in that place's own frame.
      const env::Pose local{static_cast<int>(std::lround(step.entry_door->x)), static_cast<int>(std::lround(step.entry_door->y)), 0};
      const env::Pose door = places.map_pose(hop.place, local);
      hop.entry_door = env::Vec2{door.x, door.y};
    }
    hops.push_back(hop);
  }
  return hops;
}

}  // namespace haif::active
