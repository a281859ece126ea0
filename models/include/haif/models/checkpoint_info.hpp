#pragma once
// A checkpoint's step and run record, for code that ships or describes checkpoints without
// running them (and without LibTorch's headers).
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace haif::models {

enum class ModelKind { egocentric, allocentric, view_reader };

struct CheckpointInfo {
  std::int64_t step = 0;
  nlohmann::json run;
};

// Loads `path` as a checkpoint of `kind`, with every check of load_checkpoint (FormatError
// naming the file), and returns its step and run record.
CheckpointInfo check_checkpoint(const std::string& path, ModelKind kind);

}  // namespace haif::models
