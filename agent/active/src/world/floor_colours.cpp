#include "world/floor_colours.hpp"

#include <cstdlib>

#include "haif/env/observation.hpp"

namespace haif::active {

bool colours_differ(const Colour& a, const Colour& b) {
  // Floors of one colour render identically (distance 0), and the floor colours these mazes
  // draw (black, red, green, blue, purple: REFERENCE.md) are at least 127 apart.
  constexpr int kSameColourDistance = 48;
  int distance = 0;  // L1 on 0..765
  for (std::size_t k = 0; k < 3; ++k) distance += std::abs(static_cast<int>(a[k]) - static_cast<int>(b[k]));
  return distance > kSameColourDistance;
}

Colour tile_colour(const std::uint8_t* rgb, int i, int j) {
  const std::uint8_t* p = rgb + ((j * env::kTilePixels + env::kTilePixels / 2) * env::kViewPixels + i * env::kTilePixels + env::kTilePixels / 2) * 3;
  return {p[0], p[1], p[2]};
}

ViewColours tile_colours(const std::uint8_t* rgb) {
  ViewColours colours{};
  for (int i = 0; i < env::kViewTiles; ++i)
    for (int j = 0; j < env::kViewTiles; ++j) colours[static_cast<std::size_t>(i * env::kViewTiles + j)] = tile_colour(rgb, i, j);
  return colours;
}

}  // namespace haif::active
