#pragma once
// The 7x7 egocentric view with the reference's occlusion (REFERENCE.md §1.7): which world cell
// each view cell shows, and which of them are visible.
#include <array>
#include <cstdint>

#include "haif/env/grid.hpp"

namespace haif::env {

struct EgoView {
  // View cell (i, j) = column i, row j; the agent is at (3, 6) facing j = 0.
  std::array<CellCode, 49> codes{};  // cells as seen (outside the grid: wall; agent cell: empty)
  std::uint64_t visible_bits = 0;     // bit index(i, j) set when the cell is visible
  static int index(int i, int j) { return j * 7 + i; }
  bool visible(int i, int j) const { return (visible_bits >> index(i, j)) & 1u; }
};

// World position shown by view cell (i, j) for an agent at `pose`.
Vec2 view_to_world(const Pose& pose, int i, int j);

// Computes codes and visibility from a plain grid (reference order of operations).
EgoView compute_view(const Grid& grid, const Pose& pose);

// Visibility (bit index(i, j)) of a view whose transparent cells are the set bits of
// `transparent_bits`, by the same occlusion as the environment: lets a map-based agent predict
// exactly which cells a view from some pose would show.
std::uint64_t visible_view_cells(std::uint64_t transparent_bits);

// Fills the reference's symbolic encoding [i][j][k] from a view.
void encode_symbolic(const EgoView& view, std::uint8_t* out147);

}  // namespace haif::env
