#pragma once
// The view computation shared by the plain-grid path (compute_view) and the environment's padded
// fast path. Visibility is the reference's process_vis (REFERENCE.md §1.7) done on 7-bit row masks:
// for each row from the agent's outwards, a left-to-right pass then a right-to-left pass spread
// visibility along transparent cells, and every spreading cell lights itself and its neighbour in
// the row beyond.
#include "haif/env/view.hpp"

namespace haif::env::detail {

struct CellTables {
  bool transparent[kCellCodeCount];
  bool passable[kCellCodeCount];
  CellTables() {
    for (int code = 0; code < kCellCodeCount; ++code) {
      const Cell cell = cell_from_code(static_cast<CellCode>(code));
      transparent[code] = is_transparent(cell);
      passable[code] = is_passable(cell);
    }
  }
};

inline const CellTables& cell_tables() {
  static const CellTables tables;
  return tables;
}

inline constexpr CellCode kEmptyCode = cell_code(Cell{Object::Empty, Colour::Red, 0});
inline constexpr CellCode kUnseenCode = cell_code(Cell{Object::Unseen, Colour::Red, 0});

// transparent_rows[j] bit i: view cell (i, j) lets sight through.
inline std::uint64_t visibility_from_rows(const unsigned (&transparent_rows)[7]) {
  unsigned rows[7] = {0, 0, 0, 0, 0, 0, 1u << 3};
  for (int j = 6; j >= 0; --j) {
    const unsigned transparent = transparent_rows[j];
    unsigned m = rows[j];
    for (unsigned previous = ~0u; previous != m;) {
      previous = m;
      m |= (m & transparent & 0x3Fu) << 1;
    }
    const unsigned spread_right = m & transparent & 0x3Fu;
    for (unsigned previous = ~0u; previous != m;) {
      previous = m;
      m |= (m & transparent & 0x7Eu) >> 1;
    }
    const unsigned spread_left = m & transparent & 0x7Eu;
    rows[j] = m;
    if (j > 0) rows[j - 1] |= (spread_right | (spread_right << 1) | spread_left | (spread_left >> 1)) & 0x7Fu;
  }
  std::uint64_t bits = 0;
  for (int j = 0; j < 7; ++j) bits |= static_cast<std::uint64_t>(rows[j]) << (7 * j);
  return bits;
}

inline std::uint64_t visibility_bits(const std::array<CellCode, 49>& codes) {
  const auto& tables = cell_tables();
  unsigned transparent_rows[7];
  for (int j = 0; j < 7; ++j) {
    unsigned transparent = 0;
    for (int i = 0; i < 7; ++i) transparent |= static_cast<unsigned>(tables.transparent[codes[j * 7 + i]]) << i;
    transparent_rows[j] = transparent;
  }
  return visibility_from_rows(transparent_rows);
}

// code_at(x, y) returns the code of world cell (x, y), walls outside the grid.
template <class CodeAt>
inline void build_view(const CodeAt& code_at, const Pose& pose, EgoView& view) {
  const Vec2 f = direction_vector(pose.dir);
  const Vec2 r{-f.y, f.x};
  for (int j = 0; j < 7; ++j) {
    const int ahead = 6 - j;
    for (int i = 0; i < 7; ++i) {
      const int side = i - 3;
      view.codes[j * 7 + i] = code_at(pose.x + f.x * ahead + r.x * side, pose.y + f.y * ahead + r.y * side);
    }
  }
  view.visible_bits = visibility_bits(view.codes);
  view.codes[EgoView::index(3, 6)] = kEmptyCode;  // the agent's own cell reads as empty
}

}  // namespace haif::env::detail
