// The search over standable cells: walls stop it, closed doors do not, and paths are shortest.
#include <catch2/catch.hpp>

#include "haif/env/grid_search.hpp"

using namespace haif::env;

namespace {

// #####
// #..D.#   a 6x3 corridor: floor, floor, closed door, floor; walls around; (5,1) a wall
// #####
Grid corridor() {
  Grid g(6, 3, kWallCell);
  for (int x = 1; x <= 4; ++x) g.set(x, 1, kBlackFloorCell);
  g.set(3, 1, kClosedDoorCell);
  return g;
}

}  // namespace

TEST_CASE("the search reaches through closed doors but not walls, breadth first", "[env][search]") {
  const Grid g = corridor();
  CHECK(is_standable(kClosedDoorCell));
  CHECK(is_standable(kBlackFloorCell));
  CHECK_FALSE(is_standable(kWallCell));
  const GridSearch s = search_standable(g, {1, 1});
  REQUIRE(s.order.size() == 4u);
  CHECK(s.order == std::vector<int>{g.index(1, 1), g.index(2, 1), g.index(3, 1), g.index(4, 1)});
  CHECK(s.parent[static_cast<std::size_t>(g.index(1, 1))] == -1);
  CHECK(s.parent[static_cast<std::size_t>(g.index(5, 1))] == -2);
  CHECK(path_to(g, s, g.index(4, 1)) == std::vector<Vec2>{{2, 1}, {3, 1}, {4, 1}});
  CHECK(path_to(g, s, g.index(1, 1)).empty());
}

TEST_CASE("a search from outside the grid reaches nothing", "[env][search]") {
  const GridSearch s = search_standable(corridor(), {-1, 0});
  CHECK(s.order.empty());
}
