#include "haif/env/grid.hpp"

#include <string>

#include "haif/core/error.hpp"

namespace haif::env {

Grid::Grid(int width, int height, Cell fill) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw Error("grid size must be positive, got " + std::to_string(width) + "x" + std::to_string(height));
  cells_.assign(static_cast<std::size_t>(width) * height, fill);
}

void Grid::set(int x, int y, Cell cell) {
  if (!in_bounds(x, y)) {
    throw Error("grid cell (" + std::to_string(x) + ", " + std::to_string(y) + ") outside a " + std::to_string(width_) + "x" +
                std::to_string(height_) + " grid");
  }
  cells_[index(x, y)] = cell;
}

void Grid::horizontal_wall(int x, int y, int length) {
  for (int i = 0; i < length; ++i) set(x + i, y, kWallCell);
}

void Grid::vertical_wall(int x, int y, int length) {
  for (int j = 0; j < length; ++j) set(x, y + j, kWallCell);
}

}  // namespace haif::env
