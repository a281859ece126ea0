#include "pixel_ops.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace haif::perturb::pixels {
namespace {

constexpr int kSide = env::kViewPixels;

void rgb_to_hsv(float r, float g, float b, float& h, float& s, float& v) {
  const float max = std::max({r, g, b});
  const float min = std::min({r, g, b});
  const float delta = max - min;
  v = max;
  s = max > 0.0f ? delta / max : 0.0f;
  if (delta <= 0.0f) {
    h = 0.0f;
  } else if (max == r) {
    h = 60.0f * std::fmod((g - b) / delta + 6.0f, 6.0f);
  } else if (max == g) {
    h = 60.0f * ((b - r) / delta + 2.0f);
  } else {
    h = 60.0f * ((r - g) / delta + 4.0f);
  }
}

void hsv_to_rgb(float h, float s, float v, float& r, float& g, float& b) {
  const float c = v * s;
  const float sector = h / 60.0f;
  const float x = c * (1.0f - std::fabs(std::fmod(sector, 2.0f) - 1.0f));
  const float m = v - c;
  float rr = 0, gg = 0, bb = 0;
  switch (static_cast<int>(sector) % 6) {
    case 0: rr = c; gg = x; break;
    case 1: rr = x; gg = c; break;
    case 2: gg = c; bb = x; break;
    case 3: gg = x; bb = c; break;
    case 4: rr = x; bb = c; break;
    default: rr = c; bb = x; break;
  }
  r = rr + m;
  g = gg + m;
  b = bb + m;
}

}  // namespace

void load(const std::uint8_t* rgb, Frame& frame) {
  for (int i = 0; i < env::kViewBytes; ++i) frame[i] = rgb[i];
}

void store(const Frame& frame, std::uint8_t* rgb) {
  for (int i = 0; i < env::kViewBytes; ++i) rgb[i] = static_cast<std::uint8_t>(std::clamp(std::floor(frame[i] + 0.5f), 0.0f, 255.0f));
}

void rotate_hue(Frame& frame, double degrees) {
  const float turn = static_cast<float>(std::fmod(std::fmod(degrees, 360.0) + 360.0, 360.0));
  for (int p = 0; p < kSide * kSide; ++p) {
    float* px = frame.data() + 3 * p;
    float h, s, v;
    rgb_to_hsv(px[0], px[1], px[2], h, s, v);
    if (s <= 0.0f) continue;
    h = std::fmod(h + turn, 360.0f);
    hsv_to_rgb(h, s, v, px[0], px[1], px[2]);
  }
}

void fill_square(Frame& frame, int x0, int y0, int size, const std::array<float, 3>& colour) {
  for (int y = std::max(0, y0); y < std::min(kSide, y0 + size); ++y) {
    for (int x = std::max(0, x0); x < std::min(kSide, x0 + size); ++x) {
      float* px = frame.data() + 3 * (y * kSide + x);
      px[0] = colour[0];
      px[1] = colour[1];
      px[2] = colour[2];
    }
  }
}

void scale(Frame& frame, double gain) {
  const float g = static_cast<float>(gain);
  for (float& value : frame) value *= g;
}

void stretch_contrast(Frame& frame, double factor) {
  double sum = 0.0;
  for (int p = 0; p < kSide * kSide; ++p) {
    const float* px = frame.data() + 3 * p;
    sum += 0.299 * px[0] + 0.587 * px[1] + 0.114 * px[2];
  }
  const float mean = static_cast<float>(sum / (kSide * kSide));
  const float k = static_cast<float>(factor);
  for (float& value : frame) value = mean + k * (value - mean);
}

void gaussian_blur(Frame& frame, double sigma) {
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  std::vector<float> weights(2 * radius + 1);
  double total = 0.0;
  for (int d = -radius; d <= radius; ++d) total += std::exp(-0.5 * d * d / (sigma * sigma));
  for (int d = -radius; d <= radius; ++d) weights[d + radius] = static_cast<float>(std::exp(-0.5 * d * d / (sigma * sigma)) / total);
  Frame pass{};
  // Rows, then columns: (dx, dy) = (1, 0), then (0, 1).
  for (int axis = 0; axis < 2; ++axis) {
    for (int y = 0; y < kSide; ++y) {
      for (int x = 0; x < kSide; ++x) {
        for (int c = 0; c < 3; ++c) {
          float acc = 0.0f;
          for (int d = -radius; d <= radius; ++d) {
            const int sx = axis == 0 ? std::clamp(x + d, 0, kSide - 1) : x;
            const int sy = axis == 1 ? std::clamp(y + d, 0, kSide - 1) : y;
            acc += weights[d + radius] * frame[3 * (sy * kSide + sx) + c];
          }
          pass[3 * (y * kSide + x) + c] = acc;
        }
      }
    }
    frame = pass;
  }
}

}  // namespace haif::perturb::pixels
