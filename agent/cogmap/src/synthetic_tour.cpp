#include "haif/cogmap/synthetic_tour.hpp"

#include <cmath>

#include "haif/core/error.hpp"
#include "haif/core/rng.hpp"

namespace haif::cogmap {
namespace {

constexpr int kDx[4] = {1, 0, -1, 0};
constexpr int kDy[4] = {0, 1, 0, -1};

}  // namespace

SyntheticWalker::SyntheticWalker(std::vector<SyntheticRoom> rooms, std::vector<std::vector<float>> descriptors, int x, int y,
                                 int dir)
    : rooms_(std::move(rooms)),
      descriptors_(std::move(descriptors)),
      start_x_(x),
      start_y_(y),
      start_dir_(dir & 3),
      x_(x),
      y_(y),
      dir_(dir & 3) {
  if (rooms_.size() != descriptors_.size()) throw Error("synthetic walker: one descriptor per room is needed");
}

void SyntheticWalker::record() {
  TourStep s;
  // Odometry in the start frame: rotate the displacement by minus the start heading.
  const int dx = x_ - start_x_, dy = y_ - start_y_;
  const double c = std::cos(-start_dir_ * kPi / 2), sn = std::sin(-start_dir_ * kPi / 2);
  s.odometry = {std::round(c * dx - sn * dy), std::round(sn * dx + c * dy), wrap_angle((dir_ - start_dir_) * kPi / 2)};
  s.x = x_;
  s.y = y_;
  s.dir = dir_;
  for (std::size_t r = 0; r < rooms_.size(); ++r) {
    if (rooms_[r].contains(x_, y_)) {
      s.room = static_cast<int>(r);
      s.place = PlaceObservation{descriptors_[r], grid_pose(x_ - rooms_[r].x0, y_ - rooms_[r].y0, dir_)};
    }
  }
  steps_.push_back(std::move(s));
}

void SyntheticWalker::turn(int quarter_turns) {
  const int step = quarter_turns > 0 ? 1 : -1;
  for (int i = 0; i != quarter_turns; i += step) {
    dir_ = (dir_ + step + 4) & 3;
    record();
  }
}

void SyntheticWalker::face(int dir) {
  const int diff = (dir - dir_ + 4) & 3;
  if (diff == 1)
    turn(1);
  else if (diff == 2)
    turn(2);
  else if (diff == 3)
    turn(-1);
}

void SyntheticWalker::forward() {
  x_ += kDx[dir_];
  y_ += kDy[dir_];
  record();
}

void SyntheticWalker::wait() { record(); }

void SyntheticWalker::walk_to(int x, int y, bool x_first) {
  for (int pass = 0; pass < 2; ++pass) {
    if ((pass == 0) == x_first) {
      if (x != x_) face(x > x_ ? 0 : 2);
      while (x_ != x) forward();
    } else {
      if (y != y_) face(y > y_ ? 1 : 3);
      while (y_ != y) forward();
    }
  }
}

std::vector<TourStep> snake_tour(int rows, int cols, int laps, int dimension, std::uint64_t seed) {
  constexpr int kSpacing = 9;  // 4 interior cells + 5 cells of wall, corridor and wall
  std::vector<SyntheticRoom> rooms;
  std::vector<std::vector<float>> descriptors;
  Rng rng(seed);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      rooms.push_back({c * kSpacing, r * kSpacing, 4});
      std::vector<float> d(static_cast<std::size_t>(dimension));
      for (float& v : d) v = static_cast<float>(rng.normal());
      descriptors.push_back(std::move(d));
    }
  }
  // Even laps snake along the rows, odd laps along the columns, so from the second lap on the
  // corridors form a grid with loops.
  std::vector<std::pair<int, int>> by_rows, by_cols;
  for (int r = 0; r < rows; ++r) {
    for (int k = 0; k < cols; ++k) by_rows.push_back({r, r % 2 == 0 ? k : cols - 1 - k});
  }
  for (int c = 0; c < cols; ++c) {
    for (int k = 0; k < rows; ++k) by_cols.push_back({c % 2 == 0 ? k : rows - 1 - k, c});
  }
  SyntheticWalker walker(rooms, descriptors, 1, 1, 0);
  for (int lap = 0; lap < laps; ++lap) {
    const auto& order = lap % 2 == 0 ? by_rows : by_cols;
    for (const auto& [r, c] : order) walker.walk_to(c * kSpacing + 1, r * kSpacing + 1, lap % 2 == 0);
  }
  return walker.steps();
}

}  // namespace haif::cogmap
