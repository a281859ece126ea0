#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

#include "haif/cogmap/geometry.hpp"
#include "haif/cogmap/pose_cells.hpp"

using namespace haif::cogmap;

namespace {

double total(const PoseCells& pc) {
  const auto& a = pc.activity();
  return std::accumulate(a.begin(), a.end(), 0.0);
}

}  // namespace

TEST_CASE("pose cells keep one packet normalised through the dynamics", "[cogmap][pose_cells]") {
  PoseCells pc(PoseCellConfig{});
  pc.reset({5, 7, 2});
  for (int i = 0; i < 30; ++i) pc.update_dynamics();
  CHECK(total(pc) == Approx(1.0).epsilon(1e-4));
  const PoseCellPoint p = pc.decode();
  CHECK(p.x == Approx(5).margin(0.05));
  CHECK(p.y == Approx(7).margin(0.05));
  CHECK(p.th == Approx(2).margin(0.05));
}

TEST_CASE("path integration moves the packet along its heading and wraps around", "[cogmap][pose_cells]") {
  PoseCellConfig config;
  PoseCells pc(config);
  pc.reset({18, 10, 0});  // heading layer 0 = +x
  for (int i = 0; i < 4; ++i) {
    pc.update_dynamics();
    pc.path_integrate(1.0, 0.0, 0.0);
  }
  PoseCellPoint p = pc.decode();
  CHECK(p.x == Approx(2.0).margin(0.2));  // 18 + 4 wraps to 2 on 20 cells
  CHECK(p.y == Approx(10.0).margin(0.2));
  // A right quarter turn (+pi/2) moves theta by dim_th / 4 layers; forward then goes +y.
  pc.path_integrate(0.0, 0.0, kPi / 2);
  pc.update_dynamics();
  p = pc.decode();
  CHECK(p.th == Approx(2.0).margin(0.2));
  for (int i = 0; i < 3; ++i) {
    pc.update_dynamics();
    pc.path_integrate(1.0, 0.0, 0.0);
  }
  p = pc.decode();
  CHECK(p.x == Approx(2.0).margin(0.3));
  CHECK(p.y == Approx(13.0).margin(0.3));
  CHECK(pc.distance_xy({19, 0, 0}, {1, 0, 0}) == Approx(2.0));
}

TEST_CASE("enough injected energy moves the packet to the injected place", "[cogmap][pose_cells]") {
  PoseCells pc(PoseCellConfig{});
  pc.reset({4, 4, 0});
  for (int i = 0; i < 20; ++i) {
    pc.inject({14, 14, 4}, 0.5);
    pc.update_dynamics();
  }
  const PoseCellPoint p = pc.decode();
  CHECK(p.x == Approx(14).margin(0.3));
  CHECK(p.y == Approx(14).margin(0.3));
  CHECK(p.th == Approx(4).margin(0.3));
}
