#pragma once
// PNG input and output through OpenCV (which works in BGR: the conversion happens here only).
#include <string>

#include "haif/core/image.hpp"

namespace haif {

// Writes atomically (temporary file, then rename); throws Error on failure.
void write_png(const std::string& path, const ImageRGB& image);
// Throws FormatError when the file is missing or not an image.
ImageRGB read_png(const std::string& path);

}  // namespace haif
