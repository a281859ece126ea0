#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <limits>

#include "haif/cogmap/cognitive_map.hpp"
#include "haif/cogmap/synthetic_tour.hpp"
#include "haif/core/error.hpp"
#include "haif/core/rng.hpp"

using namespace haif::cogmap;

namespace {

std::vector<float> one_hot(int i, int n) {
  std::vector<float> v(static_cast<std::size_t>(n), 0.0f);
  v[static_cast<std::size_t>(i)] = 1.0f;
  return v;
}

unsigned feed(CognitiveMap& map, const std::vector<TourStep>& steps, std::size_t from = 0) {
  unsigned events = 0;
  for (std::size_t i = from; i < steps.size(); ++i)
    events |= map.on_step(steps[i].odometry, steps[i].place ? &*steps[i].place : nullptr).events;
  return events;
}

struct LoopRun {
  bool closed = false;
  int experiences = 0;
  double end_point_error = 0.0;   // how far the closing link puts the first place from where the map has it
  double last_place_error = 0.0;  // the last place relative to the first, against the truth
};

// A 25-cell square driven clockwise with a biased, noisy odometry; a place every 5 cells.
LoopRun drive_square(int relax_loops) {
  constexpr int kSide = 25, kSpacing = 5, kPlaces = 4 * kSide / kSpacing;
  CognitiveMapConfig config;
  config.experiences.relax_loops = relax_loops;
  CognitiveMap map(config);
  haif::Rng rng(20240601);
  Pose2 odometry;
  int x = 0, y = 0, dir = 0;
  LoopRun run;
  auto see = [&](int s) -> std::optional<PlaceObservation> {
    if (s % kSpacing != 0) return std::nullopt;
    return PlaceObservation{one_hot((s / kSpacing) % kPlaces, kPlaces), grid_pose(0, 0, dir)};
  };
  auto step = [&](int s) {
    const auto place = see(s);
    const StepResult r = map.on_step(odometry, place ? &*place : nullptr);
    if (r.has(kLoopClosed)) run.closed = true;
  };
  step(0);
  int s = 0;
  for (int side = 0; side < 4; ++side) {
    for (int k = 0; k < kSide; ++k) {
      x += dir == 0 ? 1 : dir == 2 ? -1 : 0;
      y += dir == 1 ? 1 : dir == 3 ? -1 : 0;
      ++s;
      odometry = compose(odometry, Pose2{1.03 + 0.02 * rng.normal(), 0.02 * rng.normal(), 0.0});
      step(s);
    }
    if (side < 3) {
      dir = (dir + 1) & 3;
      odometry = compose(odometry, Pose2{0, 0, kPi / 2 + 0.03 + 0.005 * rng.normal()});
      step(s);
    }
  }
  for (int k = 0; k < 100; ++k) map.on_step(odometry, nullptr);  // time for relaxation to settle
  const ExperienceMap& graph = map.experiences();
  run.experiences = graph.size();
  for (const Link& l : graph.links()) {
    if ((l.a == kPlaces - 1 && l.b == 0) || (l.a == 0 && l.b == kPlaces - 1)) {
      const Pose2 predicted = compose(graph.experience(l.a).pose, l.delta);
      run.end_point_error = distance_xy(predicted, graph.experience(l.b).pose);
    }
  }
  const Pose2 last = relative(graph.experience(0).pose, graph.experience(kPlaces - 1).pose);
  run.last_place_error = std::hypot(last.x - 0.0, last.y - kSpacing);
  return run;
}

}  // namespace

TEST_CASE("a grid pose is the map pose of its cell and quarter turns", "[cogmap][geometry]") {
  const Pose2 east = grid_pose(2, -3, 0), south = grid_pose(2, -3, 1), west = grid_pose(0, 0, 2), north = grid_pose(0, 0, 3);
  CHECK(east.x == 2.0);
  CHECK(east.y == -3.0);
  CHECK(east.theta == 0.0);
  CHECK(south.theta == Approx(kPi / 2));
  CHECK(west.theta == Approx(kPi));
  CHECK(north.theta == Approx(-kPi / 2));
}

TEST_CASE("a square loop with noisy odometry is closed and relaxation cuts the end-point error by 90 percent", "[cogmap][loop]") {
  const LoopRun raw = drive_square(0);
  const LoopRun relaxed = drive_square(20);
  std::printf("square loop: end-point error %.3f -> %.3f cells (%.1f %% less), last place error %.3f -> %.3f cells\n",
              raw.end_point_error, relaxed.end_point_error, 100.0 * (1.0 - relaxed.end_point_error / raw.end_point_error),
              raw.last_place_error, relaxed.last_place_error);
  CHECK(raw.closed);
  CHECK(relaxed.closed);
  CHECK(raw.experiences == 20);
  CHECK(relaxed.experiences == 20);
  CHECK(raw.end_point_error > 1.0);  // the drift is real
  CHECK(relaxed.end_point_error <= 0.1 * raw.end_point_error);
  CHECK(relaxed.last_place_error < raw.last_place_error);
}

