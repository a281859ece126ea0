#include "terminal.hpp"

#include <cstdio>
#include <cstring>

#include <termios.h>
#include <unistd.h>

namespace haif::tools {

static_assert(sizeof(termios) <= 64, "termios larger than the saved buffer");

RawTerminal::RawTerminal() {
  if (!::isatty(STDIN_FILENO)) return;
  termios mode{};
  if (::tcgetattr(STDIN_FILENO, &mode) != 0) return;
  std::memcpy(saved_, &mode, sizeof mode);
  mode.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));
  mode.c_cc[VMIN] = 1;
  mode.c_cc[VTIME] = 0;
  active_ = ::tcsetattr(STDIN_FILENO, TCSANOW, &mode) == 0;
  if (active_) std::fputs("\x1b[?25l", stdout);  // hide the cursor
}

RawTerminal::~RawTerminal() {
  if (!active_) return;
  termios mode{};
  std::memcpy(&mode, saved_, sizeof mode);
  ::tcsetattr(STDIN_FILENO, TCSANOW, &mode);
  std::fputs("\x1b[?25h\n", stdout);
  std::fflush(stdout);
}

int read_key() {
  unsigned char c;
  if (::read(STDIN_FILENO, &c, 1) != 1) return -1;
  if (c != 0x1b) return c;
  unsigned char sequence[2];
  if (::read(STDIN_FILENO, &sequence[0], 1) != 1 || sequence[0] != '[') return 0x1b;
  if (::read(STDIN_FILENO, &sequence[1], 1) != 1) return 0x1b;
  switch (sequence[1]) {
    case 'A':
      return 'U';
    case 'B':
      return 'D';
    case 'C':
      return 'R';
    case 'D':
      return 'L';
    default:
      return 0;
  }
}

std::string half_block_image(const ImageRGB& image) {
  std::string out;
  char buffer[64];
  for (int y = 0; y < image.height; y += 2) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* top = image.pixel(x, y);
      const std::uint8_t* bottom = y + 1 < image.height ? image.pixel(x, y + 1) : top;
      std::snprintf(buffer, sizeof buffer, "\x1b[38;2;%d;%d;%dm\x1b[48;2;%d;%d;%dm\xe2\x96\x80", top[0], top[1], top[2], bottom[0],
                    bottom[1], bottom[2]);
      out += buffer;
    }
    out += "\x1b[0m\n";
  }
  return out;
}

}  // namespace haif::tools
