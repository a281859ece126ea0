// `haif bench allo`: the allocentric model's run-time costs, on 1 and 2 threads side by side:
// fusing one view into a belief, and predicting views plus the expected information gain at 300
// poses of one place (the agent's exploration query).
#include <algorithm>
#include <chrono>
#include <cstdio>

#include <torch/torch.h>

#include "../command_registry.hpp"
#include "haif/core/error.hpp"
#include "haif/models/checkpoint.hpp"
#include "haif/models/place_frame.hpp"
#include "haif/models/place_model.hpp"
#include "haif/models/reference_gqn.hpp"
#include "haif/training/allo_loss.hpp"
#include "haif/training/place_data.hpp"

namespace haif::tools {
namespace cmd_bench_allo {

using Clock = std::chrono::steady_clock;

struct BenchOptions {
  std::string checkpoint;  // empty: a freshly initialised default model
  bool json = false;
  int repeats = 10;
  bool reference = true;
};

double ms_since(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

template <typename F>
double best_ms(int repeats, F&& f) {
  f();  // warm-up: first-call allocations
  double best = 1e30;
  for (int r = 0; r < repeats; ++r) {
    const auto start = Clock::now();
    f();
    best = std::min(best, ms_since(start));
  }
  return best;
}

// One Adam step of the shipped design on `rows` sequences: 25 context views, 10 queries.
double tile_map_train_ms_per_sequence(const training::PlaceBatch& batch, int repeats) {
  torch::manual_seed(0);
  models::AllocentricModel model(models::AlloModelConfig{});
  torch::optim::Adam optimizer(model->parameters(), torch::optim::AdamOptions(1e-3));
  training::QuerySplit split;
  split.context = 25;
  for (int64_t q = 0; q < 10; ++q) split.queries.push_back(q * 2);
  const double ms = best_ms(repeats, [&] {
    optimizer.zero_grad();
    training::allo_loss(model, batch, split, 0.1, true).total.backward();
    optimizer.step();
  });
  return ms / static_cast<double>(batch.images.size(0));
}

// The same step for the reference design (REFERENCE.md §2.3: one sample of the aggregated
// posterior decodes every query).
double reference_train_ms_per_sequence(const training::PlaceBatch& batch, int repeats) {
  torch::manual_seed(0);
  models::ReferenceGqn model;
  torch::optim::Adam optimizer(model->parameters(), torch::optim::AdamOptions(1e-3));
  const int64_t b = batch.images.size(0);
  const torch::Tensor poses = batch.poses.to(torch::kFloat);
  const double ms = best_ms(repeats, [&] {
    optimizer.zero_grad();
    const models::DiagonalGaussian views = model->encode(batch.images.narrow(1, 0, 25).reshape({b * 25, 3, 56, 56}),
                                                         poses.narrow(1, 0, 25).reshape({b * 25, 3}));
    const torch::Tensor mean = views.mean.reshape({b, 25, -1}), std = views.std.reshape({b, 25, -1});
    models::DiagonalGaussian place(mean.select(1, 0), std.select(1, 0));
    for (int k = 1; k < 25; ++k) place = place.product(models::DiagonalGaussian(mean.select(1, k), std.select(1, k)), 0.0625);
    const torch::Tensor z = place.sample().unsqueeze(1).expand({b, 10, place.mean.size(1)}).reshape({b * 10, -1});
    const torch::Tensor predicted = model->decode(z, poses.narrow(1, 0, 10).reshape({b * 10, 3}));
    const torch::Tensor target = batch.images.narrow(1, 0, 10).reshape({b * 10, 3, 56, 56});
    const models::DiagonalGaussian prior(torch::zeros_like(place.mean), torch::ones_like(place.std));
    ((predicted - target).pow(2).sum() + place.kl(prior).sum()).backward();
    optimizer.step();
  });
  return ms / static_cast<double>(b);
}

// Predicted views and expected information gain at `poses` with the reference design: decode
// each pose, re-encode the prediction, fuse it into the place, KL to the place now.
double reference_evaluate_ms(const std::vector<env::Pose>& poses, int repeats) {
  torch::manual_seed(0);
  models::ReferenceGqn model;
  model->eval();
  torch::InferenceMode guard;
  const auto n = static_cast<int64_t>(poses.size());
  std::vector<float> flat;
  for (const env::Pose& p : poses) flat.insert(flat.end(), {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.dir)});
  const torch::Tensor p = torch::tensor(flat).reshape({n, 3});
  const models::DiagonalGaussian place(torch::zeros({1, 32}), torch::full({1, 32}, 0.3));
  return best_ms(repeats, [&] {
    const torch::Tensor views = model->decode(place.mean.expand({n, 32}), p);
    const models::DiagonalGaussian seen = model->encode(views, p);
    const models::DiagonalGaussian wide(place.mean.expand({n, 32}), place.std.expand({n, 32}));
    wide.product(seen, 0.0625).kl(wide);
  });
}

void run(const BenchOptions& options) {
  at::globalContext().setFlushDenormal(true);
  std::shared_ptr<models::AllocentricModelImpl> impl =
      options.checkpoint.empty() ? models::AllocentricModel(models::AlloModelConfig{}).ptr() : models::load_checkpoint<models::AllocentricModel>(options.checkpoint).model.ptr();
  models::PlaceModel model(impl);

  // A real place: 15 views of a room walk in a training maze.
  const training::PlaceStream stream(training::PlaceStreamConfig{}, 16, /*validation=*/true);
  const training::Sequence walk = stream.sequence(7, 0);
  const env::Pose origin{walk.poses[0], walk.poses[1], walk.poses[2]};
  auto pose_at = [&](int t) {
    const auto k = static_cast<std::size_t>(t) * 3;
    return models::to_place_frame(origin, {walk.poses[k], walk.poses[k + 1], walk.poses[k + 2]});
  };
  models::Place place = model.new_place();
  for (int t = 0; t < 15; ++t) model.add_view(place, walk.images.data() + static_cast<std::size_t>(t) * env::kViewBytes, pose_at(t));
  std::vector<env::Pose> poses = models::room_pose_range(6);
  poses.resize(300);
  const std::uint8_t* last_view = walk.images.data() + static_cast<std::size_t>(15) * env::kViewBytes;

  int64_t parameters = 0;
  for (const auto& p : impl->parameters()) parameters += p.numel();
  nlohmann::json out = {{"checkpoint", options.checkpoint.empty() ? "untrained default" : options.checkpoint}, {"poses", 300},
                        {"belief_views", 15}, {"parameters", parameters}};
  for (int threads : {1, 2}) {
    torch::set_num_threads(threads);
    const std::string t = std::to_string(threads) + "t";
    out["belief_update_ms_" + t] = best_ms(options.repeats, [&] {
      models::Place copy = place;
      model.add_view(copy, last_view, pose_at(15));
    });
    out["predict_300_ms_" + t] = best_ms(options.repeats, [&] {
      models::Place copy = place;  // a fresh belief: the room is decoded inside the timing
      model.predict(copy, poses);
    });
    out["evaluate_300_ms_" + t] = best_ms(options.repeats, [&] {
      models::Place copy = place;
      model.evaluate(copy, poses);
    });
    out["best_matching_300_ms_" + t] = best_ms(options.repeats, [&] {
      models::Place copy = place;
      model.best_matching_poses(copy, last_view, poses, 5);
    });
  }
  if (options.reference) {
    // Side by side, one thread: the shipped design against the reference design.
    torch::set_num_threads(1);
    const training::PlaceStream batches(training::PlaceStreamConfig{}, 25, /*validation=*/true);
    const training::PlaceBatch batch = batches.batch(11, 0, 8);
    const int repeats = std::max(1, std::min(options.repeats, 3));
    out["train_ms_per_sequence_1t"] = tile_map_train_ms_per_sequence(batch, repeats);
    out["reference_train_ms_per_sequence_1t"] = reference_train_ms_per_sequence(batch, repeats);
    out["reference_evaluate_300_ms_1t"] = reference_evaluate_ms(poses, repeats);
    out["train_speedup_vs_reference"] = out["reference_train_ms_per_sequence_1t"].get<double>() / out["train_ms_per_sequence_1t"].get<double>();
    out["evaluate_speedup_vs_reference"] = out["reference_evaluate_300_ms_1t"].get<double>() / out["evaluate_300_ms_1t"].get<double>();
  }
  if (options.json) {
    std::printf("%s\n", out.dump().c_str());
    return;
  }
  std::printf("allocentric model (%s, %lld parameters), best of %d\n", out["checkpoint"].get<std::string>().c_str(),
              static_cast<long long>(parameters), options.repeats);
  std::printf("                                         1 thread   2 threads\n");
  for (const char* key : {"belief_update_ms", "predict_300_ms", "evaluate_300_ms", "best_matching_300_ms"}) {
    std::printf("  %-36s %8.2f   %8.2f  ms\n", key, out[std::string(key) + "_1t"].get<double>(), out[std::string(key) + "_2t"].get<double>());
  }
  std::printf("  (evaluate = predicted views + expected information gain at 300 poses; target <= 60 ms on 1 thread)\n");
  if (options.reference) {
    std::printf("against the reference design (REFERENCE.md §4.1, untrained), 1 thread:\n");
    std::printf("  evaluate 300 poses           %9.1f ms  (reference)   %6.1fx faster\n", out["reference_evaluate_300_ms_1t"].get<double>(),
                out["evaluate_speedup_vs_reference"].get<double>());
    std::printf("  training, per sequence       %9.1f ms  (reference) vs %.1f ms: %.1fx faster (25 context views, 10 queries)\n",
                out["reference_train_ms_per_sequence_1t"].get<double>(), out["train_ms_per_sequence_1t"].get<double>(),
                out["train_speedup_vs_reference"].get<double>());
  }
}

void setup(CLI::App& app) {
  auto options = std::make_shared<BenchOptions>();
  app.add_option("--checkpoint", options->checkpoint, "allocentric checkpoint (default: an untrained model of the default config)");
  app.add_option("--repeats", options->repeats, "timed repetitions (the best is reported)")->check(CLI::Range(1, 10000))->capture_default_str();
  app.add_flag("!--no-reference", options->reference, "skip the side-by-side measurement of the reference design");
  app.add_flag("--json", options->json, "print one JSON object");
  app.callback([options] { run(*options); });
}

HAIF_REGISTER_COMMAND({{"bench", "allo"}, "Allocentric model latency: belief update, 300-pose prediction + information gain", setup});

}  // namespace cmd_bench_allo
}  // namespace haif::tools
