// `haif bench env`: single-thread environment throughput on 4x5 mazes of 4-tile rooms (or the
// layout given): symbolic steps/s, RGB steps/s, mazes generated/s.
#include <chrono>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "haif/core/error.hpp"
#include "haif/core/rng.hpp"
#include "haif/env/coverage.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/render.hpp"

namespace haif::tools {
namespace cmd_bench_env {

struct BenchOptions {
  std::string rooms = "4x5";
  int room_size = 4;
  double seconds = 1.0;
  bool json = false;
};

using Clock = std::chrono::steady_clock;

// A forward-biased random walk, the typical load of data collection and evaluation.
double steps_per_second(env::RenderMode mode, const env::MazeConfig& config, double seconds, std::uint64_t& checksum) {
  Rng rng(7);
  std::uint64_t steps = 0;
  const auto start = Clock::now();
  double elapsed = 0;
  for (std::uint64_t seed = 0; elapsed < seconds; ++seed) {
    env::Environment environment(env::generate_maze(config, seed), mode);
    for (int t = 0; t < 20000; ++t) {
      const auto r = rng.next_u64() % 10;
      const env::Action action = r < 6 ? env::Action::Forward : (r < 8 ? env::Action::TurnLeft : env::Action::TurnRight);
      const env::Observation& obs = environment.step(action);
      checksum += obs.symbolic[3 * 7 * 3 + 5 * 3] + (mode == env::RenderMode::Rgb ? obs.rgb[1000] : 0);
    }
    steps += 20000;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  }
  return static_cast<double>(steps) / elapsed;
}

double mazes_per_second(const env::MazeConfig& config, double seconds, std::uint64_t& checksum) {
  std::uint64_t count = 0;
  const auto start = Clock::now();
  double elapsed = 0;
  for (std::uint64_t seed = 0; elapsed < seconds; ++seed) {
    const env::Maze maze = env::generate_maze(config, seed);
    checksum += static_cast<std::uint64_t>(maze.start.x);
    if (++count % 64 == 0) elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  }
  return static_cast<double>(count) / elapsed;
}

double view_copies_per_second(double seconds, std::uint64_t& checksum) {
  // The ceiling: copying the 49 tiles of a view, nothing else.
  env::EgoView view;
  for (int i = 0; i < 49; ++i) view.codes[i] = env::cell_code(env::kWallCell);
  view.visible_bits = (1ULL << 49) - 1;
  std::array<std::uint8_t, env::kViewBytes> out{};
  std::uint64_t count = 0;
  const auto start = Clock::now();
  double elapsed = 0;
  while (elapsed < seconds) {
    for (int k = 0; k < 10000; ++k) {
      view.codes[k % 48] = static_cast<env::CellCode>(env::cell_code(k & 1 ? env::kWallCell : env::kBlackFloorCell));
      env::render_view(view, out.data());
      checksum += out[(k * 7) % env::kViewBytes];
    }
    count += 10000;
    elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  }
  return static_cast<double>(count) / elapsed;
}

void run_bench(const BenchOptions& options) {
  env::MazeConfig config;
  env::parse_room_layout(options.rooms, config.rooms_rows, config.rooms_cols);
  config.room_tiles = options.room_size;
  config.max_steps = 1 << 30;  // keep the reward formula out of the way
  config.validate();
  if (options.seconds <= 0) throw UsageError("--seconds must be positive");
  env::TileAtlas::view_atlas();
  std::uint64_t checksum = 0;
  const double symbolic = steps_per_second(env::RenderMode::SymbolicOnly, config, options.seconds, checksum);
  const double rgb = steps_per_second(env::RenderMode::Rgb, config, options.seconds, checksum);
  const double mazes = mazes_per_second(config, options.seconds, checksum);
  const double copies = view_copies_per_second(options.seconds, checksum);
  nlohmann::json result = {{"rooms", options.rooms},
                           {"room_tiles", options.room_size},
                           {"threads", 1},
                           {"symbolic_steps_per_s", std::round(symbolic)},
                           {"rgb_steps_per_s", std::round(rgb)},
                           {"mazes_per_s", std::round(mazes)},
                           {"view_render_only_per_s", std::round(copies)},
                           {"checksum", checksum % 1000}};
  if (options.json) {
    std::printf("%s\n", result.dump().c_str());
    return;
  }
  std::printf("environment benchmark, %s mazes of %d-tile rooms, one thread, %.1f s per figure\n", options.rooms.c_str(),
              options.room_size, options.seconds);
  std::printf("  symbolic steps/s   %12.0f\n", symbolic);
  std::printf("  RGB steps/s        %12.0f\n", rgb);
  std::printf("  mazes/s            %12.0f\n", mazes);
  std::printf("  view renders/s     %12.0f   (tile copies only: the ceiling for RGB steps)\n", copies);
}

void setup(CLI::App& app) {
  auto options = std::make_shared<BenchOptions>();
  app.add_option("--rooms", options->rooms, "room layout ROWSxCOLS")->capture_default_str();
  app.add_option("--room-size", options->room_size, "tiles per room side")->capture_default_str();
  app.add_option("--seconds", options->seconds, "measuring time per figure")->capture_default_str();
  app.add_flag("--json", options->json, "print one JSON object");
  app.callback([options] { run_bench(*options); });
}

const bool kGroup = register_group("bench", "Benchmarks: print throughput and latency figures");
HAIF_REGISTER_COMMAND({{"bench", "env"}, "Environment throughput: symbolic and RGB steps/s, mazes/s (one thread)", setup});

}  // namespace cmd_bench_env
}  // namespace haif::tools
