#include "haif/training/ego_dataset.hpp"

#include <cstring>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/hash.hpp"
#include "haif/models/egocentric_model.hpp"
#include "haif/training/collector.hpp"

namespace haif::training {

SequenceDataset SequenceDataset::load(const std::string& directory, bool verify) {
  const nlohmann::json manifest = load_manifest(directory);
  std::vector<Sequence> sequences;
  for (const auto& entry : manifest["shards"]) {
    if (!entry.is_object() || !entry.contains("file")) throw FormatError(directory + "/manifest.json: a shard entry has no file");
    const std::string path = directory + "/" + entry["file"].get<std::string>();
    const std::string bytes = read_file(path);
    if (verify && entry.contains("sha256") && sha256_hex(bytes) != entry["sha256"].get<std::string>()) {
      throw FormatError(path + ": sha256 does not match the manifest (corrupt or replaced shard)");
    }
    sequences.push_back(decode_shard(std::vector<char>(bytes.begin(), bytes.end()), path));
  }
  if (sequences.empty()) throw FormatError(directory + ": the dataset has no shards");
  return SequenceDataset(std::move(sequences), sha256_file_hex(directory + "/manifest.json"));
}

SequenceDataset::SequenceDataset(std::vector<Sequence> sequences, std::string manifest_sha256)
    : sequences_(std::move(sequences)), manifest_sha256_(std::move(manifest_sha256)) {
  split(0);
}

void SequenceDataset::split(int validation_percent) {
  training_.clear();
  validation_.clear();
  for (int i = 0; i < static_cast<int>(sequences_.size()); ++i) {
    const Sequence& s = sequences_[static_cast<std::size_t>(i)];
    const std::uint64_t h = derive_seed(s.maze_seed, static_cast<std::uint64_t>(s.room_tiles));
    (static_cast<int>(h % 100) < validation_percent ? validation_ : training_).push_back(i);
  }
}

std::uint64_t SequenceDataset::frames() const {
  std::uint64_t n = 0;
  for (const auto& s : sequences_) n += static_cast<std::uint64_t>(s.frames());
  return n;
}

EgoBatch SequenceDataset::sample(const std::vector<int>& ids, int rows, int length, Rng& rng) const {
  if (ids.empty()) throw Error("dataset split is empty");
  std::vector<std::pair<int, int>> windows;
  for (int r = 0; r < rows; ++r) {
    const int id = ids[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(ids.size()) - 1))];
    const int frames = sequences_[static_cast<std::size_t>(id)].frames();
    if (frames < length) throw Error("sequences of " + std::to_string(frames) + " frames are shorter than windows of " + std::to_string(length));
    windows.emplace_back(id, static_cast<int>(rng.uniform_int(0, frames - length)));
  }
  return gather(windows, length);
}

EgoBatch SequenceDataset::window(int id, int start, int length) const { return gather({{id, start}}, length); }

EgoBatch SequenceDataset::gather(const std::vector<std::pair<int, int>>& windows, int length) const {
  const int64_t b = static_cast<int64_t>(windows.size()), l = length;
  torch::Tensor images = torch::empty({b, l, 56, 56, 3}, torch::kUInt8);
  torch::Tensor collisions = torch::empty({b, l});
  float* c = collisions.data_ptr<float>();
  std::vector<env::Action> actions;
  actions.reserve(static_cast<std::size_t>(b * l));
  std::uint8_t* pixels = images.data_ptr<std::uint8_t>();
  constexpr std::size_t kFrameBytes = 56 * 56 * 3;
  for (int64_t r = 0; r < b; ++r) {
    const auto [id, start] = windows[static_cast<std::size_t>(r)];
    const Sequence& s = sequences_[static_cast<std::size_t>(id)];
    std::memcpy(pixels + static_cast<std::size_t>(r * l) * kFrameBytes, s.images.data() + static_cast<std::size_t>(start) * kFrameBytes,
                static_cast<std::size_t>(l) * kFrameBytes);
    for (int64_t t = 0; t < l; ++t) {
      const auto frame = static_cast<std::size_t>(start + t);
      actions.push_back(static_cast<env::Action>(s.actions[frame]));
      c[r * l + t] = s.collisions[frame];
    }
  }
  EgoBatch batch;
  batch.images = images.to(torch::kFloat32).div_(255.0f).permute({0, 1, 4, 2, 3}).contiguous();
  batch.actions = models::encode_actions(actions).view({b, l, models::kEgoActionSize});
  batch.collisions = collisions;
  return batch;
}

}  // namespace haif::training
