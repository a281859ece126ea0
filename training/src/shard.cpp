#include "haif/training/shard.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>

#include <caffe2/serialize/inline_container.h>
#include <torch/csrc/jit/serialization/unpickler.h>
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

// The bytes each tensor storage of a shard really holds, by its data pointer: LibTorch sizes a
// storage by the element count its pickle states, not by the record it read, and builds tensors
// from the sizes and strides the pickle states (fuzzing: a 64 kB read from an 8-byte record).
using RecordSizes = std::map<const void*, std::size_t>;

bool within_storage(const torch::Tensor& t, const RecordSizes& records) {
  if (t.numel() == 0) return true;
  if (!t.has_storage() || t.storage_offset() < 0) return false;
  const auto record = records.find(t.storage().data());
  if (record == records.end()) return false;
  std::int64_t last = t.storage_offset();
  for (int64_t d = 0; d < t.dim(); ++d) {
    if (t.stride(d) < 0) return false;
    last += (t.size(d) - 1) * t.stride(d);
  }
  const auto needed = static_cast<std::uint64_t>(last + 1) * static_cast<std::uint64_t>(t.element_size());
  return needed <= record->second && needed <= t.storage().nbytes();
}

// torch::pickle_load of a zip archive (what pickle_save and torch.save write), less its faults:
// the archive is read through models::BoundedReader and its pickle checked first
// (tests/fuzz/regressions/shard/), and the size of every storage record is kept for
// within_storage. The rest is what torch::jit::readArchiveAndTensors does.
c10::IValue load_pickle(const std::vector<char>& bytes, RecordSizes& records) {
  caffe2::serialize::PyTorchStreamReader reader(std::make_shared<models::BoundedReader>(bytes.data(), bytes.size()));
  const auto [data, size] = reader.getRecord("data.pkl");
  const char* pickle = static_cast<const char*>(data.get());
  models::check_pickle_lengths(pickle, size, "data.pkl");
  std::size_t read_so_far = 0;
  auto read = [&, size = size](char* buffer, std::size_t length) -> std::size_t {
    const std::size_t n = std::min(length, size - read_so_far);
    std::memcpy(buffer, pickle + read_so_far, n);
    read_so_far += n;
    return n;
  };
  auto read_record = [&](const std::string& name) {
    auto [record, record_size] = reader.getRecord("data/" + name);
    records[record.get()] = record_size;
    return std::move(record);
  };
  torch::jit::Unpickler unpickler(read, nullptr, nullptr, read_record, c10::nullopt);
  unpickler.set_version(reader.version());
  return unpickler.parse_ivalue();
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
  RecordSizes records;
  try {
    value = load_pickle(bytes, records);
  } catch (const std::exception&) {
    throw FormatError(source + ": not a haif dataset shard (unreadable or truncated torch pickle)");
  }
  if (!value.isGenericDict()) throw FormatError(source + ": not a haif dataset shard (expected a dict of tensors)");
  const auto dict = value.toGenericDict();
  auto get = [&](const char* key) {
    const auto it = dict.find(c10::IValue(std::string(key)));
    if (it == dict.end() || !it->value().isTensor()) throw FormatError(source + ": not a haif dataset shard (no tensor '" + key + "')");
    const torch::Tensor t = it->value().toTensor();
    if (!within_storage(t, records)) throw FormatError(source + ": not a haif dataset shard (tensor '" + key + "' claims more bytes than it holds)");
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
