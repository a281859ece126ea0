// Places and their regions (agent/active/src/places.hpp), with the shipped place model on a
// hand-made world.
#include <catch2/catch.hpp>

#include "places.hpp"
#include "rooms.hpp"
#include "test_support.hpp"
#include "world_support.hpp"

namespace haif {
namespace {

using active::PlaceUpdate;

models::PlaceModel shipped_place_model() { return models::PlaceModel(test::source_dir() + "/weights/allo.pt"); }

PlaceUpdate observe_at(active::Places& places, const test::World& world, const env::Pose& pose, int claimant) {
  const test::World::View v = world.view(pose);
  return places.observe(v.rgb.data(), pose, claimant, false);
}

TEST_CASE("the first view begins place 0 at its pose, and cells belong to the place first stood on them", "[agent][places]") {
  models::PlaceModel model = shipped_place_model();
  const active::AgentConfig config;
  active::Places places(model, config);
  const test::World world = test::two_rooms('r', 'b', 'r');
  const PlaceUpdate first = observe_at(places, world, {2, 2, 0}, -1);
  CHECK(first.created);
  CHECK(first.place == 0);
  CHECK(places.current() == 0);
  CHECK(places.place(0).origin == env::Pose{2, 2, 0});
  CHECK(places.place(0).belief.views() == 1);
  // A young place is never left: min_place_views views come first.
  const PlaceUpdate second = observe_at(places, world, {3, 2, 0}, -1);
  CHECK(second.place == 0);
  CHECK_FALSE(second.created);
  CHECK(places.owner(2, 2) == 0);
  CHECK(places.owner(3, 2) == 0);
  CHECK(places.owner(4, 2) == -1);
  CHECK(places.place(0).cells == 2);
  const env::Pose there{4, 3, 1};
  CHECK(places.map_pose(0, places.local(0, there)) == there);
}

TEST_CASE("a surprise begins a new place only in a region no place claims", "[agent][places]") {
  models::PlaceModel model = shipped_place_model();
  active::AgentConfig config;
  config.boundary_error = 1e-9;  // every view surprises
  config.min_place_views = 1;
  active::Places places(model, config);
  const test::World world = test::two_rooms('r', 'b', 'r');
  observe_at(places, world, {2, 2, 0}, -1);
  const PlaceUpdate unclaimed = observe_at(places, world, {10, 2, 0}, -1);
  CHECK(unclaimed.boundary);
  CHECK(unclaimed.created);
  CHECK(unclaimed.place == 1);
  // Back in the first room, which place 0 claims: memory or the current place, never a third.
  const PlaceUpdate claimed = observe_at(places, world, {3, 3, 0}, 0);
  CHECK(claimed.boundary);
  CHECK_FALSE(claimed.created);
  CHECK(places.size() == 2);
  // Without remembered places every surprise is a new place.
  config.remembered_places = false;
  CHECK(observe_at(places, world, {3, 2, 0}, 0).created);
}

TEST_CASE("a region is claimed by the place that stood on most of its cells; a door by its owner", "[agent][places]") {
  models::PlaceModel model = shipped_place_model();
  active::AgentConfig config;
  config.boundary_error = 1e-9;
  config.min_place_views = 1;
  const test::World world = test::two_rooms('r', 'b', 'r');
  const test::Memory memory = test::seen(world);
  active::Places places(model, config);
  observe_at(places, world, {2, 2, 0}, -1);
  observe_at(places, world, {3, 2, 0}, 0);
  observe_at(places, world, {10, 2, 0}, -1);  // place 1 begins in the second room
  REQUIRE(places.size() == 2);
  CHECK(active::region_claimant(memory.map, places, {4, 3, 0}) == 0);
  CHECK(active::region_claimant(memory.map, places, {12, 1, 2}) == 1);
  CHECK(active::region_claimant(memory.map, places, {2, 5, 1}) == -1);  // the corridor behind a door
  CHECK(active::region_claimant(memory.map, places, {2, 4, 1}) == -1);  // a door nobody stood on
  observe_at(places, world, {2, 4, 1}, 0);
  CHECK(active::region_claimant(memory.map, places, {2, 4, 1}) == places.owner(2, 4));
}

// One "room_floor" step: the view folded into the memory, then the place of the room stood in.
PlaceUpdate walk_to(active::Places& places, test::Memory& memory, const test::World& world, const env::Pose& pose) {
  memory.see(world, pose);
  const active::RoomCue cue = active::room_cue(memory.map, memory.colours, places, pose);
  const test::World::View v = world.view(pose);
  return places.observe_room(v.rgb.data(), pose, cue.in_room, cue.owner);
}

TEST_CASE("room_floor: one place per room; corridors keep the place they were entered from", "[agent][places]") {
  models::PlaceModel model = shipped_place_model();
  const active::AgentConfig config;
  REQUIRE(config.place_boundary == active::PlaceBoundary::RoomFloor);
  const test::World world = test::corridor_between_rooms();
  test::Memory memory;
  active::Places places(model, config);
  // From the red room the blue one shows through the open corridor: seen, not entered.
  CHECK(walk_to(places, memory, world, {2, 2, 0}).created);
  CHECK(walk_to(places, memory, world, {4, 2, 0}).place == 0);
  REQUIRE(memory.colours.count({10, 2}) == 1);
  CHECK(active::room_cue(memory.map, memory.colours, places, {10, 2, 0}).owner == -1);
  for (int x = 5; x <= 9; ++x) {
    const PlaceUpdate u = walk_to(places, memory, world, {x, 2, 0});
    CHECK(u.place == 0);
    CHECK_FALSE(u.boundary);
  }
  const PlaceUpdate entered = walk_to(places, memory, world, {10, 2, 0});
  CHECK(entered.created);
  CHECK(entered.place == 1);
  CHECK(walk_to(places, memory, world, {12, 2, 0}).place == 1);
  for (int x = 9; x >= 5; --x) CHECK(walk_to(places, memory, world, {x, 2, 2}).place == 1);
  const PlaceUpdate back = walk_to(places, memory, world, {4, 2, 2});
  CHECK(back.recognised);
  CHECK(back.place == 0);
  CHECK(places.size() == 2);
}

TEST_CASE("room_floor: a place begun in a corridor becomes the first room's", "[agent][places]") {
  models::PlaceModel model = shipped_place_model();
  const active::AgentConfig config;
  const test::World world = test::corridor_between_rooms();
  test::Memory memory;
  active::Places places(model, config);
  CHECK(walk_to(places, memory, world, {6, 2, 2}).created);
  CHECK(walk_to(places, memory, world, {5, 2, 2}).place == 0);
  const PlaceUpdate room = walk_to(places, memory, world, {4, 2, 2});
  CHECK(room.place == 0);
  CHECK_FALSE(room.created);
  for (int x = 5; x <= 9; ++x) walk_to(places, memory, world, {x, 2, 0});
  CHECK(walk_to(places, memory, world, {10, 2, 0}).created);
  CHECK(places.size() == 2);
}

}  // namespace
}  // namespace haif
