#pragma once
// The floor colour of a map cell, read off a view's tile: the occupancy map alone cannot tell a
// red room from a blue one, and rooms and the relocation both need to.
#include <array>
#include <cstdint>
#include <map>
#include <utility>

namespace haif::active {

using Colour = std::array<std::uint8_t, 3>;
using FloorColours = std::map<std::pair<int, int>, Colour>;
// One floor colour per view cell, index i * 7 + j, as a world reads them off a view.
using ViewColours = std::array<Colour, 49>;

// Floors of one colour render identically; rooms' colours differ by far more than this.
bool colours_differ(const Colour& a, const Colour& b);
// The centre pixel of view tile (i, j) of a 56x56 RGB view.
Colour tile_colour(const std::uint8_t* rgb, int i, int j);
// tile_colour of every view cell.
ViewColours tile_colours(const std::uint8_t* rgb);

}  // namespace haif::active
