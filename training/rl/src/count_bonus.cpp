#include "haif/rl/count_bonus.hpp"

#include <cmath>
#include <cstring>

#include "haif/env/view.hpp"

namespace haif::rl {

std::int64_t VisitCounts::add(const std::uint8_t* bytes, std::size_t size) {
  return ++counts_[std::string(reinterpret_cast<const char*>(bytes), size)];
}

double CountBonus::bonus(const std::uint8_t* next_view) {
  return 1.0 / std::sqrt(static_cast<double>(views_.add(next_view, kViewBytes)));
}

double CbetBonus::bonus(const std::uint8_t* next_view, const std::uint8_t* panorama_before, const std::uint8_t* panorama_after) {
  if (reset_probability_ > 0.0 && rng_.bernoulli(reset_probability_)) {
    views_.clear();
    changes_.clear();
  }
  // Signed differences, as numpy's int arrays of the C-BET code give: a wrapped uint8 difference
  // would count a code going up by 251 as the same change as one going down by 5.
  std::int16_t change[kPanoramaBytes];
  for (int k = 0; k < kPanoramaBytes; ++k) change[k] = static_cast<std::int16_t>(panorama_after[k] - panorama_before[k]);
  const std::int64_t n_view = views_.add(next_view, kViewBytes);
  const std::int64_t n_change = changes_.add(reinterpret_cast<const std::uint8_t*>(change), sizeof(change));
  return 1.0 / static_cast<double>(n_view + n_change);
}

void panorama(const env::Environment& environment, std::uint8_t* out588) {
  const env::Grid grid = environment.current_grid();
  const env::Pose pose = environment.ground_truth().pose;
  for (int turn = 0; turn < 4; ++turn) {
    const env::Pose rotated{pose.x, pose.y, (pose.dir + turn) % 4};
    env::encode_symbolic(env::compute_view(grid, rotated), out588 + turn * kViewBytes);
  }
}

}  // namespace haif::rl
