#include "haif/core/image_io.hpp"
#include <cstring>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"

namespace haif {

void write_png(const std::string& path, const ImageRGB& image) {
  if (image.empty()) throw Error(path + ": refusing to write an empty image");
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<std::uint8_t> encoded;
  if (!cv::imencode(".png", bgr, encoded)) throw Error(path + ": PNG encoding failed");
  write_file_atomic(path, std::string(encoded.begin(), encoded.end()));
}

ImageRGB read_png(const std::string& path) {
  const std::string bytes = read_file(path);
  std::vector<std::uint8_t> buffer(bytes.begin(), bytes.end());
  cv::Mat bgr = cv::imdecode(buffer, cv::IMREAD_COLOR);
  if (bgr.empty()) throw FormatError(path + ": not a readable image");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  ImageRGB out(rgb.cols, rgb.rows);
  for (int y = 0; y < rgb.rows; ++y) std::memcpy(out.pixel(0, y), rgb.ptr(y), static_cast<std::size_t>(rgb.cols) * 3);
  return out;
}

}  // namespace haif