TEST_CASE("two identical templates 10 cells apart give two experiences", "[cogmap][aliasing]") {
  const std::vector<float> same = one_hot(0, 8);
  SyntheticWalker walker({{0, 0, 4}, {10, 0, 4}}, {same, same}, 1, 1, 0);
  walker.walk_to(11, 1);
  CognitiveMap map;
  const unsigned events = feed(map, walker.steps());
  CHECK(map.view_cells().size() == 1);
  REQUIRE(map.experiences().size() == 2);
  CHECK(map.experiences().links().size() == 1);
  CHECK(map.view_cells().cell(0).experiences == std::vector<int>{0, 1});
  CHECK(map.experiences().experience(1).pose.x - map.experiences().experience(0).pose.x == Approx(10.0));
  CHECK((events & kRelocalised) == 0);
  CHECK(map.current() == 1);
}

TEST_CASE("a revisit through another door matches the existing experience", "[cogmap][revisit]") {
  SyntheticWalker walker({{10, 10, 4}, {20, 10, 4}}, {one_hot(0, 4), one_hot(1, 4)}, 7, 11, 0);
  walker.walk_to(22, 11);  // west door of P, through P, east door, corridor, into Q
  walker.walk_to(22, 16);  // out of Q's south side
  walker.walk_to(12, 16);  // along a corridor under both rooms
  const std::size_t before_return = walker.steps().size();
  walker.walk_to(12, 12);  // into P through its south door
  CognitiveMap map;
  feed(map, std::vector<TourStep>(walker.steps().begin(), walker.steps().begin() + static_cast<long>(before_return)));
  unsigned events = 0;
  for (std::size_t i = before_return; i < walker.steps().size(); ++i) {
    const TourStep& s = walker.steps()[i];
    events |= map.on_step(s.odometry, s.place ? &*s.place : nullptr).events;
  }
  CHECK(map.experiences().size() == 2);
  CHECK(map.current() == 0);
  CHECK((events & kEnteredPlace) != 0);
  CHECK((events & kNewPlace) == 0);
  CHECK((events & kRelocalised) == 0);
  REQUIRE(map.experiences().links().size() == 1);
  CHECK(map.experiences().link(0).traversals == 2);
  CHECK(map.experiences().link(0).confidence == Approx(0.75));
  // P's doors: west (entry), east (exit), south (entry), each facing out of P.
  const auto& doors = map.experiences().experience(0).doors;
  REQUIRE(doors.size() == 3);
  CHECK(doors[2].x == Approx(2));
  CHECK(doors[2].y == Approx(3));
  CHECK(doors[2].theta == Approx(kPi / 2));
  // Through P's east door lies Q, arriving at Q's west door.
  const auto through = map.places_through_door({3, 1, 0});
  REQUIRE(through.size() == 1);
  CHECK(through[0].place == 1);
  CHECK(through[0].recorded);
  REQUIRE(through[0].entry_door.has_value());
  CHECK(through[0].entry_door->x == Approx(0));
  CHECK(through[0].entry_door->y == Approx(1));
  CHECK(map.places_through_door({0, 1, kPi}).empty());
  CHECK(map.least_recently_visited_neighbour() == 1);
  const Route route = map.route_to(1);
  REQUIRE(route.steps.size() == 1);
  REQUIRE(route.steps[0].exit_door.has_value());
  CHECK(route.steps[0].exit_door->x == Approx(3));
}

TEST_CASE("without local poses a revisit through another door still matches the place", "[cogmap][revisit]") {
  SyntheticWalker walker({{10, 10, 4}, {20, 10, 4}}, {one_hot(0, 4), one_hot(1, 4)}, 7, 11, 0);
  walker.walk_to(22, 11);
  walker.walk_to(22, 16);
  walker.walk_to(12, 16);
  walker.walk_to(12, 12);
  std::vector<TourStep> steps = walker.steps();
  for (TourStep& s : steps) {
    if (s.place) s.place->local_pose.reset();  // RatSLAM's case: the place is where it was first seen
  }
  CognitiveMap map;
  const unsigned events = feed(map, steps);
  CHECK(map.experiences().size() == 2);
  CHECK(map.current() == 0);
  CHECK((events & kRelocalised) == 0);
  CHECK(map.experiences().links().size() == 1);
}

