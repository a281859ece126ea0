// Rooms read from the predicted floor (agent/active/src/predicted_rooms.hpp), the paper preset's
// map of one place per room: hand-made floors with known answers.
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "imagination_support.hpp"
#include "places.hpp"
#include "predicted_rooms.hpp"
#include "test_support.hpp"
#include "world_support.hpp"

namespace haif {
namespace {

using env::Action;

// Two 3x3 rooms joined by a corridor five cells long, one cell wide.
const test::World kTwoRooms{{
    "#############",
    "#rrr#####bbb#",
    "#rrr.....bbb#",
    "#rrr#####bbb#",
    "#############",
}};

// The floor a walk over every floor cell of `world` leaves, as if each had been stood on.
active::PredictedFloor walked_floor(const test::World& world) {
  active::PredictedFloor floor;
  for (int y = 0; y < static_cast<int>(world.rows.size()); ++y) {
    for (int x = 0; x < static_cast<int>(world.rows[static_cast<std::size_t>(y)].size()); ++x) {
      if (world.at(x, y) != '#') floor.stand({x, y, 0});
    }
  }
  return floor;
}

struct PredictedFloorWalker {
  models::PlaceModel model{test::source_dir() + "/weights/allo.pt"};
  active::AgentConfig config;
  active::Places places{model, config};

