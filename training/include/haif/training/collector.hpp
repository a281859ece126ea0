#pragma once
// `haif collect`: rolls the behaviour policies out in generated mazes and writes one shard per
// maze, in parallel, deterministically (shard i depends only on the config and i, never on the job
// count), resumably (a shard appears only once complete; a rerun skips finished shards), and ends
// with DIR/manifest.json (config, seeds, counts, sha256 of every shard).
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "haif/core/rng.hpp"
#include "haif/env/maze.hpp"
#include "haif/training/collect_config.hpp"
#include "haif/training/shard.hpp"

namespace haif::training {

inline constexpr const char* kManifestFormat = "haif-dataset 1";

// A uniformly drawn pose inside a uniformly drawn room (the start of a place sequence).
env::Pose draw_room_pose(const env::Maze& maze, Rng& rng);

// Rolls out shard `plan` of `config`.
Sequence collect_sequence(const CollectConfig& config, const ShardPlan& plan);

std::string shard_file_name(int index);  // "shard-00042.pt"

struct CollectResult {
  int shards_written = 0;
  int shards_skipped = 0;  // already complete from an earlier run
  std::uint64_t frames = 0;
  double seconds = 0.0;
};

// Throws ConfigError when `directory` holds a dataset of another config.
CollectResult collect_dataset(const CollectConfig& config, const std::string& directory, int jobs, bool progress = true);

// Reads and checks DIR/manifest.json; throws FormatError naming the problem.
nlohmann::json load_manifest(const std::string& directory);

}  // namespace haif::training
