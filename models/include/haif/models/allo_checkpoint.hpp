#pragma once
// Allocentric-model checkpoints, the same archive layout as the egocentric ones (checkpoint.hpp)
// under their own kind tag, so that neither loader accepts the other's file.
#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "haif/models/allocentric_model.hpp"

namespace haif::models {

inline constexpr const char* kAlloCheckpointKind = "haif.allocentric_checkpoint.v1";

void save_allo_checkpoint(const std::string& path, AllocentricModel& model, torch::optim::Optimizer* optimizer,
                          int64_t step, const nlohmann::json& run);

struct AlloCheckpoint {
  AllocentricModel model{nullptr};
  int64_t step = 0;
  nlohmann::json run;
  bool has_optimizer = false;
  std::shared_ptr<torch::serialize::InputArchive> archive;
};

// Throws FormatError naming the file for anything that is not an allocentric checkpoint.
AlloCheckpoint load_allo_checkpoint(const std::string& path);
void restore_optimizer(const AlloCheckpoint& checkpoint, torch::optim::Optimizer& optimizer, const std::string& path);

}  // namespace haif::models
