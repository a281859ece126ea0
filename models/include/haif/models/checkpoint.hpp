#pragma once
// Model checkpoints: one LibTorch archive holding a kind tag, the model config, the training
// step, the run's JSON record, the weights and (optionally) the optimizer state. Each model type
// has its own kind tag, so that no loader accepts another model's file. Written atomically; every
// way a file can be wrong (missing, truncated, another kind, another architecture) is a
// FormatError naming the file. Instantiated for EgocentricModel, AllocentricModel and ViewReaderModel.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>
#include <torch/torch.h>

#include "haif/models/allocentric_model.hpp"
#include "haif/models/egocentric_model.hpp"
#include "haif/models/view_reader_model.hpp"

namespace haif::models {

template <typename Model>
struct Checkpoint {
  Model model{nullptr};
  int64_t step = 0;
  nlohmann::json run;  // whatever the trainer recorded (config, data, metrics)
  bool has_optimizer = false;
  std::shared_ptr<torch::serialize::InputArchive> archive;  // for restore_optimizer
};

using EgoCheckpoint = Checkpoint<EgocentricModel>;
using AlloCheckpoint = Checkpoint<AllocentricModel>;

template <typename Model>
void save_checkpoint(const std::string& path, Model& model, torch::optim::Optimizer* optimizer, int64_t step,
                     const nlohmann::json& run);

template <typename Model>
Checkpoint<Model> load_checkpoint(const std::string& path);

// Loads the saved optimizer state into `optimizer`, built over the checkpoint's model.
template <typename Model>
void restore_optimizer(const Checkpoint<Model>& checkpoint, torch::optim::Optimizer& optimizer, const std::string& path);

#define HAIF_DECLARE_CHECKPOINT(Model)                                                                                   \
  extern template void save_checkpoint<Model>(const std::string&, Model&, torch::optim::Optimizer*, int64_t,             \
                                              const nlohmann::json&);                                                    \
  extern template Checkpoint<Model> load_checkpoint<Model>(const std::string&);                                          \
  extern template void restore_optimizer<Model>(const Checkpoint<Model>&, torch::optim::Optimizer&, const std::string&);
HAIF_DECLARE_CHECKPOINT(EgocentricModel)
HAIF_DECLARE_CHECKPOINT(AllocentricModel)
HAIF_DECLARE_CHECKPOINT(ViewReaderModel)
#undef HAIF_DECLARE_CHECKPOINT

// First line of a (LibTorch, multi-line) exception message, capped, for one-line errors.
std::string first_line(const std::string& text);

// The entries every haif archive holds, world models' and RL policies' alike.
struct OpenedArchive {
  std::shared_ptr<torch::serialize::InputArchive> archive;
  int64_t step = 0;
  bool has_optimizer = false;
  nlohmann::json run;
};

// Opens a haif archive with every guard: the file read, its records checked (check_archive_code:
// LibTorch's importer crashes on some crafted ones), LibTorch's loader, then "haif_kind" checked
// against `kind`, and the step, optimizer flag and run record read. `read_rest` reads what the
// caller needs next. Any failure is a FormatError naming `path`: "not a readable checkpoint",
// "a \"K\" file, not WHAT", or "not WHAT (the reason)".
OpenedArchive open_haif_archive(const std::string& path, const std::string& kind, const std::string& what,
                                const std::function<void(torch::serialize::InputArchive&)>& read_rest);
// A string entry of an archive; Error when the entry is not a string.
std::string read_archive_string(torch::serialize::InputArchive& archive, const char* key);

}  // namespace haif::models
