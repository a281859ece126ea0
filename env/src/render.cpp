#include <algorithm>
#include <cstring>
#include <map>
#include <tuple>

#include "haif/core/error.hpp"
#include "haif/env/observation.hpp"
#include "haif/env/render.hpp"
#include "haif/env/view_update.hpp"
#include "view_kernel.hpp"

namespace haif::env {
namespace {

bool renderable(Object object) {
  switch (object) {
    case Object::Unseen:
    case Object::Empty:
    case Object::Wall:
    case Object::Floor:
    case Object::Door:
    case Object::Goal:
      return true;
    default:
      return false;
  }
}

std::optional<Cell> as_object(CellCode code) {
  const Cell cell = cell_from_code(code);
  if (cell.object == Object::Unseen || cell.object == Object::Empty) return std::nullopt;
  return cell;
}

void copy_tile(const ImageRGB& tile, std::uint8_t* destination) { std::memcpy(destination, tile.pixels.data(), tile.pixels.size()); }

}  // namespace

TileAtlas::TileAtlas(int tile_size)
    : tile_size_(tile_size),
      tile_bytes_(static_cast<std::size_t>(tile_size) * tile_size * 3),
      tiles_(tile_bytes_ * kCellCodeCount * 2, 0),
      agent_tiles_(tile_bytes_ * kCellCodeCount * 8, 0) {
  if (tile_size < 1 || tile_size > 256) throw Error("tile size must be in 1..256, got " + std::to_string(tile_size));
  for (int code = 0; code < kCellCodeCount; ++code) {
    const auto cell_code_value = static_cast<CellCode>(code);
    if (!renderable(cell_from_code(cell_code_value).object)) continue;
    const auto object = as_object(cell_code_value);
    for (int highlight = 0; highlight < 2; ++highlight) {
      copy_tile(rasterise_tile(object, std::nullopt, highlight != 0, tile_size),
                tiles_.data() + (static_cast<std::size_t>(code) * 2 + highlight) * tile_bytes_);
      for (int dir = 0; dir < 4; ++dir) {
        copy_tile(rasterise_tile(object, dir, highlight != 0, tile_size),
                  agent_tiles_.data() + ((static_cast<std::size_t>(code) * 4 + dir) * 2 + highlight) * tile_bytes_);
      }
    }
  }
}

const std::uint8_t* TileAtlas::tile(CellCode code, bool highlight) const {
  return tiles_.data() + (static_cast<std::size_t>(code) * 2 + (highlight ? 1 : 0)) * tile_bytes_;
}

const std::uint8_t* TileAtlas::agent_tile(CellCode code, int dir, bool highlight) const {
  return agent_tiles_.data() + ((static_cast<std::size_t>(code) * 4 + (dir & 3)) * 2 + (highlight ? 1 : 0)) * tile_bytes_;
}

const TileAtlas& TileAtlas::view_atlas() {
  static const TileAtlas atlas(kTilePixels);
  return atlas;
}

namespace {

constexpr int kAgentCell = 6 * kViewTiles + 3;  // EgoView::index(3, 6)
constexpr std::uint16_t kUnseenTile = kCellCodeCount;  // tile ids: a visible cell's code, or this
constexpr std::uint16_t kAgentTile = kCellCodeCount + 1;

// The tile a view cell shows. The agent's cell is always visible and drawn empty, facing up.
std::uint16_t view_tile(const EgoView& view, int index) {
  if (index == kAgentCell) return kAgentTile;
  return ((view.visible_bits >> index) & 1u) ? view.codes[index] : kUnseenTile;
}

// The atlas and its two fixed tiles, looked up once: render_view runs 49 times per RGB step.
struct ViewTiles {
  const TileAtlas& atlas = TileAtlas::view_atlas();
  const std::uint8_t* unseen = atlas.tile(detail::kUnseenCode, false);
  const std::uint8_t* agent = atlas.agent_tile(detail::kEmptyCode, 3, true);

