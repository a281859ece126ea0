// `haif collect`: generate a training dataset of behaviour-policy rollouts (training/collector.hpp).
#include <cstdio>

#include "../command_registry.hpp"
#include "../seed_check.hpp"
#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/stop.hpp"
#include "haif/training/collector.hpp"

namespace haif::tools {
namespace cmd_collect {

struct CollectOptions {
  std::string config_path;
  std::string out;
  int jobs = 0;
  int mazes_per_width = 0;
  int steps = 0;
  std::uint64_t first_maze_seed = 0;
  bool have_first_seed = false;
  bool quiet = false;
};

void run(const CollectOptions& options) {
  nlohmann::json section = nlohmann::json::object();
  if (!options.config_path.empty()) {
    nlohmann::json file = load_json_file(options.config_path);
    ConfigReader top(file, options.config_path);
    if (top.has("collect")) section = file["collect"];
    top.child("collect");
    top.finish();
  }
  if (options.mazes_per_width > 0) section["mazes_per_width"] = options.mazes_per_width;
  if (options.steps > 0) section["steps"] = options.steps;
  if (options.have_first_seed) section["first_maze_seed"] = options.first_maze_seed;
  const training::CollectConfig config = training::CollectConfig::from_json(section);
  const int jobs = options.jobs > 0 ? options.jobs : default_thread_count();
  install_stop_handlers();
  const auto result = training::collect_dataset(config, options.out, jobs, !options.quiet);
  std::printf("dataset:   %s (%d shards, %llu frames%s)\n", options.out.c_str(), config.shard_count(),
              static_cast<unsigned long long>(result.frames), config.held_out() ? ", held-out mazes" : "");
  std::printf("written:   %d shards in %.1f s (%d already complete), %.0f frames/s with %d jobs\n", result.shards_written,
              result.seconds, result.shards_skipped,
              static_cast<double>(result.shards_written) * (config.steps + 1) / std::max(result.seconds, 1e-9), jobs);
}

void setup(CLI::App& app) {
  auto options = std::make_shared<CollectOptions>();
  app.add_option("--config", options->config_path, "JSON file whose \"collect\" section sets the dataset (docs/DATASETS.md)");
  app.add_option("--out", options->out, "dataset folder (created; a rerun resumes it)")->required();
  app.add_option("--jobs", options->jobs, "worker threads (default: all cores)")->check(CLI::Range(1, 256));
  app.add_option("--mazes-per-width", options->mazes_per_width, "override collect.mazes_per_width")->check(CLI::Range(1, 100000));
  app.add_option("--steps", options->steps, "override collect.steps (actions per sequence)")->check(CLI::Range(1, 100000));
  app.add_option_function<std::uint64_t>("--first-maze-seed", [options](std::uint64_t seed) {
    options->first_maze_seed = seed;
    options->have_first_seed = true;
  }, "override collect.first_maze_seed (>= 100000: a held-out set)")->check(kSeedNumber);
  app.add_flag("--quiet", options->quiet, "no progress bar");
  app.callback([options] { run(*options); });
}

HAIF_REGISTER_COMMAND({{"collect"}, "Collect a dataset of behaviour-policy rollouts in generated mazes", setup});

}  // namespace cmd_collect
}  // namespace haif::tools
