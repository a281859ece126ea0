#pragma once
// The one search over the cells an agent can stand on, shared by the coverage count, the
// behaviour policies and the oracle tour.
#include <vector>

#include "haif/env/grid.hpp"

namespace haif::env {

// A cell the agent can stand on or walk through: passable, or a door (doors open as the agent
// reaches them, so for reachability every door counts).
bool is_standable(Cell cell);

struct GridSearch {
  std::vector<int> parent;  // per cell index: the cell it was reached from; -1 for the start, -2 unreached
  std::vector<int> order;   // cell indices in the order reached (breadth first, east/south/west/north)
};

// Breadth-first search over standable cells from `from` (which need not be standable itself).
GridSearch search_standable(const Grid& grid, Vec2 from);

// The path from the search's start to `cell` (start excluded, `cell` included).
std::vector<Vec2> path_to(const Grid& grid, const GridSearch& search, int cell);

}  // namespace haif::env
