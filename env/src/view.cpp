#include "haif/env/view.hpp"

#include <array>
#include <cstring>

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

std::uint64_t visible_view_cells(std::uint64_t transparent_bits) {
  unsigned rows[7];
  for (int j = 0; j < 7; ++j) rows[j] = static_cast<unsigned>((transparent_bits >> (7 * j)) & 0x7Fu);
  return detail::visibility_from_rows(rows);
}

namespace {

// (object, colour, state) of every cell code, packed in the low three bytes; the agent's own
// cell (kEmptyCode) encodes as the reference's (empty, 0, 0).
struct SymbolicTable {
  std::array<std::array<std::uint8_t, 3>, kCellCodeCount> bytes{};
  SymbolicTable() {
    for (int code = 0; code < kCellCodeCount; ++code) {
      const Cell c = cell_from_code(static_cast<CellCode>(code));
      bytes[code] = {static_cast<std::uint8_t>(c.object), static_cast<std::uint8_t>(c.colour), c.state};
    }
    bytes[detail::kEmptyCode] = {static_cast<std::uint8_t>(Object::Empty), 0, 0};
  }
};

}  // namespace

void encode_symbolic(const EgoView& view, std::uint8_t* out) {
  static const SymbolicTable table;
  static constexpr std::array<std::uint8_t, 3> kUnseen{0, 0, 0};
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) {
      const int index = EgoView::index(i, j);
      const auto& bytes = (view.visible_bits >> index) & 1u ? table.bytes[view.codes[index]] : kUnseen;
      std::memcpy(out + (i * 7 + j) * 3, bytes.data(), 3);
    }
  }
}

}  // namespace haif::env
