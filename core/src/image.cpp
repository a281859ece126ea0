#include "haif/core/image.hpp"

#include <algorithm>
#include <cstring>

#include "haif/core/error.hpp"

namespace haif {

void blit(const ImageRGB& source, ImageRGB& target, int x, int y) {
  const int x0 = std::max(0, x), x1 = std::min(target.width, x + source.width);
  if (x1 <= x0) return;
  for (int row = std::max(0, y); row < std::min(target.height, y + source.height); ++row) {
    std::memcpy(target.pixel(x0, row), source.pixel(x0 - x, row - y), static_cast<std::size_t>(x1 - x0) * 3);
  }
}

ImageRGB stack_vertical(const std::vector<ImageRGB>& images) {
  if (images.empty()) return {};
  int height = 0;
  for (const auto& image : images) {
    if (image.width != images.front().width) throw Error("stack_vertical: images differ in width");
    height += image.height;
  }
  ImageRGB out(images.front().width, height);
  int y = 0;
  for (const auto& image : images) {
    blit(image, out, 0, y);
    y += image.height;
  }
  return out;
}

ImageRGB concat_horizontal(const std::vector<ImageRGB>& images) {
  if (images.empty()) return {};
  int width = 0;
  for (const auto& image : images) {
    if (image.height != images.front().height) throw Error("concat_horizontal: images differ in height");
    width += image.width;
  }
  ImageRGB out(width, images.front().height);
  int x = 0;
  for (const auto& image : images) {
    blit(image, out, x, 0);
    x += image.width;
  }
  return out;
}

ImageRGB upscale(const ImageRGB& image, int factor) {
  if (factor < 1) throw Error("upscale: factor must be >= 1");
  ImageRGB out(image.width * factor, image.height * factor);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) std::memcpy(out.pixel(x, y), image.pixel(x / factor, y / factor), 3);
  return out;
}

}  // namespace haif
