#pragma once
// `haif train view`: the view reader (models/view_reader.hpp) on views generated on the fly. Each
// batch walks fresh training mazes at random, perturbs each walk's views at one of the config's
// levels (env/perturb; augmentation), and labels every cell with what the exact render showed:
// the environment's symbolic view, and the tile's clean floor colour. A dropped (black) frame's
// cells are labelled unseen. Checkpoints, metrics.jsonl, resume and the progress bar as `haif
// train ego` (docs/VIEW_READER.md).
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/models/view_reader_config.hpp"
#include "haif/training/run_options.hpp"
#include "haif/training/session_config.hpp"

namespace haif::training {

struct ViewTrainConfig : SessionConfig {
  std::vector<std::string> layouts = {"2x2", "3x3", "3x4", "4x4"};  // rooms, rows x columns
  std::vector<int> room_widths = {4, 5, 6, 7};
  // Each walk's perturbation, drawn uniformly (spec texts, docs/ROBUSTNESS.md); the validation
  // scores every one.
  std::vector<std::string> perturb = {"none", "mild", "moderate", "severe"};
  std::uint64_t first_maze_seed = 0;
  int mazes = 20000;           // training mazes: first_maze_seed .. + mazes
  int validation_mazes = 200;  // the next ones
  int views_per_walk = 8;
  int steps_between_views = 3;
  int max_burn_in = 40;  // random steps before a walk's first view
  double forward_probability = 0.6;

  ViewTrainConfig() : SessionConfig(/*steps=*/30000, /*checkpoint_every=*/250) { batch = 64; }
  void validate() const;
  static ViewTrainConfig from_json(const nlohmann::json& object, const std::string& where = "train");
  nlohmann::json to_json() const;
};

// Reads {"model", "train"} (both optional); unknown keys are errors.
void read_view_run_config(const nlohmann::json& file, const std::string& where, models::ViewReaderConfig& model, ViewTrainConfig& train);

RunResult train_view(const models::ViewReaderConfig& model, const ViewTrainConfig& train, const RunOptions& options);
// `haif train view`: the request's config file and overrides, then train_view.
RunResult train_view(const TrainRequest& request);

// Views and their labels, as the trainer draws them (the evaluation scores the same draws).
struct ViewBatch {
  std::vector<std::uint8_t> images;   // N x 56 x 56 x 3, perturbed
  std::vector<std::int64_t> labels;   // N x 7 x 7 (view row, column): view_reader_class
  std::vector<float> colours;         // N x 3 x 7 x 7 in [0, 1]: clean floor colour
  std::vector<int> level;             // N: index into config.perturb
  int size() const { return static_cast<int>(level.size()); }
};
// A perturbation text as a metric key suffix ("moderate,noise=32" -> "moderate_noise_32"): the
// trainer's validation terms and `haif eval view` name each level so.
std::string view_level_key(const std::string& perturb);

// `walks` walks of config.views_per_walk views, maze i drawn from [first_seed, first_seed + mazes),
// everything from `seed`. With `level` >= 0 every walk is perturbed at that level.
ViewBatch draw_view_batch(const ViewTrainConfig& config, std::uint64_t seed, std::uint64_t first_seed, int mazes, int walks, int level = -1);

}  // namespace haif::training
