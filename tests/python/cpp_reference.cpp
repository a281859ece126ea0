// The C++ side of the Python tests: plays an episode with the C++ library and prints what the
// Python module must reproduce, or decodes a PNG for them (Debian's Python has no PNG reader).
//
//   haif_py_reference episode ROWS COLS ROOM_SIZE SEED MAX_STEPS ACTIONS   (MAX_STEPS 0: default)
//   haif_py_reference map-episode MAP_FILE ACTIONS
//     one line per step t = 0 (after reset) .. T: t sha256(rgb) sha256(symbolic) odometry x y
//     heading, motion forward turn, collision, reward (%.17g), done, true pose x y dir
//   haif_py_reference config ROWS COLS ROOM_SIZE      "ok", or the C++ error's message
//   haif_py_reference png FILE...                     per file: a "W H" line, then the raw RGB bytes
#include <cstdio>
#include <iostream>
#include <string>

#include "haif/core/error.hpp"
#include "haif/core/hash.hpp"
#include "haif/core/image_io.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/map_file.hpp"

using namespace haif;

namespace {

std::string hash(const std::uint8_t* bytes, std::size_t n) {
  return sha256_hex(std::string_view(reinterpret_cast<const char*>(bytes), n));
}

void print_step(const env::Environment& environment) {
  const env::Observation& o = environment.observation();
  const env::Pose& p = environment.ground_truth().pose;
  std::printf("%d %s %s %d %d %d %d %d %d %.17g %d %d %d %d\n", o.step, hash(o.rgb.data(), o.rgb.size()).c_str(),
              hash(o.symbolic.data(), o.symbolic.size()).c_str(), o.odometry.x, o.odometry.y, o.odometry.heading, o.motion.forward,
              o.motion.turn, o.collision ? 1 : 0, o.reward, o.done ? 1 : 0, p.x, p.y, p.dir);
}

void play(env::Maze maze, const std::string& actions) {
  env::Environment environment(std::move(maze));
  print_step(environment);
  for (char a : actions) {
    if (a < '0' || a > '3') throw UsageError(std::string("actions: expected digits 0..3, got '") + a + "'");
    environment.step(static_cast<env::Action>(a - '0'));
    print_step(environment);
  }
}

env::MazeConfig config(const char* rows, const char* cols, const char* room_size) {
  env::MazeConfig c;
  c.rooms_rows = std::stoi(rows);
  c.rooms_cols = std::stoi(cols);
  c.room_tiles = std::stoi(room_size);
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  try {
    if (mode == "episode" && argc == 8) {
      env::MazeConfig c = config(argv[2], argv[3], argv[4]);
      c.max_steps = std::stoi(argv[6]);
      c.validate();
      play(env::generate_maze(c, std::stoull(argv[5])), argv[7]);
    } else if (mode == "map-episode" && argc == 4) {
      play(env::load_map(argv[2]), argv[3]);
    } else if (mode == "config" && argc == 5) {
      config(argv[2], argv[3], argv[4]).validate();
      std::printf("ok\n");
    } else if (mode == "png" && argc >= 3) {
      // Many files in one call: starting this program (OpenCV) costs more than decoding one.
      for (int i = 2; i < argc; ++i) {
        const ImageRGB image = read_png(argv[i]);
        std::printf("%d %d\n", image.width, image.height);
        std::fwrite(image.pixels.data(), 1, image.pixels.size(), stdout);
      }
    } else {
      std::fprintf(stderr, "usage: haif_py_reference episode|map-episode|config|png ... (see the source)\n");
      return 2;
    }
  } catch (const haif::Error& e) {
    std::printf("%s\n", e.what());
    return mode == "config" ? 0 : 1;
  }
  return 0;
}
