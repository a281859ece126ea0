#include "haif/perturb/view_perturber.hpp"

#include <algorithm>
#include <cstring>

#include "haif/core/rng.hpp"
#include "pixel_ops.hpp"

namespace haif::perturb {
namespace {

// Sub-streams of the episode seed.
constexpr std::uint64_t kEpisodeStream = 1;
constexpr std::uint64_t kFrameStream = 2;

// The first draw of every frame, so that dropped() agrees with apply() without the rest.
bool drop_draw(Rng& rng, double probability) { return probability > 0.0 && rng.bernoulli(probability); }

}  // namespace

ViewPerturber::ViewPerturber(const ViewPerturbation& parameters, std::uint64_t episode_seed)
    : parameters_(parameters), frame_seed_(derive_seed(episode_seed, kFrameStream)) {
  Rng episode(derive_seed(episode_seed, kEpisodeStream));
  hue_turn_ = episode.bernoulli(0.5) ? parameters_.hue : -parameters_.hue;
}

bool ViewPerturber::dropped(std::uint64_t frame) const {
  Rng rng(derive_seed(frame_seed_, frame));
  return drop_draw(rng, parameters_.drop);
}

void ViewPerturber::apply(std::uint64_t frame, std::uint8_t* rgb) const {
  if (!active()) return;
  Rng rng(derive_seed(frame_seed_, frame));
  if (drop_draw(rng, parameters_.drop)) {
    std::memset(rgb, 0, env::kViewBytes);
    return;
  }
  const ViewPerturbation& p = parameters_;
  pixels::Frame image;
  pixels::load(rgb, image);
  if (p.hue > 0) pixels::rotate_hue(image, hue_turn_);
  for (int k = 0; k < p.patches; ++k) {
    const int x0 = static_cast<int>(rng.uniform_int(0, env::kViewPixels - p.patch_size));
    const int y0 = static_cast<int>(rng.uniform_int(0, env::kViewPixels - p.patch_size));
    std::array<float, 3> colour{};
    for (float& c : colour) c = static_cast<float>(rng.uniform_int(0, 255));
    pixels::fill_square(image, x0, y0, p.patch_size, colour);
  }
  if (p.brightness > 0) pixels::scale(image, 1.0 + p.brightness * (2.0 * rng.uniform() - 1.0));
  if (p.contrast > 0) pixels::stretch_contrast(image, 1.0 + p.contrast * (2.0 * rng.uniform() - 1.0));
  if (p.blur > 0) pixels::gaussian_blur(image, p.blur);
  if (p.noise > 0) {
    const float sigma = static_cast<float>(p.noise);
    for (float& value : image) value += sigma * static_cast<float>(rng.normal());
  }
  pixels::store(image, rgb);
}

}  // namespace haif::perturb
