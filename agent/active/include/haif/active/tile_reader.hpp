#pragma once
// Reads the 7x7 cells out of a 56x56 RGB view. The renderer draws every cell from a fixed atlas
// of 8x8 tiles, so a tile's pixels name its cell exactly; a tile the atlas does not hold reads as
// unseen. This is the agent's perception of walls, floors, doors and the goal: it sees the
// pixels only, never the symbolic view.
#include <array>
#include <cstdint>
#include <unordered_map>

#include "haif/env/types.hpp"

namespace haif::active {

class TileReader {
 public:
  // `for_control` false: a reader the agent may not decide by (preset paper, whose control path
  // runs on the learned models alone); read() then throws, so a control path that decodes tiles
  // fails loudly instead of quietly carrying the agent.
  explicit TileReader(bool for_control = true);
  // Objects of the view cells, index i * 7 + j (i = view column, j = view row), as
  // Observation::symbolic orders them; the agent's own cell reads as Empty.
  std::array<env::Object, 49> read(const std::uint8_t* rgb) const;
  bool for_control() const { return for_control_; }

 private:
  std::unordered_map<std::uint64_t, env::Object> objects_;  // tile hash -> object (Unseen: ambiguous)
  bool for_control_ = true;
};

// Mean RGB (0..255) of the 8x8 tile (i, j) of a float view [56][56][3] in [0, 1].
std::array<float, 3> tile_mean(const float* view, int i, int j);
// The same of a real view [56][56][3] in 0..255.
std::array<float, 3> tile_mean(const std::uint8_t* view, int i, int j);

}  // namespace haif::active
