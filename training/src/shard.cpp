#include "haif/training/shard.hpp"

#include <fstream>
#include <iterator>

#include <caffe2/serialize/inline_container.h>
#include <torch/csrc/jit/serialization/import_read.h>
#include <torch/torch.h>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/models/torch_archive.hpp"

namespace haif::training {
namespace {

// A view, not a copy: the tensors only live while the sequence is being pickled.
template <class T>
torch::Tensor to_tensor(const std::vector<T>& values, std::vector<int64_t> shape, torch::ScalarType type) {
  return torch::from_blob(const_cast<T*>(values.data()), shape, torch::TensorOptions().dtype(type));
}

template <class T>
std::vector<T> from_tensor(const torch::Tensor& t, torch::ScalarType type, std::vector<int64_t> shape, const std::string& key,
                           const std::string& source) {
  if (t.scalar_type() != type || t.sizes() != torch::IntArrayRef(shape)) {
    throw FormatError(source + ": '" + key + "' has shape " + c10::str(t.sizes()) + " of type " + std::string(c10::toString(t.scalar_type())) +
                      ", expected " + c10::str(torch::IntArrayRef(shape)) + " of " + std::string(c10::toString(type)));
  }
  const torch::Tensor c = t.contiguous();
  return std::vector<T>(c.data_ptr<T>(), c.data_ptr<T>() + c.numel());
}

// LibTorch builds a tensor from the sizes, strides and offset its pickle states, without
// checking them against the storage it read: a crafted shard's tensor can claim more bytes than
// its storage holds (fuzzing: a 64 kB read past a 300-byte buffer).
bool within_storage(const torch::Tensor& t) {
  if (t.numel() == 0) return true;
  if (!t.has_storage() || t.storage_offset() < 0) return false;
  std::int64_t last = t.storage_offset();
  for (int64_t d = 0; d < t.dim(); ++d) {
    if (t.stride(d) < 0) return false;
    last += (t.size(d) - 1) * t.stride(d);
  }
  return (last + 1) * static_cast<std::int64_t>(t.element_size()) <= static_cast<std::int64_t>(t.storage().nbytes());
}

// torch::pickle_load of a zip archive (what pickle_save and torch.save write), less its overflow:
// the archive is read through models::BoundedReader (tests/fuzz/regressions/shard/).
c10::IValue load_pickle(const std::vector<char>& bytes) {
  caffe2::serialize::PyTorchStreamReader reader(std::make_shared<models::BoundedReader>(bytes.data(), bytes.size()));
  const auto [data, size] = reader.getRecord("data.pkl");
  models::check_pickle_lengths(static_cast<const char*>(data.get()), size, "data.pkl");
  return torch::jit::readArchiveAndTensors("data", /*pickle_prefix=*/"", /*tensor_prefix=*/"", c10::nullopt, c10::nullopt,
                                           c10::nullopt, reader);
}

}  // namespace

std::vector<char> encode_shard(const Sequence& s) {
  const int64_t t = s.frames();
  c10::Dict<std::string, torch::Tensor> dict;
  dict.insert("format", torch::tensor({1}, torch::kInt64));
  dict.insert("image", to_tensor(s.images, {t, 56, 56, 3}, torch::kUInt8));
  dict.insert("action", to_tensor(s.actions, {t}, torch::kUInt8));
  dict.insert("collision", to_tensor(s.collisions, {t}, torch::kUInt8));
  dict.insert("odometry", to_tensor(s.odometry, {t, 3}, torch::kInt16));
  dict.insert("pose", to_tensor(s.poses, {t, 3}, torch::kInt16));
  dict.insert("room", to_tensor(s.rooms, {t}, torch::kInt16));
  dict.insert("room_tiles", torch::tensor({static_cast<int64_t>(s.room_tiles)}, torch::kInt64));
  dict.insert("maze_seed", torch::tensor({static_cast<int64_t>(s.maze_seed)}, torch::kInt64));
  dict.insert("policy", torch::tensor({static_cast<int64_t>(s.policy)}, torch::kInt64));
  return torch::pickle_save(c10::IValue(dict));
}

Sequence decode_shard(const std::vector<char>& bytes, const std::string& source) {
  c10::IValue value;
  try {
    value = load_pickle(bytes);
  } catch (const std::exception&) {
    throw FormatError(source + ": not a haif dataset shard (unreadable or truncated torch pickle)");
  }
  if (!value.isGenericDict()) throw FormatError(source + ": not a haif dataset shard (expected a dict of tensors)");
  const auto dict = value.toGenericDict();
  auto get = [&](const char* key) {
    const auto it = dict.find(c10::IValue(std::string(key)));
    if (it == dict.end() || !it->value().isTensor()) throw FormatError(source + ": not a haif dataset shard (no tensor '" + key + "')");
    const torch::Tensor t = it->value().toTensor();
    if (!within_storage(t)) throw FormatError(source + ": not a haif dataset shard (tensor '" + key + "' claims more bytes than it holds)");
    return t;
  };
  auto scalar = [&](const char* key) {
    const torch::Tensor t = get(key);
    if (t.numel() != 1) throw FormatError(source + ": not a haif dataset shard ('" + key + "' is not one number)");
    return t.item<int64_t>();
  };
  if (scalar("format") != 1) throw FormatError(source + ": unsupported shard format version");
  Sequence s;
  const int64_t t = get("action").numel();
  if (t < 1) throw FormatError(source + ": empty sequence");
  s.images = from_tensor<std::uint8_t>(get("image"), torch::kUInt8, {t, 56, 56, 3}, "image", source);
  s.actions = from_tensor<std::uint8_t>(get("action"), torch::kUInt8, {t}, "action", source);
  s.collisions = from_tensor<std::uint8_t>(get("collision"), torch::kUInt8, {t}, "collision", source);
  s.odometry = from_tensor<std::int16_t>(get("odometry"), torch::kInt16, {t, 3}, "odometry", source);
  s.poses = from_tensor<std::int16_t>(get("pose"), torch::kInt16, {t, 3}, "pose", source);
  s.rooms = from_tensor<std::int16_t>(get("room"), torch::kInt16, {t}, "room", source);
  s.room_tiles = static_cast<int>(scalar("room_tiles"));
  s.maze_seed = static_cast<std::uint64_t>(scalar("maze_seed"));
  s.policy = static_cast<int>(scalar("policy"));
  for (std::uint8_t a : s.actions)
    if (a > 3) throw FormatError(source + ": action value " + std::to_string(a) + " out of range");
  return s;
}

Sequence load_shard(const std::string& path) {
  const std::string text = read_file(path);
  return decode_shard(std::vector<char>(text.begin(), text.end()), path);
}

}  // namespace haif::training
