// A dataset shard (haif collect's shard-NNNNN.pt, a torch.save pickle), as training and the Python
// module's load_shard read it.
#include <vector>

#include "fuzz_support.hpp"
#include "haif/training/shard.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return haif::fuzz::run_reader("shard", [&] {
    const std::vector<char> bytes(reinterpret_cast<const char*>(data), reinterpret_cast<const char*>(data) + size);
    const haif::training::Sequence sequence = haif::training::decode_shard(bytes, "fuzz.pt");
    if (haif::training::decode_shard(haif::training::encode_shard(sequence), "again.pt").frames() != sequence.frames()) std::abort();
  });
}
