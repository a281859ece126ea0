#pragma once
// An 8-bit RGB image, row-major, channels interleaved (the layout of the reference's numpy views).
#include <cstdint>
#include <vector>

namespace haif {

struct ImageRGB {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // height * width * 3

  ImageRGB() = default;
  ImageRGB(int width_px, int height_px, std::uint8_t fill = 0)
      : width(width_px), height(height_px), pixels(static_cast<std::size_t>(width_px) * height_px * 3, fill) {}

  std::uint8_t* pixel(int x, int y) { return pixels.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
  const std::uint8_t* pixel(int x, int y) const { return pixels.data() + (static_cast<std::size_t>(y) * width + x) * 3; }
  bool empty() const { return pixels.empty(); }
  bool operator==(const ImageRGB& other) const {
    return width == other.width && height == other.height && pixels == other.pixels;
  }
};

// Copies `source` into `target` with its top-left corner at (x, y); clips at the borders.
void blit(const ImageRGB& source, ImageRGB& target, int x, int y);

// Stacks images of equal width top to bottom.
ImageRGB stack_vertical(const std::vector<ImageRGB>& images);

// Places images of equal height left to right.
ImageRGB concat_horizontal(const std::vector<ImageRGB>& images);

// Nearest-neighbour scaling by an integer factor (for looking at 56x56 views).
ImageRGB upscale(const ImageRGB& image, int factor);

// A straight line from (x0, y0) to (x1, y1), both ends included, `thickness` pixels wide
// (OpenCV's cv::line, 8-connected); clips at the borders.
void draw_line(ImageRGB& image, int x0, int y0, int x1, int y1, const std::uint8_t colour[3], int thickness);

}  // namespace haif
