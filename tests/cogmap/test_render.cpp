#include <catch2/catch.hpp>

#include <cmath>

#include "haif/cogmap/map_render.hpp"
#include "haif/cogmap/synthetic_tour.hpp"

using namespace haif::cogmap;

TEST_CASE("the map picture puts places at their global poses and marks the current one", "[cogmap][render]") {
  CognitiveMap map;
  for (const TourStep& s : snake_tour(1, 3, 1, 8, 2)) map.on_step(s.odometry, s.place ? &*s.place : nullptr);
  REQUIRE(map.experiences().size() == 3);
  MapRenderStyle style;
  style.pixels_per_cell = 10;
  style.margin_cells = 2;
  style.labels = false;
  const haif::ImageRGB image = render_cognitive_map(map, style);
  // Place origins 9 cells apart along x, the agent one cell into the last room: 19 cells of
  // extent plus the margins.
  CHECK(image.width == (19 + 2 * 2) * 10 + 1);
  auto at_place = [&](int e) {
    const Pose2& p = map.experiences().experience(e).pose;
    const Pose2& origin = map.experiences().experience(0).pose;
    return image.pixel(static_cast<int>((p.x - origin.x + 2) * 10), static_cast<int>((p.y - origin.y + 2) * 10));
  };
  CHECK(at_place(0)[2] > 150);  // blue: a place
  CHECK(at_place(0)[0] < 100);
  REQUIRE(map.current() == 2);
  CHECK(at_place(2)[0] > 150);  // red: the current place
  CHECK(at_place(2)[2] < 100);
  CHECK(render_cognitive_map(map, style) == image);
}

TEST_CASE("over a maze picture, each place sits on the cell its map pose names in the world", "[cogmap][render]") {
  CognitiveMap map;
  for (const TourStep& s : snake_tour(1, 3, 1, 8, 2)) map.on_step(s.odometry, s.place ? &*s.place : nullptr);
  REQUIRE(map.experiences().size() == 3);
  MapRenderStyle style;
  style.labels = false;
  constexpr int kTile = 8;
  haif::ImageRGB maze(40 * kTile, 20 * kTile);  // black, as a maze's unseen floor
  // The map frame's origin at world cell (30, 4), turned to face west: map x runs to world -x.
  const Pose2 world_of_map{30.0, 4.0, kPi};
  draw_cognitive_map_over(maze, map, world_of_map, kTile, style);
  for (int e = 0; e < 3; ++e) {
    const Pose2 w = compose(world_of_map, map.experiences().experience(e).pose);
    const auto centre = maze.pixel(static_cast<int>(std::lround((w.x + 0.5) * kTile)), static_cast<int>(std::lround((w.y + 0.5) * kTile)));
    INFO("place " << e << " at world cell (" << w.x << ", " << w.y << ")");
    CHECK(static_cast<int>(centre[0]) + centre[1] + centre[2] > 150);  // a node is drawn there
  }
  // Unturned, the second place would sit 9 cells east of the origin: the turned frame sent it west.
  const Pose2 second = map.experiences().experience(1).pose;
  REQUIRE(second.x > 5.0);
  CHECK(maze.pixel(static_cast<int>((30.5 + second.x) * kTile), static_cast<int>((4.5 + second.y) * kTile))[2] == 0);
  haif::ImageRGB empty;
  CHECK_THROWS(draw_cognitive_map_over(empty, map, world_of_map, kTile, style));
}
