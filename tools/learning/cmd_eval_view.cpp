// `haif eval view`: the view reader's readings of views it never trained on, at every
// perturbation level of its run's config (training/view_evaluation.hpp).
#include <cstdio>

#include "../command_registry.hpp"
#include "../seed_check.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/hash.hpp"
#include "haif/models/checkpoint_info.hpp"
#include "haif/models/threads.hpp"
#include "haif/training/view_evaluation.hpp"

namespace haif::tools {
namespace cmd_eval_view {

struct EvalOptions {
  std::string checkpoint;
  std::string out_json;
  int threads = 1;
  bool json = false;
  training::ViewEvalConfig eval;
};

void run(const EvalOptions& options) {
  if (options.eval.first_maze_seed < 100000) {
    std::fprintf(stderr, "note: mazes below 100000 are training mazes; final numbers belong on held-out seeds (>= 100000)\n");
  }
  models::set_torch_threads(options.threads);
  const models::CheckpointInfo info = models::check_checkpoint(options.checkpoint, models::ModelKind::view_reader);
  // The run's own layouts, widths and levels: the reader is scored on the views it was trained for.
  const training::ViewTrainConfig config = training::ViewTrainConfig::from_json(info.run.at("train"), options.checkpoint + ": train");
  const models::ViewReader reader(options.checkpoint);
  const std::vector<training::ViewLevelScore> scores = training::evaluate_view_reader(reader, config, options.eval);
  nlohmann::json metrics = training::view_scores_json(scores);
  metrics["checkpoint"] = options.checkpoint;
  metrics["checkpoint_step"] = info.step;
  metrics["checkpoint_sha256"] = sha256_file_hex(options.checkpoint);  // what haif export checks
  metrics["protocol"] = {{"first_maze_seed", options.eval.first_maze_seed}, {"mazes", options.eval.mazes}, {"walks", options.eval.walks},
                         {"views_per_walk", config.views_per_walk}, {"seed", options.eval.seed}, {"layouts", config.layouts},
                         {"room_widths", config.room_widths}, {"perturb", config.perturb}};
  if (!options.out_json.empty()) write_file_atomic(options.out_json, metrics.dump(2) + "\n");
  if (options.json) {
    std::printf("%s\n", metrics.dump().c_str());
    return;
  }
  std::printf("view reader on %d walks x %d views per level (mazes %llu..%llu)\n", options.eval.walks, config.views_per_walk,
              static_cast<unsigned long long>(options.eval.first_maze_seed),
              static_cast<unsigned long long>(options.eval.first_maze_seed + static_cast<std::uint64_t>(options.eval.mazes) - 1));
  std::printf(" %-22s %9s %9s %12s %10s %10s %8s\n", "perturbation", "cells", "shown", "wall as open", "colour err", "colour off", "unsure");
  for (const training::ViewLevelScore& s : scores) {
    auto pct = [](std::int64_t a, std::int64_t b) { return b > 0 ? 100.0 * static_cast<double>(a) / static_cast<double>(b) : 0.0; };
    std::printf(" %-22s %8.2f%% %8.2f%% %11.3f%% %10.2f %9.3f%% %7.2f%%\n", s.perturb.c_str(), pct(s.right, s.cells), pct(s.shown_right, s.shown),
                pct(s.walls_read_open, s.walls), s.floors > 0 ? s.colour_error / static_cast<double>(s.floors) : 0.0, pct(s.colours_off, s.floors),
                pct(s.unsure, s.cells));
  }
}

void setup(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  app.add_option("--checkpoint", options->checkpoint, "view-reader checkpoint (weights/view.pt, RUN/final.pt, RUN/checkpoint.pt)")->required();
  app.add_option("--first-maze-seed", options->eval.first_maze_seed, "first maze seed (>= 100000: held out)")->capture_default_str()->check(kSeedNumber);
  app.add_option("--mazes", options->eval.mazes, "mazes the walks are drawn from")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--walks", options->eval.walks, "walks per perturbation level")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--seed", options->eval.seed, "walk and perturbation randomness")->capture_default_str()->check(kSeedNumber);
  app.add_option("--out", options->out_json, "also write the metrics to this JSON file");
  app.add_option("--threads", options->threads, "LibTorch threads")->check(CLI::Range(1, 256))->capture_default_str();
  app.add_flag("--json", options->json, "print one JSON object");
  app.callback([options] { run(*options); });
}

HAIF_REGISTER_COMMAND({{"eval", "view"}, "Score a view-reader checkpoint: cells named right, per perturbation level", setup});

}  // namespace cmd_eval_view
}  // namespace haif::tools
