#include "haif/env/coverage.hpp"

#include "haif/env/environment.hpp"
#include "haif/env/grid_search.hpp"
#include "view_kernel.hpp"

namespace haif::env {

ObservableCells::ObservableCells(const Maze& maze) {
  const Grid& grid = maze.grid;
  mask_.assign(grid.cells().size(), 0);
  const GridSearch reached = search_standable(grid, {maze.start.x, maze.start.y});
  for (const int cell : reached.order) {
    for (int dir = 0; dir < 4; ++dir) reachable_.push_back(Pose{cell % grid.width(), cell / grid.width(), dir});
  }
  for (const Pose& pose : reachable_) {
    const Vec2 f = direction_vector(pose.dir);
    const Vec2 front{pose.x + f.x, pose.y + f.y};
    EgoView view;
    detail::build_view(
        [&](int x, int y) {
          const Cell cell = grid.at(x, y);
          const bool held_open = (x == pose.x && y == pose.y) || (x == front.x && y == front.y);
          if (cell.object == Object::Door && held_open) return cell_code(kOpenDoorCell);
          if (cell.object == Object::Door) return cell_code(kClosedDoorCell);
          return cell_code(cell);
        },
        pose, view);
    std::uint64_t bits = view.visible_bits;
    while (bits != 0) {
      const int index = __builtin_ctzll(bits);
      bits &= bits - 1;
      const Vec2 w = view_to_world(pose, index % 7, index / 7);
      if (grid.in_bounds(w.x, w.y)) mask_[grid.index(w.x, w.y)] = 1;
    }
  }
  for (auto m : mask_) count_ += m;
}

CoverageTracker::CoverageTracker(const Maze& maze, const ObservableCells& observable)
    : observable_(&observable.mask()),
      observable_count_(observable.count()),
      seen_(maze.grid.cells().size(), 0),
      room_entered_(maze.rooms.size(), 0) {}

void CoverageTracker::update(const GroundTruth& truth) {
  for (const int cell : truth.visible_cells) {
    if (seen_[static_cast<std::size_t>(cell)]) continue;
    seen_[static_cast<std::size_t>(cell)] = 1;
    if ((*observable_)[static_cast<std::size_t>(cell)]) ++seen_count_;
  }
  if (truth.room >= 0 && !room_entered_[static_cast<std::size_t>(truth.room)]) {
    room_entered_[static_cast<std::size_t>(truth.room)] = 1;
    ++rooms_entered_;
  }
}

double CoverageTracker::fraction_seen() const {
  return observable_count_ == 0 ? 0.0 : static_cast<double>(seen_count_) / observable_count_;
}

}  // namespace haif::env
