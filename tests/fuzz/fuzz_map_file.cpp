// The text map format (env/map_file.hpp), as `haif render --map`, the aliasing suite and the cognitive
// map builder read it; an accepted map must also survive a round trip.
#include "fuzz_support.hpp"
#include "haif/env/map_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return haif::fuzz::run_reader("map file", [&] {
    const haif::env::Maze maze = haif::env::parse_map(haif::fuzz::text_of(data, size), "fuzz.map");
    const std::string text = haif::env::format_map(maze);
    if (haif::env::format_map(haif::env::parse_map(text, "again.map")) != text) std::abort();
  });
}