TEST_CASE("dijkstra returns the shortest route and prefers confirmed links", "[cogmap][dijkstra]") {
  ExperienceConfig config;
  ExperienceMap graph(config);
  // 0 - 1 - 2 - 3 along x (3 cells), and 0 - 4 - 3 through (1.5, 1.5) (4.24 cells).
  const Pose2 poses[5] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {1.5, 1.5, 0}};
  for (const Pose2& p : poses) graph.create(p, {}, -1);
  bool created = false;
  auto link = [&](int a, int b, int times) {
    for (int t = 0; t < times; ++t) graph.traverse(a, b, relative(poses[a], poses[b]), std::nullopt, std::nullopt, created);
  };
  link(0, 1, 1);
  link(1, 2, 1);
  link(2, 3, 1);
  link(0, 4, 1);
  link(4, 3, 1);
  PlannerConfig greedy;
  greedy.confidence_weight = 0.0;
  CHECK(graph.dijkstra(0, 3, greedy).places == std::vector<int>{0, 1, 2, 3});
  CHECK(graph.dijkstra(0, 3, greedy).cost == Approx(3.0));
  PlannerConfig per_place = greedy;
  per_place.place_cost = 2.0;  // fewer places wins: 4.24 + 2 * 2 < 3 + 3 * 2
  CHECK(graph.dijkstra(0, 3, per_place).places == std::vector<int>{0, 4, 3});
  PlannerConfig conservative;                                                        // the default weight 100
  CHECK(graph.dijkstra(0, 3, conservative).places == std::vector<int>{0, 1, 2, 3});  // all equally unconfirmed
  link(0, 4, 1);
  link(4, 3, 2);
  CHECK(graph.dijkstra(0, 3, conservative).places == std::vector<int>{0, 4, 3});
  CHECK(graph.dijkstra(0, 3, greedy).places == std::vector<int>{0, 1, 2, 3});
  CHECK(graph.dijkstra(3, 3, greedy).places == std::vector<int>{3});
  // An unlinked place is unreachable unless hypothetical edges are allowed.
  graph.create({3, 3, 0}, {}, -1);
  CHECK(graph.dijkstra(0, 5, greedy).places.empty());
  PlannerConfig guessing = greedy;
  guessing.unlinked_max_distance = 4.0;
  const Route guessed = graph.dijkstra(0, 5, guessing);
  REQUIRE(guessed.places.size() >= 2);
  CHECK(guessed.places.back() == 5);
  CHECK_FALSE(guessed.steps.back().linked);
}

TEST_CASE("a closed link is no route and no neighbour until it is walked again", "[cogmap][dijkstra]") {
  ExperienceConfig config;
  ExperienceMap graph(config);
  // 0 - 1 - 2 along x, and 0 - 3 - 2 round through (1, 2).
  const Pose2 poses[4] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 2, 0}};
  for (const Pose2& p : poses) graph.create(p, {}, -1);
  bool created = false;
  auto walk = [&](int a, int b) { graph.traverse(a, b, relative(poses[a], poses[b]), std::nullopt, std::nullopt, created); };
  walk(0, 1);
  walk(1, 2);
  walk(0, 3);
  walk(3, 2);
  PlannerConfig greedy;
  greedy.confidence_weight = 0.0;
  REQUIRE(graph.dijkstra(0, 2, greedy).places == std::vector<int>{0, 1, 2});
  CHECK(graph.close_link(2, 1));  // either end names it
  CHECK_FALSE(graph.close_link(0, 2));  // not linked
  CHECK(graph.dijkstra(0, 2, greedy).places == std::vector<int>{0, 3, 2});  // round it
  CHECK(graph.neighbours(1) == std::vector<int>{0});
  // Even a guess between near unlinked places does not take a closed link.
  PlannerConfig guessing = greedy;
  guessing.unlinked_max_distance = 4.0;
  CHECK(graph.dijkstra(0, 2, guessing).places != std::vector<int>{0, 1, 2});
  walk(1, 2);  // walked: open again
  CHECK(graph.dijkstra(0, 2, greedy).places == std::vector<int>{0, 1, 2});
}

