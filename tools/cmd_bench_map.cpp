// `haif bench map`: the cognitive map's cost per step once it holds a given number of places,
// on a synthetic snake tour of square rooms (no environment), and its memory per place.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "haif/cogmap/cognitive_map.hpp"
#include "haif/cogmap/synthetic_tour.hpp"
#include "haif/core/error.hpp"

namespace haif::tools {
namespace cmd_bench_map {

struct BenchOptions {
  int rows = 10;
  int cols = 10;
  int dimension = 64;  // the allocentric place vector: 32 means and 32 deviations
  int laps = 4;
  double odometry_scale = 1.02;  // a biased odometer, so relaxation has loops to straighten
  bool json = false;
};

using Clock = std::chrono::steady_clock;

void run_bench(const BenchOptions& options) {
  const int places = options.rows * options.cols;
  std::vector<cogmap::TourStep> tour = cogmap::snake_tour(options.rows, options.cols, options.laps, options.dimension, 1);
  for (cogmap::TourStep& s : tour) {
    s.odometry.x *= options.odometry_scale;
    s.odometry.y *= options.odometry_scale;
  }
  cogmap::CognitiveMap map;
  std::size_t i = 0;
  // Build the map untimed, up to its last place.
  for (; i < tour.size() && map.experiences().size() < places; ++i) {
    map.on_step(tour[i].odometry, tour[i].place ? &*tour[i].place : nullptr);
  }
  if (map.experiences().size() != places)
    throw Error("bench map: the tour made " + std::to_string(map.experiences().size()) + " places, not " +
                std::to_string(places));
  std::vector<double> times;
  times.reserve(tour.size() - i);
  for (; i < tour.size(); ++i) {
    const auto start = Clock::now();
    map.on_step(tour[i].odometry, tour[i].place ? &*tour[i].place : nullptr);
    times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  if (map.experiences().size() != places) throw Error("bench map: revisits made new places");
  // The pose cells alone, the fixed part of every step.
  cogmap::PoseCells cells(map.config().pose_cells);
  const auto pc_start = Clock::now();
  constexpr int kPcSteps = 2000;
  for (int k = 0; k < kPcSteps; ++k) {
    cells.update_dynamics();
    cells.path_integrate(k % 3 == 0 ? 1.0 : 0.0, 0.0, k % 7 == 0 ? cogmap::kPi / 2 : 0.0);
    (void)cells.decode();
  }
  const double pc_ms = std::chrono::duration<double, std::milli>(Clock::now() - pc_start).count() / kPcSteps;
  double total = 0.0;
  for (double t : times) total += t;
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  const double mean = total / static_cast<double>(times.size());
  const double p99 = sorted[static_cast<std::size_t>(0.99 * static_cast<double>(sorted.size() - 1))];
  const double bytes_per_place = static_cast<double>(map.place_storage_bytes()) / places;
  const nlohmann::json result = {{"places", places},
                                 {"links", map.experiences().links().size()},
                                 {"descriptor_values", options.dimension},
                                 {"odometry_scale", options.odometry_scale},
                                 {"steps_timed", times.size()},
                                 {"update_ms_100_places", std::round(mean * 1e4) / 1e4},
                                 {"update_ms_p99", std::round(p99 * 1e4) / 1e4},
                                 {"pose_cells_ms", std::round(pc_ms * 1e4) / 1e4},
                                 {"bytes_per_place", std::round(bytes_per_place)},
                                 {"pose_cell_bytes", map.pose_cells().storage_bytes()}};
  if (options.json) {
    std::printf("%s\n", result.dump().c_str());
    return;
  }
  std::printf("cognitive map benchmark: %d places (%dx%d rooms), %zu links, %d-value descriptors, odometry x%.3f, one thread\n",
              places, options.rows, options.cols, map.experiences().links().size(), options.dimension, options.odometry_scale);
  std::printf("  on_step mean        %8.4f ms over %zu steps (p99 %.4f ms)\n", mean, times.size(), p99);
  std::printf("  pose cells alone    %8.4f ms per step\n", pc_ms);
  std::printf("  bytes per place     %8.0f (experiences, links, templates)\n", bytes_per_place);
  std::printf("  pose cells          %8zu bytes (fixed)\n", map.pose_cells().storage_bytes());
}

void setup(CLI::App& app) {
  auto options = std::make_shared<BenchOptions>();
  app.add_option("--rows", options->rows, "rows of rooms")->capture_default_str()->check(CLI::Range(1, 40));
  app.add_option("--cols", options->cols, "columns of rooms")->capture_default_str()->check(CLI::Range(1, 40));
  app.add_option("--dimension", options->dimension, "values per place descriptor")
      ->capture_default_str()
      ->check(CLI::Range(1, 4096));
  app.add_option("--laps", options->laps, "snake laps (the first builds the map, the rest are timed)")
      ->capture_default_str()
      ->check(CLI::Range(2, 100));
  app.add_option("--odometry-scale", options->odometry_scale, "odometer bias (1 = exact)")
      ->capture_default_str()
      ->check(CLI::Range(0.5, 2.0));
  app.add_flag("--json", options->json, "print one JSON object");
  app.callback([options] { run_bench(*options); });
}

HAIF_REGISTER_COMMAND({{"bench", "map"}, "Cognitive map: ms per step with 100 places, bytes per place (one thread)", setup});

}  // namespace cmd_bench_map
}  // namespace haif::tools
