#include "haif/env/view.hpp"

#include "view_kernel.hpp"

namespace haif::env {

Vec2 view_to_world(const Pose& pose, int i, int j) {
  const Vec2 f = direction_vector(pose.dir);
  const Vec2 r{-f.y, f.x};
  return {pose.x + f.x * (6 - j) + r.x * (i - 3), pose.y + f.y * (6 - j) + r.y * (i - 3)};
}

EgoView compute_view(const Grid& grid, const Pose& pose) {
  EgoView view;
  detail::build_view([&](int x, int y) { return cell_code(grid.at(x, y)); }, pose, view);
  return view;
}

void encode_symbolic(const EgoView& view, std::uint8_t* out) {
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) {
      std::uint8_t* cell = out + (i * 7 + j) * 3;
      if (!view.visible(i, j)) {
        cell[0] = cell[1] = cell[2] = 0;
        continue;
      }
      const CellCode code = view.codes[EgoView::index(i, j)];
      if (code == detail::kEmptyCode) {
        cell[0] = static_cast<std::uint8_t>(Object::Empty);
        cell[1] = cell[2] = 0;
        continue;
      }
      const Cell c = cell_from_code(code);
      cell[0] = static_cast<std::uint8_t>(c.object);
      cell[1] = static_cast<std::uint8_t>(c.colour);
      cell[2] = c.state;
    }
  }
}

}  // namespace haif::env
