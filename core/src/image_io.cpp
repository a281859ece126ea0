#include "haif/core/image_io.hpp"

#include <cstring>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "media/module.hpp"

namespace haif {

void write_png(const std::string& path, const ImageRGB& image) {
  if (image.empty()) throw Error(path + ": refusing to write an empty image");
  std::vector<std::uint8_t> encoded;
  if (!media::backend().encode_png(image.pixels.data(), image.width, image.height, &encoded)) throw Error(path + ": PNG encoding failed");
  write_file_atomic(path, std::string(encoded.begin(), encoded.end()));
}

ImageRGB read_png(const std::string& path) {
  const std::string bytes = read_file(path);
  std::vector<std::uint8_t> pixels;
  int width = 0, height = 0;
  if (!media::backend().decode_image(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), &pixels, &width, &height)) {
    throw FormatError(path + ": not a readable image");
  }
  ImageRGB out(width, height);
  std::memcpy(out.pixels.data(), pixels.data(), pixels.size());
  return out;
}

}  // namespace haif
