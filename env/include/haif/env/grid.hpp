#pragma once
// A rectangular grid of cells, row-major. Plain value type; the environment keeps its own
// padded copy for fast stepping.
#include <vector>

#include "haif/env/types.hpp"

namespace haif::env {

class Grid {
 public:
  Grid() = default;
  Grid(int width, int height, Cell fill = kBlackFloorCell);

  int width() const { return width_; }
  int height() const { return height_; }
  bool in_bounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  int index(int x, int y) const { return y * width_ + x; }

  // Outside the grid reads as a wall, as in the reference's view slices.
  Cell at(int x, int y) const { return in_bounds(x, y) ? cells_[index(x, y)] : kWallCell; }
  void set(int x, int y, Cell cell);
  void horizontal_wall(int x, int y, int length);  // x .. x+length-1
  void vertical_wall(int x, int y, int length);    // y .. y+length-1

  const std::vector<Cell>& cells() const { return cells_; }
  bool operator==(const Grid& o) const { return width_ == o.width_ && height_ == o.height_ && cells_ == o.cells_; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<Cell> cells_;
};

}  // namespace haif::env
