// The world of decoded tiles with the learned view reader (cell_reader "learned", the shipped
// weights/view.pt): on exact renders it reads what the exact tile reader reads, so the agent walks
// the same steps; under perturbed views, where the exact reader reads nothing, it still reads
// the cells and the agent explores; and no tile is decoded while it decides.
#include <cstdlib>
#include <tuple>

#include <catch2/catch.hpp>

#include "haif/active/haif_agent.hpp"
#include "haif/active/tile_reader.hpp"
#include "haif/core/rng.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/maze.hpp"
#include "haif/eval/episode.hpp"
#include "haif/models/threads.hpp"
#include "haif/models/view_reader.hpp"
#include "haif/perturb/perturb_spec.hpp"
#include "haif/perturb/view_perturber.hpp"
#include "world/tile_world.hpp"

namespace haif {
namespace {

struct ReadCounts {
  int cells = 0, agree = 0, shown = 0, shown_right = 0, walls = 0, walls_read_open = 0, unsure = 0;
};

// Walks validation mazes (3x3, rooms of 4 and 7 tiles) and compares the learned reading of each
// (perturbed) view with what the exact reader reads of the clean one.
ReadCounts compare_readers(const std::string& perturbation) {
  models::set_torch_threads(1);
  const models::ViewReader learned(active::default_view_checkpoint());
  const active::TileReader exact;
  const perturb::PerturbSpec spec = perturbation.empty() ? perturb::PerturbSpec{} : perturb::parse_perturb_spec(perturbation, "test");
  ReadCounts n;
  for (const int width : {4, 7}) {
    for (std::uint64_t seed = 90000; seed < 90003; ++seed) {
      env::MazeConfig config;
      config.room_tiles = width;
      env::Environment environment(env::generate_maze(config, seed));
      const perturb::ViewPerturber perturber(spec.view, perturb::perturbation_seed(seed));
      Rng rng(seed);
      env::Observation o = environment.reset();
      for (std::uint64_t frame = 0; frame < 120; ++frame) {
        const auto truth = exact.read(o.rgb.data());
        std::array<std::uint8_t, env::kViewBytes> seen = o.rgb;
        perturber.apply(frame, seen.data());
        const bool dropped = perturber.active() && perturber.dropped(frame);
        const models::ViewReading reading = learned.read(seen.data());
        for (std::size_t k = 0; k < 49; ++k) {
          if (k == 3 * 7 + 6 || dropped) continue;  // the agent's own cell; a black frame shows nothing
          ++n.cells;
          n.agree += reading.objects[k] == truth[k];
          n.unsure += reading.confidence[k] < 0.8f;
          if (truth[k] != env::Object::Unseen) {
            ++n.shown;
            n.shown_right += reading.objects[k] == truth[k];
          }
          if (truth[k] == env::Object::Wall) {
            ++n.walls;
            n.walls_read_open += reading.objects[k] != env::Object::Wall && reading.objects[k] != env::Object::Unseen;
          }
        }
        const auto r = rng.uniform_int(0, 9);
        o = environment.step(r < 6 ? env::Action::Forward : r < 8 ? env::Action::TurnLeft : env::Action::TurnRight);
      }
    }
  }
  return n;
}

TEST_CASE("the shipped view reader reads exact renders as the exact tile reader does", "[agent][view_reader]") {
  const ReadCounts n = compare_readers("");
  INFO(n.agree << " of " << n.cells << " cells agree, " << n.unsure << " unsure");
  CHECK(n.cells == 6 * 120 * 48);
  CHECK(n.agree == n.cells);
  CHECK(n.unsure == 0);
}

TEST_CASE("the shipped view reader reads perturbed views that the exact reader cannot", "[agent][view_reader]") {
  // (level, least share of the shown cells read right, most share of walls read as open); the
  // shipped weights read 99.7 / 98.9 % and 0.05 / 0.44 % on held-out mazes (weights/view.json).
  const std::vector<std::tuple<const char*, double, double>> levels = {{"moderate", 0.99, 0.002}, {"severe", 0.98, 0.015}};
  for (const auto& [level, shown, open] : levels) {
    const ReadCounts n = compare_readers(level);
    INFO(level << ": " << n.shown_right << " of " << n.shown << " shown cells right, " << n.walls_read_open << " of " << n.walls
                << " walls read as open");
    CHECK(n.shown_right >= shown * n.shown);
    CHECK(n.walls_read_open <= open * n.walls);
  }
}

// The relocation and the pose tracker compare a view with the map by World::colours; the map's
// floor colours are the reader's. Compared by the view's raw pixels instead, a perturbed view
// contradicted every floor the map holds (the learned preset then lost its place in the aliasing
// suite at `moderate`: localisation 0.77 on validation, 0.85 with the reader's colours).
TEST_CASE("with the learned reader a view's floor colours are read as the map keeps them, whatever the pixels", "[agent][view_reader]") {
  models::set_torch_threads(1);
  const models::ViewReader learned(active::default_view_checkpoint());
  active::TileWorld world(learned, 0.8);
  env::Environment environment(env::generate_maze(env::MazeConfig{}, 90000));
  // A hue shift alone: the cells stay readable, the pixels' colours move.
  const perturb::ViewPerturber perturber(perturb::parse_perturb_spec("hue=60", "test").view, perturb::perturbation_seed(90000));
  std::array<std::uint8_t, env::kViewBytes> seen = environment.reset().rgb;
  perturber.apply(0, seen.data());
  const env::Pose pose{0, 0, 0};
  const active::ViewCells cells = world.read(seen.data());
  for (int reading = 0; reading < 3; ++reading) world.observe(cells, seen.data(), pose);  // a colour is kept from its third reading
  const active::ViewColours read = world.colours(seen.data()), pixels = active::tile_colours(seen.data());
  int floors = 0, agree = 0, pixels_agree = 0;
  for (int i = 0; i < env::kViewTiles; ++i) {
    for (int j = 0; j < env::kViewTiles; ++j) {
      const auto kept = world.floor_colours().find({env::view_to_world(pose, i, j).x, env::view_to_world(pose, i, j).y});
      if (kept == world.floor_colours().end()) continue;
      const std::size_t k = static_cast<std::size_t>(i * env::kViewTiles + j);
      ++floors;
      agree += !active::colours_differ(read[k], kept->second);
      pixels_agree += !active::colours_differ(pixels[k], kept->second);
    }
  }
  INFO(floors << " floor cells kept; " << agree << " agree by the world's colours, " << pixels_agree << " by the pixels");
  REQUIRE(floors >= 4);
  CHECK(agree == floors);
  CHECK(pixels_agree < floors);
}

eval::EpisodeSpec learned_episode(std::uint64_t seed, const std::string& cell_reader, const std::string& perturbation) {
  models::set_torch_threads(1);
  eval::EpisodeSpec spec;
  spec.agent = "haif";
  spec.maze.config.rooms_rows = 2;
  spec.maze.config.rooms_cols = 2;
  spec.maze.label = spec.maze.config.label();
  spec.seed = seed;
  spec.record_steps = true;
  spec.agent_options = {{"agent_config", {{"cell_reader", cell_reader}}}};
  if (!perturbation.empty()) spec.perturb = perturb::parse_perturb_spec(perturbation, "test");
  return spec;
}

std::string step_trace(const eval::EpisodeOutcome& o) {
  std::string s;
  for (const auto& step : o.steps) s += step.dump() + "\n";
  return s;
}

agent::AgentFactory haif_factory() {
  agent::AgentFactory f;
  active::add_haif_agent(f);
  return f;
}

TEST_CASE("with the learned reader the haif agent walks the exact reader's steps, and explores views the exact reader cannot read", "[agent][view_reader]") {
  const agent::AgentFactory factory = haif_factory();
  const eval::EpisodeOutcome tiles = eval::run_episode(learned_episode(5, "tiles", ""), factory);
  const eval::EpisodeOutcome learned = eval::run_episode(learned_episode(5, "learned", ""), factory);
  REQUIRE(tiles.result["success"].get<bool>());
  CHECK(step_trace(learned) == step_trace(tiles));

  const eval::EpisodeOutcome tiles_noisy = eval::run_episode(learned_episode(5, "tiles", "views=moderate"), factory);
  CHECK_THAT(tiles_noisy.result.value("error", std::string()), Catch::Matchers::Contains("the views do not decode"));
  const eval::EpisodeOutcome learned_noisy = eval::run_episode(learned_episode(5, "learned", "views=moderate"), factory);
  CHECK(learned_noisy.result.value("error", std::string()).empty());
  CHECK(learned_noisy.result["success"].get<bool>());
}

// Mean Manhattan distance, over the decisions, between the pose the agent believed and the true
// pose it decided from, both in the episode's start frame (x along the start heading, y to its
// right), and how many steps the map re-anchored the pose.
std::pair<double, int> believed_pose_error(const eval::EpisodeOutcome& o) {
  const nlohmann::json& start = o.steps.at(0);
  const int sx = start["x"], sy = start["y"], sdir = start["dir"];
  const env::Vec2 forward = env::direction_vector(sdir), right = env::direction_vector(sdir + 1);
  double error = 0.0;
  int decisions = 0, corrected = 0;
  for (std::size_t t = 1; t < o.steps.size(); ++t) {
    const nlohmann::json& d = o.steps[t]["diagnostics"];
    if (!d.contains("believed")) continue;
    const int dx = o.steps[t - 1]["x"].get<int>() - sx, dy = o.steps[t - 1]["y"].get<int>() - sy;
    const int tx = dx * forward.x + dy * forward.y, ty = dx * right.x + dy * right.y;
    error += std::abs(d["believed"]["x"].get<int>() - tx) + std::abs(d["believed"]["y"].get<int>() - ty);
    ++decisions;
    corrected += d.value("pose_corrected", false) ? 1 : 0;
  }
  return {error / std::max(decisions, 1), corrected};
}

TEST_CASE("under odometry drift the pose comes from the map: re-anchored where a view contradicts it", "[agent][haif][drift]") {
  const agent::AgentFactory factory = haif_factory();
  // Exact views, a step or turn lost one time in ten: the odometry alone drifts away.
  eval::EpisodeSpec spec = learned_episode(5, "tiles", "drift=moderate,slip=0.1");
  const eval::EpisodeOutcome tracked = eval::run_episode(spec, factory);
  spec.agent_options["agent_config"]["track_pose"] = false;
  const eval::EpisodeOutcome odometry_only = eval::run_episode(spec, factory);
  const auto [tracked_error, corrections] = believed_pose_error(tracked);
  const auto [odometry_error, none] = believed_pose_error(odometry_only);
  INFO("mean pose error " << tracked_error << " cells with the map's correction (" << corrections << " corrections), " << odometry_error
                          << " with odometry alone");
  CHECK(none == 0);
  CHECK(corrections > 0);
  CHECK(tracked_error * 3.0 < odometry_error);
  CHECK(tracked.result["success"].get<bool>());
}

}  // namespace
}  // namespace haif
