// Exhaustive visibility: in the fixture mazes (and generated ones), every reachable pose in all
// four directions, with the doors as they are at that pose: our view equals the reference's slice,
// rotation and occlusion; the symbolic encoding follows the mask; and every rendered tile is the
// tile of its symbolic cell (unseen, highlighted object, or the agent).
#include <cstring>

#include <catch2/catch.hpp>

#include "fixture_loader.hpp"
#include "haif/env/coverage.hpp"
#include "haif/env/observation.hpp"
#include "haif/env/render.hpp"
#include "haif/env/view.hpp"
#include "reference_visibility.hpp"
#include "test_support.hpp"

using namespace haif;
using namespace haif::env;

namespace {

Grid with_doors_for_pose(const Grid& base, const Pose& pose) {
  Grid grid = base;
  const Vec2 f = direction_vector(pose.dir);
  for (const Vec2 p : {Vec2{pose.x, pose.y}, Vec2{pose.x + f.x, pose.y + f.y}}) {
    if (grid.at(p.x, p.y).object == Object::Door) grid.set(p.x, p.y, kOpenDoorCell);
  }
  return grid;
}

// Returns the number of poses checked.
int check_every_pose(const Maze& maze) {
  const ObservableCells observable(maze);
  const TileAtlas& atlas = TileAtlas::view_atlas();
  int poses = 0;
  for (const Pose& pose : observable.reachable_poses()) {
    const Grid grid = with_doors_for_pose(maze.grid, pose);
    const test::ReferenceView expected = test::reference_view(grid, pose);
    const EgoView view = compute_view(grid, pose);
    // The occlusion that map-based agents ask for, given only which view cells let sight through.
    std::uint64_t transparent = 0;
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j)
        if (is_transparent(expected.cells[i][j])) transparent |= std::uint64_t{1} << EgoView::index(i, j);
    const std::uint64_t visible_from_transparency = visible_view_cells(transparent);
    std::array<std::uint8_t, kSymbolicBytes> symbolic{};
    encode_symbolic(view, symbolic.data());
    std::array<std::uint8_t, kViewBytes> rgb{};
    render_view(view, rgb.data());
    for (int i = 0; i < 7; ++i) {
      for (int j = 0; j < 7; ++j) {
        INFO("pose (" << pose.x << ", " << pose.y << ", " << pose.dir << ") view cell (" << i << ", " << j << ")");
        REQUIRE(view.visible(i, j) == expected.visible[i][j]);
        REQUIRE(((visible_from_transparency >> EgoView::index(i, j)) & 1u) == expected.visible[i][j]);
        const std::uint8_t* s = symbolic.data() + (i * 7 + j) * 3;
        const std::uint8_t* tile;
        if (!expected.visible[i][j]) {
          REQUIRE(s[0] == 0);
          tile = atlas.tile(cell_code(Cell{Object::Unseen, Colour::Red, 0}), false);
        } else if (i == 3 && j == 6) {
          REQUIRE(s[0] == static_cast<int>(Object::Empty));
          tile = atlas.agent_tile(cell_code(Cell{Object::Empty, Colour::Red, 0}), 3, true);
        } else {
          const Cell c = expected.cells[i][j];
          REQUIRE(Cell{static_cast<Object>(s[0]), static_cast<Colour>(s[1]), s[2]} == c);
          tile = atlas.tile(cell_code(c), true);
        }
        for (int row = 0; row < 8; ++row) {
          REQUIRE(std::memcmp(rgb.data() + ((j * 8 + row) * 56 + i * 8) * 3, tile + row * 24, 24) == 0);
        }
      }
    }
    ++poses;
  }
  return poses;
}

}  // namespace

TEST_CASE("visibility: every reachable pose of the fixture mazes matches the reference occlusion", "[env][visibility]") {
  const auto names = test::fixture_names(test::reference_fixture_dir());
  if (names.empty()) HAIF_SKIP_OR_FAIL("no reference fixtures in " << test::reference_fixture_dir() << " (set HAIF_REFERENCE_FIXTURES)");
  for (const auto& name : names) {
    INFO("case " << name);
    const auto f = test::load_fixture(test::reference_fixture_dir(), name);
    CHECK(check_every_pose(generate_maze(f.config, f.seed)) > 100);
  }
}

TEST_CASE("visibility: every reachable pose of generated mazes of every room size matches", "[env][visibility]") {
  for (int tiles = 3; tiles <= 10; ++tiles) {
    MazeConfig config;
    config.room_tiles = tiles;
    config.rooms_rows = 2;
    config.rooms_cols = 3;
    INFO("room tiles " << tiles);
    CHECK(check_every_pose(generate_maze(config, 1000 + tiles)) > 100);
  }
}