  const std::uint8_t* pixels(std::uint16_t tile) const {
    if (tile == kAgentTile) return agent;
    if (tile == kUnseenTile) return unseen;
    return atlas.tile(tile, true);
  }
};

const ViewTiles& view_tiles() {
  static const ViewTiles tiles;
  return tiles;
}

void draw_view_tile(int i, int j, const std::uint8_t* tile, std::uint8_t* out) {
  constexpr int kRowBytes = kViewPixels * 3;
  constexpr int kTileRowBytes = kTilePixels * 3;
  std::uint8_t* destination = out + (j * kTilePixels) * kRowBytes + i * kTileRowBytes;
  for (int row = 0; row < kTilePixels; ++row) {
    std::memcpy(destination + row * kRowBytes, tile + row * kTileRowBytes, kTileRowBytes);
  }
}

}  // namespace

void render_view(const EgoView& view, std::uint8_t* out) {
  const ViewTiles& tiles = view_tiles();
  for (int j = 0; j < kViewTiles; ++j)
    for (int i = 0; i < kViewTiles; ++i) draw_view_tile(i, j, tiles.pixels(view_tile(view, j * kViewTiles + i)), out);
}

void render_view_update(const EgoView& view, DrawnView& drawn, std::uint8_t* out) {
  const ViewTiles& tiles = view_tiles();
  for (int j = 0; j < kViewTiles; ++j) {
    for (int i = 0; i < kViewTiles; ++i) {
      const int index = j * kViewTiles + i;
      const std::uint16_t tile = view_tile(view, index);
      if (drawn.tiles_[index] == tile) continue;
      drawn.tiles_[index] = tile;
      draw_view_tile(i, j, tiles.pixels(tile), out);
    }
  }
}

ImageRGB render_map(const Grid& grid, const Pose& agent, const MapRenderOptions& options) {
  const int ts = options.tile_size;
  if (ts < 1 || ts > 256) throw Error("tile size must be in 1..256, got " + std::to_string(ts));
  // The reference highlights the cells in the agent's view (env.render(highlight=True)).
  std::vector<std::uint8_t> highlight(grid.cells().size(), 0);
  if (options.draw_agent && options.highlight_view && grid.in_bounds(agent.x, agent.y)) {
    const EgoView view = compute_view(grid, agent);
    for (int j = 0; j < 7; ++j)
      for (int i = 0; i < 7; ++i) {
        if (!view.visible(i, j)) continue;
        const Vec2 w = view_to_world(agent, i, j);
        if (grid.in_bounds(w.x, w.y)) highlight[grid.index(w.x, w.y)] = 1;
      }
  }
  std::map<std::tuple<CellCode, int, bool>, ImageRGB> cache;
  ImageRGB image(grid.width() * ts, grid.height() * ts);
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const Cell cell = grid.at(x, y);
      const bool agent_here = options.draw_agent && agent.x == x && agent.y == y;
      const int dir = agent_here ? agent.dir : -1;
      const bool lit = highlight[grid.index(x, y)] != 0;
      const auto key = std::make_tuple(cell_code(cell), dir, lit);
      auto it = cache.find(key);
      if (it == cache.end()) {
        it = cache.emplace(key, rasterise_tile(as_object(cell_code(cell)), agent_here ? std::optional<int>(dir) : std::nullopt, lit, ts)).first;
      }
      blit(it->second, image, x * ts, y * ts);
    }
  }
  if (options.seen != nullptr) {
    if (options.seen->size() != grid.cells().size()) throw Error("render_map: seen mask does not match the grid");
    for (int y = 0; y < grid.height(); ++y)
      for (int x = 0; x < grid.width(); ++x) {
        if ((*options.seen)[grid.index(x, y)]) continue;
        for (int py = y * ts; py < (y + 1) * ts; ++py)
          for (int px = x * ts; px < (x + 1) * ts; ++px) {
            std::uint8_t* p = image.pixel(px, py);
            for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>(p[c] * 2 / 5);
          }
      }
  }
  if (options.trajectory != nullptr && options.trajectory->size() > 1) {
    // From black (first steps) to white (last steps), as in the paper's trajectory figures.
    const auto& path = *options.trajectory;
    const int thickness = std::max(1, ts / 8);
    for (std::size_t k = 1; k < path.size(); ++k) {
      const auto shade = static_cast<std::uint8_t>(255.0 * static_cast<double>(k) / static_cast<double>(path.size() - 1));
      const std::uint8_t colour[3] = {shade, shade, static_cast<std::uint8_t>(std::min(255, shade + 40))};
      draw_line(image, path[k - 1].x * ts + ts / 2, path[k - 1].y * ts + ts / 2, path[k].x * ts + ts / 2, path[k].y * ts + ts / 2,
                colour, thickness);
    }
  }
  return image;
}

}  // namespace haif::env
