// `haif eval ego`: open-loop imagination quality of an egocentric checkpoint on a dataset.
#include <cstdio>

#include <torch/torch.h>

#include "../command_registry.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/hash.hpp"
#include "haif/core/image_io.hpp"
#include "haif/models/checkpoint.hpp"
#include "haif/training/ego_evaluation.hpp"

namespace haif::tools {
namespace cmd_eval_ego {

struct EvalOptions {
  std::string checkpoint;
  std::string data;
  std::string out_json;
  std::string strip;
  int threads = 0;
  bool json = false;
  training::EgoEvalOptions eval;
};

void run(const EvalOptions& options) {
  torch::set_num_threads(options.threads > 0 ? options.threads : default_thread_count());
  models::EgoCheckpoint checkpoint = models::load_checkpoint<models::EgocentricModel>(options.checkpoint);
  const training::SequenceDataset data = training::SequenceDataset::load(options.data);
  training::EgoEvaluation result = training::evaluate_ego(checkpoint.model, data, options.eval);
  result.metrics["checkpoint"] = options.checkpoint;
  result.metrics["checkpoint_step"] = checkpoint.step;
  result.metrics["checkpoint_sha256"] = sha256_file_hex(options.checkpoint);  // what haif export checks
  result.metrics["data"] = options.data;
  result.metrics["data_manifest_sha256"] = data.manifest_sha256();
  if (!options.out_json.empty()) write_file_atomic(options.out_json, result.metrics.dump(2) + "\n");
  if (!options.strip.empty()) write_png(options.strip, upscale(result.strip, 2));
  if (options.json) {
    std::printf("%s\n", result.metrics.dump().c_str());
    return;
  }
  const auto& m = result.metrics;
  std::printf("%zu windows: %d real frames filtered, then %d imagined from the prior under the real actions\n",
              m["windows"].get<std::size_t>(), options.eval.context, options.eval.horizon);
  // A rate with an empty denominator is null in the metrics and printed as such.
  const auto cell = [&m](const std::string& key, int width, int decimals) {
    char text[32];
    if (m[key].is_null()) {
      std::snprintf(text, sizeof text, "%*s", width, "null");
    } else {
      std::snprintf(text, sizeof text, "%*.*f", width, decimals, m[key].get<double>());
    }
    return std::string(text);
  };
  std::printf("  k  collision BA  precision  recall   MSE      copy-last  ratio\n");
  for (int k = 1; k <= options.eval.horizon; ++k) {
    const std::string s = std::to_string(k);
    std::printf(" %2d  %s  %s  %s   %s  %s    %s\n", k, cell("collision_balanced_accuracy_" + s, 11, 4).c_str(),
                cell("collision_precision_" + s, 9, 4).c_str(), cell("collision_recall_" + s, 6, 4).c_str(), cell("mse_" + s, 7, 5).c_str(),
                cell("mse_copy_last_" + s, 7, 5).c_str(), cell("mse_ratio_" + s, 5, 3).c_str());
  }
}

void setup(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  app.add_option("--checkpoint", options->checkpoint, "egocentric checkpoint (weights/ego.pt, RUN/final.pt, RUN/checkpoint.pt)")->required();
  app.add_option("--data", options->data, "dataset folder (use held-out mazes: haif collect --first-maze-seed 100000)")->required();
  app.add_option("--context", options->eval.context, "real frames filtered before imagining")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--horizon", options->eval.horizon, "steps imagined ahead")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--out", options->out_json, "also write the metrics to this JSON file");
  app.add_option("--strip", options->strip, "write a PNG of real (top) vs imagined (bottom) frames");
  app.add_option("--threads", options->threads, "LibTorch threads (default: all cores)")->check(CLI::Range(1, 256));
  app.add_flag("--json", options->json, "print one JSON object");
  app.callback([options] { run(*options); });
}

HAIF_REGISTER_COMMAND({{"eval", "ego"}, "Score an egocentric checkpoint's imagination and collision prediction", setup});

}  // namespace cmd_eval_ego
}  // namespace haif::tools
