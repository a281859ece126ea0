#include <catch2/catch.hpp>
#include <cmath>

#include "haif/cogmap/view_cells.hpp"
#include "haif/core/error.hpp"

using namespace haif::cogmap;

TEST_CASE("view cells match by 1 - |cos| under the threshold", "[cogmap][view_cells]") {
  ViewCellConfig config;
  config.match_threshold = 0.1;
  ViewCells cells(config);
  CHECK_FALSE(cells.match({1, 0, 0}).has_value());
  const int a = cells.create({1, 0, 0}, {1, 2, 3});
  const int b = cells.create({0, 1, 0}, {4, 5, 6});
  CHECK(cells.size() == 2);
  REQUIRE(cells.match({2, 0.1f, 0}).has_value());
  CHECK(cells.match({2, 0.1f, 0})->cell == a);
  CHECK(cells.match({-1, 0, 0})->cell == a);  // |cos|: a flipped vector is the same view
  CHECK(cells.match({0.1f, 1, 0})->cell == b);
  CHECK_FALSE(cells.match({1, 1, 0}).has_value());  // 1 - cos 45 deg = 0.29
  CHECK(cells.score(a, {1, 1, 0}) == Approx(1 - std::sqrt(0.5)).margin(1e-6));
  CHECK_THROWS_AS(cells.match({1, 0}), haif::Error);
}

TEST_CASE("view cells decay and inject only while freshly seen", "[cogmap][view_cells]") {
  ViewCellConfig config;
  ViewCells cells(config);
  const int a = cells.create({1, 0}, {0, 0, 0});
  CHECK(cells.cell(a).decay == Approx(config.active_decay));
  const double fresh = cells.injection(a, 0.15);
  CHECK(fresh == Approx(0.15 * (30 - std::exp(1.2)) / 30));
  cells.activate(a, {1, 0});
  cells.activate(a, {1, 0});
  CHECK(cells.injection(a, 0.15) == 0.0);  // decay 3 > 2.83: a view seen for long injects nothing
  for (int i = 0; i < 100; ++i) cells.decay_all();
  CHECK(cells.cell(a).decay == 0.0);
  CHECK(cells.injection(a, 0.15) > fresh);
}

TEST_CASE("a kept template follows the newest descriptor at the template rate", "[cogmap][view_cells]") {
  ViewCellConfig config;
  config.template_rate = 0.5;
  ViewCells cells(config);
  const int a = cells.create({1, 0}, {});
  cells.activate(a, {0, 1});
  CHECK(cells.template_of(a) == std::vector<float>{0.5f, 0.5f});
}
