// `haif bench ego`: training throughput and imagination latency of the egocentric model, on 1 and
// 2 threads, for the reference architecture and the shipped (tile) one, side by side in one run.
#include <chrono>
#include <cstdio>

#include <torch/torch.h>

#include "../command_registry.hpp"
#include "haif/core/error.hpp"
#include "haif/models/checkpoint.hpp"
#include "haif/models/ego_imagination.hpp"
#include "haif/models/egocentric_model.hpp"

namespace haif::tools {
namespace cmd_bench_ego {

using Clock = std::chrono::steady_clock;

struct BenchOptions {
  std::string checkpoint;  // empty: a freshly initialised model of each architecture
  bool json = false;
  int train_steps = 5;
  int repeats = 5;
};

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double training_windows_per_second(const models::EgoModelConfig& config, int steps) {
  torch::manual_seed(0);
  models::EgocentricModel model(config);
  torch::optim::Adam optimizer(model->parameters(), torch::optim::AdamOptions(1e-3));
  const torch::Tensor images = torch::rand({32, 20, 3, 56, 56});
  const torch::Tensor actions = torch::zeros({32, 20, 3}).index_fill_(2, torch::tensor({0}), 1.0);
  const torch::Tensor collisions = torch::zeros({32, 20});
  auto step = [&] {
    optimizer.zero_grad();
    const auto out = model->observe(actions, images);
    models::ego_loss(model, out, images, collisions, {}).total.backward();
    optimizer.step();
  };
  step();  // warm-up: first-call allocations
  const auto start = Clock::now();
  for (int i = 0; i < steps; ++i) step();
  return 32.0 * steps / seconds_since(start);
}

double imagination_ms(models::EgoImaginer& imaginer, bool views, int repeats) {
  std::vector<std::vector<env::Action>> policies(48);
  for (int p = 0; p < 48; ++p)
    for (int t = 0; t < 8; ++t) policies[p].push_back(static_cast<env::Action>((p + t) % 3));
  imaginer.imagine(policies, views);
  double best = 1e30;
  for (int r = 0; r < repeats; ++r) {
    const auto start = Clock::now();
    imaginer.imagine(policies, views);
    best = std::min(best, seconds_since(start) * 1000.0);
  }
  return best;
}

void run(const BenchOptions& options) {
  nlohmann::json figures;
  std::vector<std::pair<std::string, models::EgoModelConfig>> variants;
  if (!options.checkpoint.empty()) {
    variants.emplace_back("checkpoint", models::load_checkpoint<models::EgocentricModel>(options.checkpoint).model->config());
  } else {
    models::EgoModelConfig tile;
    tile.architecture = "tile";
    tile.channels = {32, 16};
    tile.image_output = "sigmoid";
    tile.collision_output = "sigmoid";
    variants.emplace_back("reference", models::EgoModelConfig{});
    variants.emplace_back("tile", tile);
  }
  std::vector<std::uint8_t> view(56 * 56 * 3, 100);
  for (const auto& [name, config] : variants) {
    for (int threads : {1, 2}) {
      torch::set_num_threads(threads);
      const std::string suffix = "_" + name + "_" + std::to_string(threads) + "t";
      figures["train_windows_per_s" + suffix] = training_windows_per_second(config, options.train_steps);
      auto model = options.checkpoint.empty() ? std::make_shared<models::EgocentricModelImpl>(config)
                                              : models::load_checkpoint<models::EgocentricModel>(options.checkpoint).model.ptr();
      models::EgoImaginer imaginer(model, 5, 0);
      imaginer.digest(env::Action::NoOp, view.data());
      figures["imagine_48x8x5_ms" + suffix] = imagination_ms(imaginer, false, options.repeats);
      figures["imagine_48x8x5_views_ms" + suffix] = imagination_ms(imaginer, true, options.repeats);
    }
  }
  if (options.json) {
    std::printf("%s\n", figures.dump().c_str());
    return;
  }
  std::printf("egocentric model benchmark (batch 32 x 20-step windows; 48 policies x 8 steps x 5 samples)\n");
  for (const auto& [key, value] : figures.items()) std::printf("  %-40s %10.1f\n", key.c_str(), value.get<double>());
}

void setup(CLI::App& app) {
  auto options = std::make_shared<BenchOptions>();
  app.add_option("--checkpoint", options->checkpoint, "benchmark this checkpoint's architecture instead of both built-in ones");
  app.add_option("--train-steps", options->train_steps, "timed training steps per figure")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_flag("--json", options->json, "print one JSON object");
  app.callback([options] { run(*options); });
}

HAIF_REGISTER_COMMAND({{"bench", "ego"}, "Egocentric model: training throughput and imagination latency", setup});

}  // namespace cmd_bench_ego
}  // namespace haif::tools
