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

}  // namespace haif::cogmap
