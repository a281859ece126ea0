#include "haif/models/torch_archive.hpp"

#include <algorithm>
#include <cstring>
#include <memory>
#include <regex>
#include <sstream>

#include <caffe2/serialize/inline_container.h>

#include "haif/core/error.hpp"

namespace haif::models {
namespace {

// Every line OutputArchive writes into a class record, as measured on the shipped weights and
// on training checkpoints with their Adam state.
bool declaration_line(const std::string& line) {
  static const std::string type = R"((Tensor|str|int|bool|float|Tuple\[float, float\]|__torch__(\.___torch_mangle_[0-9]+)?\.Module))";
  static const std::string name = R"([A-Za-z_][A-Za-z0-9_]*)";
  static const std::string key = R"([A-Za-z0-9_/.]+)";
  static const std::regex patterns[] = {
      std::regex(R"(class Module\(Module\):)"),
      std::regex(R"(  __(parameters|buffers)__ = \[("[A-Za-z0-9_/.]+", )*\])"),
      std::regex(R"(  __annotations__ = \[\])"),
      std::regex("  __annotations__\\[\"" + key + "\"\\] = " + type),
      std::regex("  " + name + " : " + type),
  };
  for (const std::regex& pattern : patterns) {
    if (std::regex_match(line, pattern)) return true;
  }
  return false;
}

bool is_class_record(const std::string& name) {
  const bool in_code = name.rfind("code/", 0) == 0;
  return in_code && name.size() > 3 && name.compare(name.size() - 3, 3, ".py") == 0;
}

// data.pkl, constants.pkl and the code records' .debug_pkl files.
bool is_pickle_record(const std::string& name) {
  return name.size() > 4 && (name.compare(name.size() - 4, 4, ".pkl") == 0 || name.compare(name.size() - 4, 4, "_pkl") == 0);
}

// The size of a little-endian length of `bytes` bytes at `at`.
std::uint64_t little_endian(const unsigned char* at, int bytes) {
  std::uint64_t value = 0;
  for (int i = bytes - 1; i >= 0; --i) value = (value << 8) | at[i];
  return value;
}

}  // namespace

void check_pickle_lengths(const char* data, std::size_t size, const std::string& what) {
  // Opcodes of pickle protocols 0-4 that the unpickler reads, by their argument: a fixed number of
  // bytes, a length of n bytes followed by that many bytes, or a line ending in '\n'.
  const auto* bytes = reinterpret_cast<const unsigned char*>(data);
  std::size_t at = 0;
  auto fail = [&](const char* why) { throw FormatError(what + ": not a readable pickle (" + why + ")"); };
  // Picklers number memo entries 0, 1, 2, ...; the unpickler sizes its memo table to the index it
  // is given, so an index far ahead would allocate gigabytes (fuzzing: 20 GB for a 69 kB shard).
  std::uint64_t memo_entries = 0;
  while (at < size) {
    const unsigned char op = bytes[at++];
    int fixed = 0, length_bytes = 0;
    bool line = false;
    switch (op) {
      case 'J': case 'j': case 'r': case 0x84: fixed = 4; break;       // BININT, LONG_BINGET, LONG_BINPUT, EXT4
      case 'K': case 'h': case 'q': case 0x80: case 0x82: fixed = 1; break;  // BININT1, BINGET, BINPUT, PROTO, EXT1
      case 'M': case 0x83: fixed = 2; break;                           // BININT2, EXT2
      case 'G': case 0x95: fixed = 8; break;                           // BINFLOAT, FRAME
      case 'U': case 'C': case 0x8a: case 0x8c: length_bytes = 1; break;  // SHORT_BINSTRING, SHORT_BINBYTES, LONG1, SHORT_BINUNICODE
      case 'T': case 'X': case 'B': case 0x8b: length_bytes = 4; break;   // BINSTRING, BINUNICODE, BINBYTES, LONG4
      case 0x8d: case 0x8e: case 0x96: length_bytes = 8; break;        // BINUNICODE8, BINBYTES8, BYTEARRAY8
      case 'F': case 'I': case 'L': case 'S': case 'V': case 'P': case 'g': case 'p': line = true; break;
      case 'c': case 'i':  // GLOBAL, INST: two lines
        for (int k = 0; k < 2; ++k) {
          while (at < size && bytes[at] != '\n') ++at;
          if (at++ >= size) fail("a line runs past the end");
        }
        continue;
      case '.': return;  // STOP: what follows is not read
      case 0x94: ++memo_entries; continue;  // MEMOIZE: the next index, implicitly
      default: break;    // no argument (or unknown: the unpickler rejects it itself)
    }
    if (line) {
      while (at < size && bytes[at] != '\n') ++at;
      if (at++ >= size) fail("a line runs past the end");
    } else if (fixed > 0) {
      if (size - at < static_cast<std::size_t>(fixed)) fail("an argument runs past the end");
      if (op == 'q' || op == 'r') {  // BINPUT, LONG_BINPUT
        const std::uint64_t index = little_endian(bytes + at, fixed);
        if (index > memo_entries) fail("a memo index skips ahead");
        if (index == memo_entries) ++memo_entries;
      }
      at += static_cast<std::size_t>(fixed);
    } else if (length_bytes > 0) {
      if (size - at < static_cast<std::size_t>(length_bytes)) fail("a length runs past the end");
      const std::uint64_t length = little_endian(bytes + at, length_bytes);
      at += static_cast<std::size_t>(length_bytes);
      if (length > size - at) fail("a length claims more bytes than the record holds");
      at += static_cast<std::size_t>(length);
    }
  }
}

std::size_t BoundedReader::read(std::uint64_t pos, void* buf, std::size_t n, const char* /*what*/) const {
  if (pos >= size_) return 0;
  const std::size_t available = std::min<std::size_t>(n, size_ - static_cast<std::size_t>(pos));
  std::memcpy(buf, data_ + pos, available);
  return available;
}

void check_archive_code(const std::string& bytes, const std::string& path) {
  constexpr std::size_t kMaxClassRecord = 64 << 10;  // haif's largest is under 2 kB
  std::unique_ptr<caffe2::serialize::PyTorchStreamReader> reader;
  try {
    reader = std::make_unique<caffe2::serialize::PyTorchStreamReader>(std::make_shared<BoundedReader>(bytes.data(), bytes.size()));
  } catch (const std::exception&) {
    throw FormatError(path + ": not a readable checkpoint (truncated or not a LibTorch archive)");
  }
  try {
    for (const std::string& name : reader->getAllRecords()) {
      if (is_pickle_record(name)) {
        const auto [data, size] = reader->getRecord(name);
        check_pickle_lengths(static_cast<const char*>(data.get()), size, path + " (" + name + ")");
        continue;
      }
      if (!is_class_record(name)) continue;
      const auto [data, size] = reader->getRecord(name);
      if (size > kMaxClassRecord) throw FormatError(path + ": not a haif checkpoint (record " + name + " is too large)");
      std::istringstream text(std::string(static_cast<const char*>(data.get()), size));
      std::string line;
      for (int number = 1; std::getline(text, line); ++number) {
        if (line.empty() || declaration_line(line)) continue;
        throw FormatError(path + ": not a haif checkpoint (record " + name + " line " + std::to_string(number) +
                          " is not a module declaration)");
      }
    }
  } catch (const FormatError&) {
    throw;
  } catch (const std::exception&) {
    throw FormatError(path + ": not a readable checkpoint (a damaged record)");
  }
}

}  // namespace haif::models
