#include "world/world.hpp"

#include "world/predicted_world.hpp"
#include "world/tile_world.hpp"

namespace haif::active {

std::unique_ptr<World> make_world(const AgentConfig& config, const models::EgoImaginer& ego, const GoalPreference& preference) {
  if (config.control_reads_tiles) return std::make_unique<TileWorld>();
  return std::make_unique<PredictedWorld>(config, ego, preference, config.place_boundary == PlaceBoundary::PredictedRoom);
}

}  // namespace haif::active
