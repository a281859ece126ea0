// `haif eval place`: the allocentric model's imagination of unvisited poses and its room
// discrimination (training/place_evaluation.hpp), with a CSV and a PNG of the curves.
#include <algorithm>
#include <array>
#include <cstdio>
#include <utility>

#include "../command_registry.hpp"
#include "../seed_check.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/hash.hpp"
#include "haif/core/image_io.hpp"
#include "haif/eval/gnuplot.hpp"
#include "haif/models/place_model.hpp"
#include "haif/models/threads.hpp"
#include "haif/training/place_evaluation.hpp"

namespace haif::tools {
namespace cmd_eval_place {

struct EvalOptions {
  std::string checkpoint;
  std::string out_json;
  std::string csv;
  std::string plot;
  std::string strip;
  int threads = 0;
  bool json = false;
  bool quiet = false;
  training::PlaceEvalConfig eval;
};

std::string plot_curves(const training::PlaceEvalResult& result) {
  eval::Gnuplot gnuplot;
  std::string script = "set xlabel 'views of the room'\nset ylabel 'MSE on unvisited poses'\nset logscale y\nset grid\nset key top right\nplot ";
  for (std::size_t i = 0; i < result.curves.size(); ++i) {
    const auto& c = result.curves[i];
    std::string data;
    for (std::size_t k = 0; k < c.mse.size(); ++k) data += std::to_string(k + 1) + " " + std::to_string(c.mse[k]) + "\n";
    const std::string file = gnuplot.data("width" + std::to_string(c.room_tiles) + ".dat", data);
    script += (i ? ", " : "") + file + " with linespoints title '" + std::to_string(c.room_tiles) + "-tile rooms'";
  }
  return gnuplot.png(script + "\n", 800, 500);
}

// Part 3 as a table: each row a quantity, each column the times that pose was fused before.
void print_place_walks(const training::PlaceWalkGains& gains) {
  std::printf("place walks from corridor starts (%d walks): before fusing, by times the pose was fused before\n", gains.walks);
  std::printf("                            0          1          2          3+         prior\n");
  auto row = [](const char* name, const std::array<double, training::kSeenBuckets>& sums, const training::GainSums& g, double prior) {
    std::printf("  %-24s", name);
    for (std::size_t b = 0; b < sums.size(); ++b) {
      if (g.samples[b] > 0) {
        std::printf(" %-10.4g", sums[b] / static_cast<double>(g.samples[b]));
      } else {
        std::printf(" %-10s", "-");
      }
    }
    if (prior >= 0.0) std::printf(" %.4g", prior);
    std::printf("\n");
  };
  for (const auto& [where, g] : {std::pair<const char*, const training::GainSums&>{"room", gains.room}, {"corridor", gains.corridor}}) {
    const double n = static_cast<double>(std::max<std::int64_t>(g.poses(), 1));
    std::printf(" %s (%lld poses)\n", where, static_cast<long long>(g.poses()));
    row("view error", g.error, g, -1.0);
    row("gain, kl (nats)", g.kl_gain, g, g.prior_kl_gain / n);
    row("gain, precision (nats)", g.precision_gain, g, g.prior_precision_gain / n);
  }
}

void run(const EvalOptions& options) {
  if (!options.plot.empty() && !eval::gnuplot_available()) throw UsageError("--plot needs gnuplot (tools/setup.sh installs gnuplot-nox)");
  if (options.eval.first_maze_seed < 100000) {
    std::fprintf(stderr, "note: mazes below 100000 are training mazes; final numbers belong on held-out seeds (>= 100000)\n");
  }
  models::set_torch_threads(options.threads > 0 ? options.threads : default_thread_count());
  models::PlaceModel model(options.checkpoint);
  training::PlaceEvalResult result = training::evaluate_places(model, options.eval, !options.quiet && !options.json);
  nlohmann::json metrics = result.to_json();
  metrics["checkpoint"] = options.checkpoint;
  metrics["checkpoint_step"] = model.checkpoint_step();
  metrics["checkpoint_sha256"] = sha256_file_hex(options.checkpoint);  // what haif export checks
  metrics["protocol"] = {{"room_widths", options.eval.room_widths}, {"mazes", options.eval.mazes}, {"runs", options.eval.runs},
                         {"views", options.eval.views}, {"confusion_pairs", options.eval.confusion_pairs},
                         {"first_maze_seed", options.eval.first_maze_seed}, {"seed", options.eval.seed}, {"start", options.eval.start},
                         {"plateau_tolerance", options.eval.plateau_tolerance}};
  if (!options.out_json.empty()) write_file_atomic(options.out_json, metrics.dump(2) + "\n");
  if (!options.csv.empty()) write_file_atomic(options.csv, result.curve_csv());
  if (!options.plot.empty()) write_file_atomic(options.plot, plot_curves(result));
  if (!options.strip.empty()) write_png(options.strip, upscale(result.strip, 2));
  if (options.json) {
    std::printf("%s\n", metrics.dump().c_str());
    return;
  }
  std::printf("MSE on unvisited poses of the room after k views (%d mazes x %d runs per width, seeds %llu.., start %s)\n",
              options.eval.mazes, options.eval.runs, static_cast<unsigned long long>(options.eval.first_maze_seed), options.eval.start.c_str());
  std::printf(" width   k=1      k=3      k=5      k=15     k=%-3d    mean view  plateau\n", options.eval.views);
  for (const auto& c : result.curves) {
    auto at = [&](int k) { return static_cast<std::size_t>(k) <= c.mse.size() ? c.mse[static_cast<std::size_t>(k - 1)] : 0.0; };
    std::printf(" %5d   %.5f  %.5f  %.5f  %.5f  %.5f  %.5f    %d\n", c.room_tiles, at(1), at(3), at(5), at(15), c.mse.empty() ? 0.0 : c.mse.back(),
                c.mean_view_baseline, c.views_to_plateau);
  }
  for (const auto& [kind, counts] : result.confusion) {
    if (counts.trials == 0) {
      std::printf("room confusion, %-10s  null (no pair of rooms differed)\n", kind.c_str());
    } else {
      std::printf("room confusion, %-10s %5.1f %% of %d beliefs\n", kind.c_str(), 100.0 * counts.rate().get<double>(), counts.trials);
    }
  }
  print_place_walks(result.place_walks);
}

void setup(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  app.add_option("--checkpoint", options->checkpoint, "allocentric checkpoint (weights/allo.pt, RUN/final.pt, RUN/checkpoint.pt)")->required();
  app.add_option("--widths", options->eval.room_widths, "room widths in tiles")->check(CLI::Range(3, 8))->capture_default_str();
  app.add_option("--mazes", options->eval.mazes, "mazes per width")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--runs", options->eval.runs, "walks per maze")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--views", options->eval.views, "views per walk")->check(CLI::Range(2, 1000))->capture_default_str();
  app.add_option("--confusion-pairs", options->eval.confusion_pairs, "room pairs per width and kind of difference")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  app.add_option("--first-maze-seed", options->eval.first_maze_seed, "first maze seed (>= 100000: held out)")->capture_default_str()->check(kSeedNumber);
  app.add_option("--seed", options->eval.seed, "walk randomness")->capture_default_str()->check(kSeedNumber);
  app.add_option("--start", options->eval.start, "walk start: inside (a random pose in the room) or door (just entered through a door)")
      ->check(CLI::IsMember({"inside", "door"}))
      ->capture_default_str();
  app.add_option("--out", options->out_json, "also write the metrics to this JSON file");
  app.add_option("--csv", options->csv, "write the curves as CSV (width,views,mse_unvisited,runs)");
  app.add_option("--plot", options->plot, "write the curves as a PNG (gnuplot)");
  app.add_option("--strip", options->strip, "write a PNG per width: true unvisited views, then predictions after 1, 3, 15 views");
  app.add_option("--threads", options->threads, "LibTorch threads (default: all cores)")->check(CLI::Range(1, 256));
  app.add_flag("--json", options->json, "print one JSON object");
  app.add_flag("--quiet", options->quiet, "no progress bar");
  app.callback([options] { run(*options); });
}

HAIF_REGISTER_COMMAND({{"eval", "place"}, "Score an allocentric checkpoint: unvisited-pose error vs views, room confusion, gains along places with corridors", setup});

}  // namespace cmd_eval_place
}  // namespace haif::tools
