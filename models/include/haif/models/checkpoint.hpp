#pragma once
// Egocentric-model checkpoints: one LibTorch archive holding a kind tag, the model config, the
// training step, the run's JSON record, the weights and (optionally) the optimizer state.
// Written atomically; every way a file can be wrong (missing, truncated, another kind, another
// architecture) is a FormatError naming the file.
#include <cstdint>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "haif/models/egocentric_model.hpp"

namespace haif::models {

inline constexpr const char* kEgoCheckpointKind = "haif.egocentric_checkpoint.v1";

void save_ego_checkpoint(const std::string& path, EgocentricModel& model, torch::optim::Optimizer* optimizer,
                         int64_t step, const nlohmann::json& run);

struct EgoCheckpoint {
  EgocentricModel model{nullptr};
  int64_t step = 0;
  nlohmann::json run;  // whatever the trainer recorded (config, data, metrics)
  bool has_optimizer = false;
  std::shared_ptr<torch::serialize::InputArchive> archive;  // for restore_optimizer
};

EgoCheckpoint load_ego_checkpoint(const std::string& path);
// Loads the saved optimizer state into `optimizer`, built over the checkpoint's model.
void restore_optimizer(const EgoCheckpoint& checkpoint, torch::optim::Optimizer& optimizer, const std::string& path);

// First line of a (LibTorch, multi-line) exception message, capped, for one-line errors.
std::string first_line(const std::string& text);

}  // namespace haif::models
