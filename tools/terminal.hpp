#pragma once
// Terminal helpers for `haif play`: raw key input and 24-bit colour half-block drawing.
#include <string>

#include "haif/core/image.hpp"

namespace haif::tools {

// Puts a terminal stdin into raw mode for the object's lifetime (no-op when stdin is not a TTY).
class RawTerminal {
 public:
  RawTerminal();
  ~RawTerminal();
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;
  bool interactive() const { return active_; }

 private:
  bool active_ = false;
  unsigned char saved_[64] = {};
};

// Reads one key; arrow keys come back as 'U', 'D', 'L', 'R'. Returns -1 at end of input.
int read_key();

// Draws an image with "upper half block" characters: one text row per two pixel rows.
std::string half_block_image(const ImageRGB& image);

}  // namespace haif::tools
