#include <catch2/catch.hpp>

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
