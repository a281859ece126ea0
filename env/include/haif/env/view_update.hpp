#pragma once
// Re-rendering a view into a buffer that already holds an earlier one: only the tiles whose
// content changed are written. A vector env writes n views per step into one array that the
// learner reads; half the tiles of a view (floor, wall, unseen) usually stay as they were, and
// the writes, not the choice of tiles, are what a view costs (measured: ~45 % of a vector step).
#include <array>
#include <cstdint>

#include "haif/env/view.hpp"

namespace haif::env {

// What is drawn in each tile of one view buffer. A new one has nothing drawn, so the first
// update renders every tile. Keep one per buffer, and never let anything else write that buffer.
class DrawnView {
 public:
  DrawnView() { tiles_.fill(kNothing); }

 private:
  friend void render_view_update(const EgoView& view, DrawnView& drawn, std::uint8_t* out);
  static constexpr std::uint16_t kNothing = 0xFFFF;
  std::array<std::uint16_t, 49> tiles_{};  // per view cell: the tile drawn there
};

// Leaves `out` (kViewBytes) byte-identical to render_view(view, out), writing only the tiles
// that differ from what `drawn` says is there, and records the new view in `drawn`.
void render_view_update(const EgoView& view, DrawnView& drawn, std::uint8_t* out);

}  // namespace haif::env
