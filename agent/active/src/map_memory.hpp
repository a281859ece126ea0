#pragma once
// Everything an agent built from its views since the memory began: the world, the places, the
// cognitive map (one experience per place) and the frame they share. A relocation that cannot
// join the old map starts a new memory.
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "haif/active/agent_config.hpp"
#include "haif/cogmap/cognitive_map.hpp"
#include "haif/env/observation.hpp"
#include "place_routing.hpp"
#include "places.hpp"
#include "world/world.hpp"

namespace haif::active {

struct MapMemory {
  MapMemory(models::PlaceModel& model, const AgentConfig& config, std::unique_ptr<World> world_in, const env::Odometry& at);

  // The map pose the odometry `o` stands for: anchor_map composed with the odometry relative to
  // anchor_odometry.
  env::Pose map_pose(const env::Odometry& o) const;
  // Odometry `at` stands at `map` from now on (a relocation settled, a return to the start).
  void anchor(const env::Odometry& at, const env::Pose& map);
  // One step of the cognitive map in `place`, which must be below `max_places` (its one-hot
  // identity's length): ConfigError-like Error naming the knob otherwise.
  void feed_cognitive_map(const env::Pose& pose, int place, int max_places);
  // The place of the cognitive map's experience; -1 if none.
  int place_of(int experience) const;
  // The last experience of `place`; nullopt if it has none.
  std::optional<int> experience_of(int place) const;
  // A Dijkstra route over the cognitive map (CognitiveMap::route_to) as the places on the way and
  // each hop's entry door in the map frame.
  std::vector<PlaceHop> hops_along(const cogmap::Route& route, std::vector<int>& places_on_route) const;

  std::unique_ptr<World> world;
  Places places;
  cogmap::CognitiveMap cognitive_map;
  std::map<int, int> place_of_experience;
  PlaceRouting place_routing;
  env::Pose anchor_odometry;
  env::Pose anchor_map{0, 0, 0};
  bool on_door = false;    // the last trusted pose stood on a door cell
  bool relocated = false;  // an unannounced move happened since this memory began
};

}  // namespace haif::active
