#include "haif/env/grid_search.hpp"

#include <algorithm>
#include <cstddef>

namespace haif::env {

bool is_standable(Cell cell) { return is_passable(cell) || cell.object == Object::Door; }

GridSearch search_standable(const Grid& grid, Vec2 from) {
  GridSearch s;
  s.parent.assign(grid.cells().size(), -2);
  if (!grid.in_bounds(from.x, from.y)) return s;
  s.parent[static_cast<std::size_t>(grid.index(from.x, from.y))] = -1;
  s.order.push_back(grid.index(from.x, from.y));
  for (std::size_t k = 0; k < s.order.size(); ++k) {
    const int cell = s.order[k];
    const int x = cell % grid.width(), y = cell / grid.width();
    for (const Vec2 d : kDirectionVectors) {
      const int nx = x + d.x, ny = y + d.y;
      if (!grid.in_bounds(nx, ny) || s.parent[static_cast<std::size_t>(grid.index(nx, ny))] != -2) continue;
      if (!is_standable(grid.at(nx, ny))) continue;
      s.parent[static_cast<std::size_t>(grid.index(nx, ny))] = cell;
      s.order.push_back(grid.index(nx, ny));
    }
  }
  return s;
}

std::vector<Vec2> path_to(const Grid& grid, const GridSearch& search, int cell) {
  std::vector<Vec2> path;
  for (int i = cell; search.parent[static_cast<std::size_t>(i)] >= 0; i = search.parent[static_cast<std::size_t>(i)]) {
    path.push_back({i % grid.width(), i / grid.width()});
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace haif::env
