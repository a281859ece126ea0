#include <opencv2/imgproc.hpp>

#include "haif/core/image.hpp"

namespace haif {

void draw_line(ImageRGB& image, int x0, int y0, int x1, int y1, const std::uint8_t colour[3], int thickness) {
  if (image.empty()) return;
  // A header over the image's own pixels: cv::line draws in place, no copy.
  cv::Mat view(image.height, image.width, CV_8UC3, image.pixels.data());
  cv::line(view, {x0, y0}, {x1, y1}, cv::Scalar(colour[0], colour[1], colour[2]), thickness, cv::LINE_8);
}

}  // namespace haif
