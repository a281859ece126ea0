#pragma once
// The image operations of a view perturbation, on a 56x56 RGB frame held as floats (so that the
// chain rounds to bytes once, at the end). Each takes its random draws as arguments: which draws
// a frame gets is ViewPerturber's business, and these stay pure.
#include <array>
#include <cstdint>

#include "haif/env/observation.hpp"

namespace haif::perturb::pixels {

using Frame = std::array<float, env::kViewBytes>;

void load(const std::uint8_t* rgb, Frame& frame);
// Rounds half up and clamps to 0..255.
void store(const Frame& frame, std::uint8_t* rgb);

// Turns the HSV hue of every pixel by `degrees`; greys (black, white, walls) have no hue and stay.
void rotate_hue(Frame& frame, double degrees);
// Fills the square of side `size` whose top-left pixel is (x0, y0) with one colour.
void fill_square(Frame& frame, int x0, int y0, int size, const std::array<float, 3>& colour);
void scale(Frame& frame, double gain);
// Moves every channel away from (factor > 1) or towards the frame's mean grey (luma).
void stretch_contrast(Frame& frame, double factor);
// Separable Gaussian of σ `sigma` pixels (radius ceil(3σ)), edges repeated.
void gaussian_blur(Frame& frame, double sigma);

}  // namespace haif::perturb::pixels
