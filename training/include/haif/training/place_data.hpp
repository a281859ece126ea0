#pragma once
// Place sequences for the allocentric model: walks of one room (room_walk, from inside it) or of a
// room and the corridors leaving it (place_walk, from a corridor start), with poses in the frame of
// the walk's first pose. They come from the collector (`haif collect`, docs/DATASETS.md), either read from a collected dataset or generated on
// the fly by the same collector code from fresh maze seeds, so that training never sees a maze
// twice.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "haif/core/rng.hpp"
#include "haif/training/collect_config.hpp"
#include "haif/training/place_stream_config.hpp"
#include "haif/training/shard.hpp"

namespace haif::training {

struct PlaceBatch {
  torch::Tensor images;  // [B, V, 3, 56, 56] float in [0, 1]
  torch::Tensor poses;   // [B, V, 3] long, place frame of view 0
};

// Views [start, start + views) of each sequence, re-expressed in the frame of view `start`.
PlaceBatch make_place_batch(const std::vector<const Sequence*>& sequences, const std::vector<int>& starts, int views);

// Generates place sequences; sequence `index` of a stream seeded `seed` is always the same.
class PlaceStream {
 public:
  PlaceStream(PlaceStreamConfig config, int views, bool validation);
  Sequence sequence(std::uint64_t seed, std::uint64_t index) const;
  PlaceBatch batch(std::uint64_t seed, std::uint64_t first_index, int rows) const;

 private:
  PlaceStreamConfig config_;
  std::vector<CollectConfig> collect_;  // one per walk of the config
  int views_;
  bool validation_;
};

}  // namespace haif::training
