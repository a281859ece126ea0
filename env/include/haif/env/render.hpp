#pragma once
// Rendering. A tile is rasterised once by the reference's routine (3x supersampling, grid lines,
// object shapes, 30 % highlight, box downsampling with truncation) and cached in an atlas; views
// and maps are then assembled by copying tiles.
#include <cstdint>
#include <optional>
#include <vector>

#include "haif/core/image.hpp"
#include "haif/env/grid.hpp"
#include "haif/env/view.hpp"

namespace haif::env {

// The reference rasteriser for one tile: `cell` empty means no object (unseen or empty space).
ImageRGB rasterise_tile(std::optional<Cell> cell, std::optional<int> agent_dir, bool highlight, int tile_size);

// Pre-rendered tiles of one tile size, for every cell code, highlighted or not, plus the agent.
class TileAtlas {
 public:
  explicit TileAtlas(int tile_size);
  int tile_size() const { return tile_size_; }
  // Tile of a cell as an object (codes of Unseen and Empty render as no object).
  const std::uint8_t* tile(CellCode code, bool highlight) const;
  // Tile of a cell with the agent drawn on it, facing `dir`.
  const std::uint8_t* agent_tile(CellCode code, int dir, bool highlight) const;
  // The shared atlas at 8 px, built on first use.
  static const TileAtlas& view_atlas();

 private:
  int tile_size_;
  std::size_t tile_bytes_;
  std::vector<std::uint8_t> tiles_;        // [code][highlight]
  std::vector<std::uint8_t> agent_tiles_;  // [code][dir][highlight]
};

// Writes the 56x56 RGB view (byte-identical to the reference) into `out` (kViewBytes).
void render_view(const EgoView& view, std::uint8_t* out);

struct MapRenderOptions {
  int tile_size = 8;
  bool draw_agent = true;
  bool highlight_view = true;             // lighten the cells the agent sees now
  const std::vector<Pose>* trajectory = nullptr;     // drawn as a line through cell centres
  const std::vector<std::uint8_t>* seen = nullptr;   // per cell: 1 = seen; unseen cells darkened
};

// Top-down render of the whole grid. With default options at 8 px it equals the reference's
// env.render(tile_size=8).
ImageRGB render_map(const Grid& grid, const Pose& agent, const MapRenderOptions& options = {});

}  // namespace haif::env
