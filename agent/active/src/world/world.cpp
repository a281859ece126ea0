#include "world/world.hpp"

#include "haif/core/error.hpp"

#include "world/predicted_world.hpp"
#include "world/tile_world.hpp"

namespace haif::active {

std::unique_ptr<World> make_world(const AgentConfig& config, const models::EgoImaginer& ego, const GoalPreference& preference,
                                  const models::ViewReader* view_reader) {
  if (config.control_reads_tiles && config.cell_reader == CellReader::Learned) {
    if (view_reader == nullptr) throw Error("cell_reader \"learned\" needs the view reader's weights");
    return std::make_unique<TileWorld>(*view_reader, config.learned_cell_confidence);
  }
  if (config.control_reads_tiles) return std::make_unique<TileWorld>();
  return std::make_unique<PredictedWorld>(config, ego, preference, config.place_boundary == PlaceBoundary::PredictedRoom);
}

}  // namespace haif::active
