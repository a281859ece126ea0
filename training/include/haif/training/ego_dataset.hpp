#pragma once
// A collected dataset in memory, split by maze into training and validation, served as batches of
// fixed-length windows for the egocentric model.
#include <cstdint>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "haif/core/rng.hpp"
#include "haif/training/shard.hpp"

namespace haif::training {

struct EgoBatch {
  torch::Tensor actions;     // [B, L, 3] float one-hot [F, R, L]
  torch::Tensor images;      // [B, L, 3, 56, 56] float in [0, 1]
  torch::Tensor collisions;  // [B, L] float 0/1
};

class SequenceDataset {
 public:
  // Loads DIR/manifest.json and every shard it lists; with `verify`, checks each shard's sha256.
  // Throws FormatError naming the bad file.
  static SequenceDataset load(const std::string& directory, bool verify = true);
  explicit SequenceDataset(std::vector<Sequence> sequences, std::string manifest_sha256 = "");

  // A maze goes to validation when a hash of (width, seed) falls under `percent`: the same maze
  // lands in the same split in every dataset, whatever the shard order.
  void split(int validation_percent);
  const std::vector<int>& training() const { return training_; }
  const std::vector<int>& validation() const { return validation_; }
  const std::vector<Sequence>& sequences() const { return sequences_; }
  const std::string& manifest_sha256() const { return manifest_sha256_; }
  std::uint64_t frames() const;

  // `rows` windows of `length` frames from the given sequence ids, uniformly.
  EgoBatch sample(const std::vector<int>& ids, int rows, int length, Rng& rng) const;
  // The window [start, start + length) of sequence `id`, as a batch of one.
  EgoBatch window(int id, int start, int length) const;

 private:
  EgoBatch gather(const std::vector<std::pair<int, int>>& windows, int length) const;

  std::vector<Sequence> sequences_;
  std::vector<int> training_, validation_;
  std::string manifest_sha256_;
};

}  // namespace haif::training
