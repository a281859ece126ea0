#pragma once
// A literal port of the reference's view pipeline (Grid.slice, rotate_left applied dir+1 times,
// process_vis), kept deliberately naive so that it checks the optimised bit-mask version.
#include <array>

#include "haif/env/grid.hpp"

namespace haif::test {

struct ReferenceView {
  std::array<std::array<env::Cell, 7>, 7> cells;     // [i][j]
  std::array<std::array<bool, 7>, 7> visible{};      // [i][j]
};

inline ReferenceView reference_view(const env::Grid& grid, const env::Pose& pose) {
  int top_x, top_y;
  switch (pose.dir) {
    case 0: top_x = pose.x; top_y = pose.y - 3; break;
    case 1: top_x = pose.x - 3; top_y = pose.y; break;
    case 2: top_x = pose.x - 6; top_y = pose.y - 3; break;
    default: top_x = pose.x - 3; top_y = pose.y - 6; break;
  }
  std::array<std::array<env::Cell, 7>, 7> slice;
  for (int j = 0; j < 7; ++j)
    for (int i = 0; i < 7; ++i) slice[i][j] = grid.at(top_x + i, top_y + j);
  for (int turn = 0; turn < pose.dir + 1; ++turn) {
    std::array<std::array<env::Cell, 7>, 7> rotated;
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j) rotated[j][6 - i] = slice[i][j];
    slice = rotated;
  }
  ReferenceView view;
  view.cells = slice;
  auto& mask = view.visible;
  mask[3][6] = true;
  for (int j = 6; j >= 0; --j) {
    for (int i = 0; i <= 5; ++i) {
      if (!mask[i][j] || !env::is_transparent(slice[i][j])) continue;
      mask[i + 1][j] = true;
      if (j > 0) {
        mask[i + 1][j - 1] = true;
        mask[i][j - 1] = true;
      }
    }
    for (int i = 6; i >= 1; --i) {
      if (!mask[i][j] || !env::is_transparent(slice[i][j])) continue;
      mask[i - 1][j] = true;
      if (j > 0) {
        mask[i - 1][j - 1] = true;
        mask[i][j - 1] = true;
      }
    }
  }
  return view;
}

}  // namespace haif::test
