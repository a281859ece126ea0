#pragma once
// A picture of a cognitive map: places at their global poses, links, doors, the current place
// and the agent's estimated pose. (Imagined rooms need a place belief per experience, which the
// agent will keep; maps built from the oracle tour have none.)
#include "haif/cogmap/cognitive_map.hpp"
#include "haif/core/image.hpp"

namespace haif::cogmap {

struct MapRenderStyle {
  int pixels_per_cell = 16;
  int margin_cells = 3;
  bool labels = true;  // place ids beside the nodes
  bool doors = true;
};

ImageRGB render_cognitive_map(const CognitiveMap& map, const MapRenderStyle& style = {});

// Draws `map` over a picture of its maze drawn at `tile_size` pixels per cell (env::render_map):
// `world_of_map` is the world pose of the map frame's origin, so every place, door and link
// sits where the map believes it is, and a reader sees where the map and the maze disagree.
// (margin_cells is not used.)
void draw_cognitive_map_over(ImageRGB& maze, const CognitiveMap& map, const Pose2& world_of_map, int tile_size, const MapRenderStyle& style = {});

}  // namespace haif::cogmap