TEST_CASE("a teleport re-localises in the first room entered", "[cogmap][relocalise]") {
  const std::vector<TourStep> tour = snake_tour(2, 3, 1, 16, 5);
  CognitiveMap map;
  feed(map, tour);
  REQUIRE(map.experiences().size() == 6);
  // The walker reappears in room 0 (interior 0..3) while odometry carries on from room 5.
  std::vector<SyntheticRoom> rooms;
  std::vector<std::vector<float>> descriptors;
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 3; ++c) rooms.push_back({c * 9, r * 9, 4});
  }
  haif::Rng rng(5);
  for (int i = 0; i < 6; ++i) {
    std::vector<float> d(16);
    for (float& v : d) v = static_cast<float>(rng.normal());
    descriptors.push_back(d);
  }
  SyntheticWalker jumped(rooms, descriptors, 2, 2, 1);
  jumped.turn(1);
  jumped.walk_to(2, 1);
  jumped.walk_to(10, 1);  // on to room 1
  const Pose2 last = tour.back().odometry;
  bool relocalised = false;
  int first_room_steps = 0;
  for (const TourStep& s : jumped.steps()) {
    const Pose2 odometry = compose(last, s.odometry);
    const StepResult r = map.on_step(odometry, s.place ? &*s.place : nullptr);
    if (s.room == 0 && !relocalised) ++first_room_steps;
    if (r.has(kRelocalised)) {
      relocalised = true;
      CHECK(s.room == 0);
    }
    if (relocalised && s.room >= 0) CHECK(map.current() == s.room);
  }
  CHECK(relocalised);
  CHECK(first_room_steps == 1);
  CHECK(map.experiences().size() == 6);  // no look-alike places were made up
}

TEST_CASE("a caller that says it is lost re-localises on entering a known room", "[cogmap][relocalise]") {
  const std::vector<TourStep> tour = snake_tour(1, 3, 1, 16, 9);
  CognitiveMap map;
  feed(map, tour);
  REQUIRE(map.experiences().size() == 3);
  haif::Rng rng(9);
  std::vector<std::vector<float>> descriptors;
  for (int i = 0; i < 3; ++i) {
    std::vector<float> d(16);
    for (float& v : d) v = static_cast<float>(rng.normal());
    descriptors.push_back(d);
  }
  // From the corridor between rooms 0 and 1, walking into room 0 while odometry says room 2.
  SyntheticWalker jumped({{0, 0, 4}, {9, 0, 4}, {18, 0, 4}}, descriptors, 6, 1, 2);
  jumped.walk_to(1, 1);
  map.set_lost(true);
  bool relocalised = false;
  for (const TourStep& s : jumped.steps()) {
    if (map.on_step(compose(tour.back().odometry, s.odometry), s.place ? &*s.place : nullptr).has(kRelocalised))
      relocalised = true;
  }
  CHECK(relocalised);
  CHECK(map.current() == 0);
  CHECK(map.experiences().size() == 3);
}

TEST_CASE("observations remembered in a place are found again", "[cogmap][queries]") {
  CognitiveMap map;
  const std::vector<TourStep> tour = snake_tour(1, 3, 1, 8, 3);
  std::size_t i = 0;
  for (; i < tour.size() && map.experiences().size() < 2; ++i)
    map.on_step(tour[i].odometry, tour[i].place ? &*tour[i].place : nullptr);
  map.remember_observation("white_tile");
  map.remember_observation("white_tile");
  feed(map, tour, i);
  CHECK(map.places_with_observation("white_tile") == std::vector<int>{1});
  CHECK(map.places_with_observation("red_ball").empty());
}

TEST_CASE("bad step input is refused and leaves the map as it was", "[cogmap][errors]") {
  CognitiveMap map;
  const std::vector<TourStep> tour = snake_tour(1, 2, 1, 8, 4);
  feed(map, tour);
  const std::string before = map.to_text();
  const PlaceObservation wrong_size{std::vector<float>(5, 1.0f), std::nullopt};
  CHECK_THROWS_WITH(map.on_step(tour.back().odometry, wrong_size), Catch::Contains("5 values") && Catch::Contains("8"));
  const PlaceObservation empty{{}, std::nullopt};
  CHECK_THROWS_AS(map.on_step(tour.back().odometry, empty), haif::Error);
  CHECK_THROWS_AS(map.on_step(Pose2{std::nan(""), 0, 0}), haif::Error);
  PlaceObservation not_finite{std::vector<float>(8, 1.0f), std::nullopt};
  not_finite.descriptor[3] = std::numeric_limits<float>::infinity();
  CHECK_THROWS_AS(map.on_step(tour.back().odometry, not_finite), haif::Error);
  const PlaceObservation bad_pose{std::vector<float>(8, 1.0f), Pose2{0, std::nan(""), 0}};
  CHECK_THROWS_AS(map.on_step(tour.back().odometry, bad_pose), haif::Error);
  CHECK(map.to_text() == before);
  CHECK_THROWS_AS(map.route_to(7), haif::Error);
}

TEST_CASE("the same input gives the same map byte for byte", "[cogmap][determinism]") {
  const std::vector<TourStep> tour = snake_tour(3, 3, 3, 32, 21);
  CognitiveMap a, b;
  feed(a, tour);
  feed(b, tour);
  CHECK(a.experiences().size() == 9);
  CHECK(a.experiences().links().size() == 12);
  CHECK(a.to_text() == b.to_text());
}
