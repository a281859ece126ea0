// A model checkpoint (weights/ego.pt, a run's checkpoint.pt), as haif eval ego, the trainers'
// resume and the haif agent load it.
#include <unistd.h>

#include <filesystem>

#include "fuzz_support.hpp"
#include "haif/core/files.hpp"
#include "haif/models/checkpoint.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = [] {
    const std::string d = std::filesystem::temp_directory_path().string() + "/haif-fuzz-checkpoint-" + std::to_string(::getpid());
    std::filesystem::create_directories(d);
    return d + "/checkpoint.pt";
  }();
  haif::write_file_atomic(path, haif::fuzz::text_of(data, size));
  return haif::fuzz::run_reader("checkpoint", [&] { haif::models::load_checkpoint<haif::models::EgocentricModel>(path); });
}
