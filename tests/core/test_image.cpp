// The line drawer behind trajectories on maps and in videos.
#include <catch2/catch.hpp>

#include "haif/core/image.hpp"

using namespace haif;

namespace {

const std::uint8_t kRed[3] = {255, 0, 0};

bool is_red(const ImageRGB& image, int x, int y) {
  const std::uint8_t* p = image.pixel(x, y);
  return p[0] == 255 && p[1] == 0 && p[2] == 0;
}

int red_pixels(const ImageRGB& image) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) n += is_red(image, x, y);
  return n;
}

}  // namespace

TEST_CASE("a one-pixel line covers both ends and one pixel per step of its longer axis", "[image]") {
  ImageRGB image(20, 10);
  draw_line(image, 2, 3, 17, 6, kRed, 1);
  CHECK(is_red(image, 2, 3));
  CHECK(is_red(image, 17, 6));
  CHECK(red_pixels(image) == 16);
  CHECK_FALSE(is_red(image, 2, 6));
}

TEST_CASE("a thick line is wider than a thin one and stays inside the image", "[image]") {
  ImageRGB thin(30, 30), thick(30, 30);
  draw_line(thin, 5, 15, 25, 15, kRed, 1);
  draw_line(thick, 5, 15, 25, 15, kRed, 3);
  CHECK(red_pixels(thin) == 21);
  CHECK(red_pixels(thick) > 2 * red_pixels(thin));
  CHECK(is_red(thick, 15, 14));
  CHECK(is_red(thick, 15, 16));
  CHECK_FALSE(is_red(thick, 15, 12));
}

TEST_CASE("lines leaving the image are clipped, not written past it", "[image]") {
  ImageRGB image(10, 10);
  draw_line(image, -20, 5, 40, 5, kRed, 3);
  CHECK(image.pixels.size() == 10u * 10u * 3u);
  CHECK(is_red(image, 0, 5));
  CHECK(is_red(image, 9, 5));
  ImageRGB empty;
  draw_line(empty, 0, 0, 5, 5, kRed, 1);
  CHECK(empty.empty());
}