  // One step of the paper preset's place update at `pose`; the place it reports.
  int at(const active::PredictedFloor& floor, const env::Pose& pose, int extent) {
    const active::RoomCue cue = active::predicted_room_cue(floor, places, pose, extent);
    const int current = places.current();
    const bool has_room = current >= 0 && active::place_has_predicted_room(floor, places, current);
    const test::World::View v = kTwoRooms.view(pose);
    return places.observe_room(v.rgb.data(), pose, cue.in_room, cue.owner, has_room).place;
  }
};

TEST_CASE("floor in 2x2 blocks is a room, a corridor one cell wide is not", "[agent][places]") {
  const active::PredictedFloor floor = walked_floor(kTwoRooms);
  for (int x = 1; x <= 3; ++x) CHECK(active::predicted_room_cell(floor, x, 2));
  for (int x = 4; x <= 8; ++x) CHECK_FALSE(active::predicted_room_cell(floor, x, 2));
  for (int x = 9; x <= 11; ++x) CHECK(active::predicted_room_cell(floor, x, 1));
  CHECK_FALSE(active::predicted_room_cell(floor, 4, 1));  // a wall
}

TEST_CASE("a walk through two rooms gives each its place, the corridor keeps the place it was entered from", "[agent][places]") {
  const active::PredictedFloor floor = walked_floor(kTwoRooms);
  PredictedFloorWalker walker;
  std::vector<int> reported;
  for (int x = 1; x <= 10; ++x) reported.push_back(walker.at(floor, {x, 2, 0}, 3));
  for (int x = 9; x >= 2; --x) reported.push_back(walker.at(floor, {x, 2, 2}, 3));
  const std::vector<int> expected = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1,  // east: room A, the corridor, room B
                                     1, 1, 1, 1, 1, 1, 0, 0};      // west: room B, the corridor, back in A
  CHECK(reported == expected);
  CHECK(walker.places.size() == 2);
  CHECK(walker.places.room_owner(2, 2) == 0);
  CHECK(walker.places.room_owner(10, 2) == 1);
  CHECK(walker.places.room_owner(6, 2) == -1);  // corridor cells lend no room
}

TEST_CASE("side walls mistaken for floor along a corridor join two rooms only without the room extent", "[agent][places]") {
  // The corridor seen from afar: its lower side walls predicted floor, so 2x2 blocks run along it.
  active::PredictedFloor floor = walked_floor(kTwoRooms);
  const std::vector<active::Policy> along = {{Action::Forward, Action::Forward, Action::Forward, Action::Forward, Action::Forward}};
  floor.note({3, 3, 0}, along, test::imagined({{0.0f, 0.0f, 0.0f, 0.0f, 0.0f}}), 0.5f);
  REQUIRE(active::predicted_room_cell(floor, 6, 2));
  for (const int extent : {3, 12}) {
    PredictedFloorWalker walker;
    walker.at(floor, {2, 2, 0}, extent);
    walker.at(floor, {2, 1, 3}, extent);
    // Room B entered by another way than this corridor.
    const int in_b = walker.at(floor, {10, 1, 1}, extent);
    if (extent == 3) {
      CHECK(in_b == 1);  // a room of its own
    } else {
      CHECK(in_b == 0);  // merged with room A through the mistaken floor
    }
  }
}

TEST_CASE("a room entered at a corner finds the place that stood at its far side, whatever the model guessed beyond its wall", "[agent][places]") {
  // A 4x4 room; its top wall mistaken for floor two cells deep (a 2x2 block joined to the room).
  const test::World room{{
      "######",
      "######",
      "######",
      "######",
      "######",
      "#rrrr#",
      "#rrrr#",
      "#rrrr#",
      "#rrrr#",
      "######",
  }};
  active::PredictedFloor floor = walked_floor(room);
  const std::vector<active::Policy> north = {{Action::Forward, Action::Forward}};
  floor.note({1, 5, 3}, north, test::imagined({{0.0f, 0.0f}}), 0.5f);
  floor.note({2, 5, 3}, north, test::imagined({{0.0f, 0.0f}}), 0.5f);
  REQUIRE(active::predicted_room_cell(floor, 1, 4));
  models::PlaceModel model{test::source_dir() + "/weights/allo.pt"};
  const active::AgentConfig config;
  active::Places places{model, config};
  const test::World::View v = room.view({1, 8, 0});
  places.observe_room(v.rgb.data(), {1, 8, 0}, true, -1, std::nullopt);  // the room's first place, standing at its bottom
  REQUIRE(places.room_owner(1, 8) == 0);
  // Back at the top corner: the room is the cells near the agent's, not a box grown from it (one
  // grown towards the mistaken floor first stopped short of the bottom row and began a new place).
  CHECK(active::predicted_room_cue(floor, places, {1, 5, 3}, 4).owner == 0);
  CHECK(active::predicted_room_cue(floor, places, {4, 5, 0}, 4).owner == 0);
  CHECK(active::predicted_room_cue(floor, places, {4, 5, 0}, 3).owner == -1);  // (1, 8) is 3 cells off
}

TEST_CASE("a place begun on a cell taken for room floor for one look gives way to the room beyond", "[agent][places]") {
  // The corridor's last cell before room B, its side wall predicted floor: a 2x2 block with B.
  active::PredictedFloor floor = walked_floor(kTwoRooms);
  floor.note({9, 3, 2}, {{Action::Forward}}, test::imagined({{0.0f}}), 0.5f);
  REQUIRE(active::predicted_room_cell(floor, 8, 2));
  PredictedFloorWalker walker;
  for (int x = 1; x <= 7; ++x) walker.at(floor, {x, 2, 0}, 3);
  CHECK(walker.at(floor, {8, 2, 0}, 3) == 1);  // begun a step early
  // The next look puts the wall back; the place begun on it has no room yet, so room B is its own.
  floor.note({8, 2, 1}, {{Action::Forward}}, test::imagined({{1.0f}}), 0.5f);
  REQUIRE_FALSE(active::predicted_room_cell(floor, 8, 2));
  CHECK(walker.at(floor, {9, 2, 0}, 3) == 1);
  CHECK(walker.at(floor, {10, 2, 0}, 3) == 1);
  CHECK(walker.places.size() == 2);
}

TEST_CASE("one probe that calls a door's side wall floor makes no room; one unsure probe of a room's floor unmakes none", "[agent][places]") {
  // The probes of the paper preset's neighbours: ahead, either side, diagonally ahead either side.
  const std::vector<active::Policy> probes{{Action::Forward},
                                           {Action::TurnLeft, Action::Forward},
                                           {Action::TurnRight, Action::Forward},
                                           {Action::Forward, Action::TurnLeft, Action::Forward},
                                           {Action::Forward, Action::TurnRight, Action::Forward}};
  const auto walk_corridor = [](active::PredictedFloor& floor) {
    for (int x = 4; x <= 8; ++x) floor.stand({x, 2, 0});
  };
  // On the corridor's last cell, facing room B: its left wall called floor at 0.35.
  const models::Imagination at_door = test::imagined({{0.0f}, {0.0f, 0.35f}, {0.0f, 0.95f}, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}});
  active::PredictedFloor floor(0, 0.3f), one_look(0, 0.5f);
  for (active::PredictedFloor* f : {&floor, &one_look}) {
    walk_corridor(*f);
    f->note_probes({8, 2, 0}, probes, at_door, 0.5f);
  }
  CHECK(floor.floor(8, 1));  // routes still take it for floor
  CHECK_FALSE(floor.room_floor(8, 1));
  CHECK_FALSE(active::predicted_room_cell(floor, 8, 2));
  CHECK(active::predicted_room_cell(one_look, 8, 2));  // the door would begin a place
  // A look from the cell before called that wall a wall: the mean stays above the threshold.
  one_look.note_probes({7, 2, 0}, probes, test::imagined({{0.0f}, {0.0f, 0.9f}, {0.0f, 0.9f}, {0.0f, 0.0f, 0.9f}, {0.0f, 0.0f, 0.9f}}), 0.5f);
  CHECK_FALSE(one_look.room_floor(8, 1));
  // Room B's first cell: its left neighbour, called floor from the door, now unsure (0.35) once.
  floor.stand({9, 2, 0});
  floor.note_probes({9, 2, 0}, probes, test::imagined({{0.0f}, {0.0f, 0.35f}, {0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}}), 0.5f);
  CHECK(floor.room_floor(9, 1));
  CHECK(active::predicted_room_cell(floor, 9, 2));
}

}  // namespace
}  // namespace haif
