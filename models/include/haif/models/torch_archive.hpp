#pragma once
// LibTorch archives (zip files of pickles and TorchScript) read defensively. Fuzzing found that
// LibTorch 1.13 trusts what it reads: torch::pickle_load's zip adapter copies whatever range it
// is asked for (a heap overflow on a crafted shard), and the TorchScript importer behind
// torch::load crashes on a crafted class record of a checkpoint, and the unpickler allocates
// whatever a length field claims. haif's own readers go through these guards first.
#include <cstddef>
#include <cstdint>
#include <string>

#include <caffe2/serialize/read_adapter_interface.h>

namespace haif::models {

// Bytes in memory for LibTorch's zip reader, never read past their end: a read beyond it comes
// back short, which the zip reader reports as a truncated archive. The bytes must outlive it.
class BoundedReader final : public caffe2::serialize::ReadAdapterInterface {
 public:
  BoundedReader(const char* data, std::size_t size) : data_(data), size_(size) {}
  std::size_t size() const override { return size_; }
  std::size_t read(std::uint64_t pos, void* buf, std::size_t n, const char* what = "") const override;

 private:
  const char* data_;
  std::size_t size_;
};

// Throws FormatError naming `path` unless `bytes` is a zip archive whose TorchScript records
// (code/*.py) hold only what torch::serialize::OutputArchive writes for haif's modules and
// optimizers: `class Module(Module):` with parameter, buffer and attribute declarations of
// plain types (Tensor, str, int, bool, float, Tuple[float, float], a nested Module).
// Also checks every pickle record as check_pickle_lengths does.
void check_archive_code(const std::string& bytes, const std::string& path);

// Throws FormatError naming `what` where a length field of the pickle `data` claims more bytes
// than follow it, or a memo index skips ahead of the entries stored so far: LibTorch's unpickler
// allocates (and zeroes) whatever a length or memo index says before it reads, so a crafted
// record could make it take gigabytes (both found by fuzzing shards).
void check_pickle_lengths(const char* data, std::size_t size, const std::string& what);

}  // namespace haif::models
