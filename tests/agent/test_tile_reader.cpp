#include <thread>

#include <catch2/catch.hpp>

#include "haif/active/tile_reader.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/maze.hpp"
#include "haif/env/maze_config.hpp"
#include "haif/core/rng.hpp"

namespace haif {
namespace {

// The agent perceives walls, floors, doors and the goal from pixels only; what it reads must be
// what the symbolic view (which it never gets) says, cell for cell, wherever it walks.
TEST_CASE("the tile reader reads every visible view cell's object from the pixels", "[agent][tile_reader]") {
  const active::TileReader reader;
  for (std::uint64_t seed : {1u, 7u, 218u}) {
    env::MazeConfig config;
    config.rooms_rows = 3;
    config.rooms_cols = 3;
    env::Environment environment(env::generate_maze(config, seed));
    Rng rng(seed);
    env::Observation o = environment.reset();
    int compared = 0;
    for (int step = 0; step < 300; ++step) {
      const auto objects = reader.read(o.rgb.data());
      for (int i = 0; i < 7; ++i) {
        for (int j = 0; j < 7; ++j) {
          if (i == 3 && j == 6) continue;  // the agent's own cell
          const auto expected = static_cast<env::Object>(o.symbolic_cell(i, j)[0]);
          INFO("seed " << seed << " step " << step << " cell " << i << "," << j);
          REQUIRE(objects[static_cast<std::size_t>(i * 7 + j)] == expected);
          ++compared;
        }
      }
      const auto r = rng.uniform_int(0, 9);
      o = environment.step(r < 6 ? env::Action::Forward : r < 8 ? env::Action::TurnLeft : env::Action::TurnRight);
    }
    CHECK(compared == 300 * 48);
  }
}

TEST_CASE("inside a scope that forbids decoding every tile reader refuses, on that thread only", "[agent][tile_reader][paper]") {
  env::MazeConfig config;
  env::Environment environment(env::generate_maze(config, 1));
  const env::Observation o = environment.reset();
  const active::TileReader built_before;
  {
    const active::TileDecodingScope forbid(false);
    CHECK_THROWS_WITH(built_before.read(o.rgb.data()), Catch::Contains("may not decode tiles"));
    CHECK_THROWS_WITH(active::TileReader().read(o.rgb.data()), Catch::Contains("may not decode tiles"));
    {
      const active::TileDecodingScope nested_allowed(true);  // allows nothing a scope around it forbids
      CHECK_THROWS(built_before.read(o.rgb.data()));
    }
    // Another thread (another episode of the harness) decodes as before.
    bool other_thread_read = false;
    std::thread([&] { other_thread_read = built_before.read(o.rgb.data())[0] != env::Object::Agent; }).join();
    CHECK(other_thread_read);
  }
  CHECK(built_before.read(o.rgb.data())[0] != env::Object::Agent);
}

}  // namespace
}  // namespace haif
