#include "haif/env/coverage.hpp"

#include <deque>

#include "haif/env/environment.hpp"
#include "view_kernel.hpp"

namespace haif::env {

ObservableCells::ObservableCells(const Maze& maze) {
  const Grid& grid = maze.grid;
  mask_.assign(grid.cells().size(), 0);
  // Doors open as the agent reaches them, so for reachability every door is passable.
  std::vector<std::uint8_t> reached(grid.cells().size(), 0);
  std::deque<Vec2> queue;
  if (grid.in_bounds(maze.start.x, maze.start.y)) {
    queue.push_back({maze.start.x, maze.start.y});
    reached[grid.index(maze.start.x, maze.start.y)] = 1;
  }
  while (!queue.empty()) {
    const Vec2 p = queue.front();
    queue.pop_front();
    for (int dir = 0; dir < 4; ++dir) reachable_.push_back(Pose{p.x, p.y, dir});
    for (const Vec2 d : kDirectionVectors) {
      const Vec2 q{p.x + d.x, p.y + d.y};
      if (!grid.in_bounds(q.x, q.y) || reached[grid.index(q.x, q.y)]) continue;
      const Cell cell = grid.at(q.x, q.y);
      if (!is_passable(cell) && cell.object != Object::Door) continue;
      reached[grid.index(q.x, q.y)] = 1;
      queue.push_back(q);
    }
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
