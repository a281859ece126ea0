#include <array>

#include <catch2/catch.hpp>

#include "haif/core/rng.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/render.hpp"
#include "haif/env/view_update.hpp"

using namespace haif;
using namespace haif::env;

TEST_CASE("a view updated tile by tile equals the view rendered whole, across steps and mazes", "[env][render]") {
  MazeConfig config;
  config.rooms_rows = 2;
  config.rooms_cols = 3;
  // One buffer carried across episodes of different mazes, as a vector env's row is.
  std::array<std::uint8_t, kViewBytes> updated{};
  DrawnView drawn;
  Rng rng(11);
  int steps_checked = 0;
  for (std::uint64_t seed : {3u, 4u, 5u}) {
    Environment environment(generate_maze(config, seed));
    environment.reset();
    for (int t = 0; t < 600; ++t) {
      const Observation& obs = t == 0 ? environment.observation() : environment.step(static_cast<Action>(rng.uniform_int(0, 2)));
      const EgoView view = compute_view(environment.current_grid(), environment.ground_truth().pose);
      render_view_update(view, drawn, updated.data());
      REQUIRE(updated == obs.rgb);
      ++steps_checked;
    }
  }
  CHECK(steps_checked == 1800);
}

TEST_CASE("a new DrawnView draws every tile, whatever the buffer held", "[env][render]") {
  Environment environment(generate_maze(MazeConfig{}, 8));
  environment.reset();
  const EgoView view = compute_view(environment.current_grid(), environment.ground_truth().pose);
  std::array<std::uint8_t, kViewBytes> buffer;
  buffer.fill(0xAB);
  DrawnView drawn;
  render_view_update(view, drawn, buffer.data());
  CHECK(buffer == environment.observation().rgb);
}
