#pragma once
// One collected sequence on disk: a `torch.save`-compatible pickle of a dict of tensors
// (docs/DATASETS.md gives the schema; Python reads it with `torch.load(path)`).
// This header stays free of LibTorch so that callers which only collect need not parse it.
#include <cstdint>
#include <string>
#include <vector>

#include "haif/env/types.hpp"

namespace haif::training {

// A sequence of T frames; frame 0 is the reset view with action NoOp.
struct Sequence {
  int room_tiles = 0;
  std::uint64_t maze_seed = 0;
  int policy = 0;                    // BehaviourKind
  std::vector<std::uint8_t> images;  // T x 56 x 56 x 3, the environment's layout
  std::vector<std::uint8_t> actions; // T, env::Action values
  std::vector<std::uint8_t> collisions;
  std::vector<std::int16_t> odometry;  // T x 3 (x, y, heading)
  std::vector<std::int16_t> poses;     // T x 3 true (x, y, dir)
  std::vector<std::int16_t> rooms;     // T, -1 outside rooms
  int frames() const { return static_cast<int>(actions.size()); }
};

// Serialised bytes of a shard (what write_file_atomic stores).
std::vector<char> encode_shard(const Sequence& sequence);
// Throws FormatError naming `source` for anything that is not a complete shard.
Sequence decode_shard(const std::vector<char>& bytes, const std::string& source);
Sequence load_shard(const std::string& path);

}  // namespace haif::training
