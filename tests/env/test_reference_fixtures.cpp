// Replays every reference case (../shared/fixtures/reference_env, or $HAIF_REFERENCE_FIXTURES):
// same grid, start and goal for the same config and seed; same agent state, odometry, motion
// signal and reward after every action; byte-identical 56x56 views and final full-map render.
#include <cstring>

#include <catch2/catch.hpp>

#include "fixture_loader.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/render.hpp"
#include "test_support.hpp"

using namespace haif;
using namespace haif::env;

namespace {

int count_differing_bytes(const std::uint8_t* a, const std::uint8_t* b, std::size_t n) {
  int differing = 0;
  for (std::size_t i = 0; i < n; ++i) differing += a[i] != b[i];
  return differing;
}

std::vector<std::string> cases_or_skip() {
  const std::string dir = test::reference_fixture_dir();
  auto names = test::fixture_names(dir);
  if (names.empty()) HAIF_SKIP_OR_FAIL("no reference fixtures in " << dir << " (set HAIF_REFERENCE_FIXTURES)");
  return names;
}

}  // namespace

TEST_CASE("reference fixtures: same maze for the same config and seed", "[env][fixtures]") {
  for (const auto& name : cases_or_skip()) {
    const auto f = test::load_fixture(test::reference_fixture_dir(), name);
    INFO("case " << name);
    const Maze maze = generate_maze(f.config, f.seed);
    REQUIRE(maze.grid.width() == f.width);
    REQUIRE(maze.grid.height() == f.height);
    REQUIRE(maze.start == f.start);
    REQUIRE(maze.main_goal().has_value());
    CHECK(maze.main_goal()->position == Vec2{f.goal_x, f.goal_y});
    CHECK(colour_name(maze.main_goal()->room_colour) == f.goal_colour);
    // The fixture grid is recorded after reset, with the door the agent faces or stands on open.
    Environment environment(maze);
    const Grid grid = environment.current_grid();
    int mismatches = 0;
    for (int y = 0; y < f.height; ++y)
      for (int x = 0; x < f.width; ++x) {
        if (grid.at(x, y) == f.rows[y][x]) continue;
        if (++mismatches <= 5) {
          const Cell got = grid.at(x, y), want = f.rows[y][x];
          UNSCOPED_INFO("cell (" << x << ", " << y << "): got " << int(got.object) << "," << int(got.colour) << "," << int(got.state)
                                 << " want " << int(want.object) << "," << int(want.colour) << "," << int(want.state));
        }
      }
    CHECK(mismatches == 0);
  }
}

TEST_CASE("reference fixtures: same states, odometry, motion and pixels along the episode", "[env][fixtures]") {
  for (const auto& name : cases_or_skip()) {
    const auto f = test::load_fixture(test::reference_fixture_dir(), name);
    INFO("case " << name);
    Environment environment(generate_maze(f.config, f.seed));
    REQUIRE(f.frames.height == 56 * static_cast<int>(f.steps.size()));
    REQUIRE(f.frames.width == 56);
    for (std::size_t t = 0; t < f.steps.size(); ++t) {
      INFO("step " << t);
      const auto& expected = f.steps[t];
      const Observation& obs = t == 0 ? environment.observation() : environment.step(static_cast<Action>(expected.action));
      const GroundTruth& truth = environment.ground_truth();
      REQUIRE(truth.pose == expected.agent);
      REQUIRE(obs.odometry == Odometry{expected.pose[0], expected.pose[1], expected.pose[2]});
      REQUIRE(obs.motion == Motion{expected.vel[0], expected.vel[1]});
      REQUIRE(obs.reward == Approx(expected.reward).margin(1e-12));
      const std::uint8_t* frame = f.frames.pixel(0, static_cast<int>(56 * t));
      REQUIRE(count_differing_bytes(obs.rgb.data(), frame, kViewBytes) == 0);
    }
    const ImageRGB full = render_map(environment.current_grid(), environment.ground_truth().pose);
    REQUIRE(full.width == f.final_full.width);
    REQUIRE(full.height == f.final_full.height);
    CHECK(count_differing_bytes(full.pixels.data(), f.final_full.pixels.data(), full.pixels.size()) == 0);
  }
}
