// The floor the egocentric model predicts (agent/active/src/predicted_floor.hpp), from
// hand-written imaginations: what a paper-preset agent maps, routes over and calls explored.
#include <optional>

#include <catch2/catch.hpp>

#include "imagination_support.hpp"
#include "policies.hpp"
#include "predicted_floor.hpp"

namespace haif {
namespace {

using env::Action;
using test::imagined;

const env::Pose kEast{0, 0, 0};  // heading 0 steps +x

TEST_CASE("forward steps before the first predicted collision are floor, the colliding one is not", "[agent][floor]") {
  active::PredictedFloor floor;
  floor.stand(kEast);
  const std::vector<active::Policy> straight = {{Action::Forward, Action::Forward, Action::Forward, Action::Forward}};
  floor.note(kEast, straight, imagined({{0.1f, 0.2f, 0.9f, 0.0f}}), 0.5f);
  CHECK(floor.floor(1, 0));
  CHECK(floor.floor(2, 0));
  CHECK_FALSE(floor.floor(3, 0));  // predicted to collide
  CHECK_FALSE(floor.floor(4, 0));  // behind the predicted wall: never imagined
  CHECK(floor.floor(0, 0));        // stood on
  CHECK(floor.unvisited_floor(2, 0));
  CHECK_FALSE(floor.unvisited_floor(0, 0));
}

TEST_CASE("a cell keeps what was predicted from nearest, and a nearer prediction overrules a farther one", "[agent][floor]") {
  active::PredictedFloor floor;
  // Two steps away, round a turn: predicted floor.
  floor.note(kEast, {{Action::TurnLeft, Action::Forward}}, imagined({{0.0f, 0.1f}}), 0.5f);
  CHECK(floor.floor(0, -1));
  // Facing it from the same cell (one action away): predicted wall, which wins.
  const env::Pose north{0, 0, 3};
  floor.note(north, {{Action::Forward}}, imagined({{0.9f}}), 0.5f);
  CHECK_FALSE(floor.floor(0, -1));
  // A farther look later does not undo it.
  floor.note(kEast, {{Action::TurnLeft, Action::Forward}}, imagined({{0.0f, 0.1f}}), 0.5f);
  CHECK_FALSE(floor.floor(0, -1));
  // A bump is sensed, nearer than any imagination: predicted floor ahead, then bumped into.
  floor.note(kEast, {{Action::Forward}}, imagined({{0.1f}}), 0.5f);
  REQUIRE(floor.floor(1, 0));
  floor.bumped(kEast);
  CHECK_FALSE(floor.floor(1, 0));
  floor.note(kEast, {{Action::Forward}}, imagined({{0.1f}}), 0.5f);
  CHECK_FALSE(floor.floor(1, 0));
}

TEST_CASE("a bump into a cell once stood on says the maze changed: no route through it until it is stood on again", "[agent][floor]") {
  // A corridor east (0,0) -> (1,0) -> (2,0), walked both ways; then the door at (1,0) is walled up.
  active::PredictedFloor floor;
  for (int x = 0; x <= 2; ++x) floor.stand(env::Pose{x, 0, 0});
  CHECK(floor.route_to(kEast, 2, 0));
  floor.bumped(kEast);
  CHECK_FALSE(floor.floor(1, 0));
  CHECK_FALSE(floor.route_to(kEast, 2, 0));  // the only way led through it
  CHECK(floor.visited(1, 0));                // what was stood on is still remembered
  floor.stand(env::Pose{1, 0, 0});           // standing there again proves it floor
  CHECK(floor.floor(1, 0));
}

TEST_CASE("routes lead over predicted floor to the nearest cells not yet reached, and a goal route into its cell", "[agent][floor]") {
  active::PredictedFloor floor(1);
  // A corridor east of the start, 5 cells long, all predicted floor.
  floor.stand(kEast);
  const std::vector<active::Policy> corridor = {{Action::Forward, Action::Forward, Action::Forward, Action::Forward, Action::Forward}};
  floor.note(kEast, corridor, imagined({{0.0f, 0.0f, 0.0f, 0.0f, 0.0f}}), 0.5f);
  CHECK(floor.reached(1, 0));  // next to a cell stood on
  CHECK_FALSE(floor.reached(2, 0));
  const std::vector<active::Policy> routes = floor.routes_to_unvisited(kEast, 2);
  REQUIRE(routes.size() == 2);
  CHECK(routes[0] == active::Policy{Action::Forward, Action::Forward});
  CHECK(routes[1] == active::Policy(5, Action::Forward));  // the next target lies more than 2 cells on
  // Once walked, nothing is left to reach.
  for (int x = 1; x <= 5; ++x) floor.stand({x, 0, 0});
  CHECK_FALSE(floor.unvisited_reachable(kEast));
  // A goal seen at the corridor's end, beyond the predicted floor, is entered from its last cell.
  const std::optional<active::Policy> to_goal = floor.route_to(kEast, 6, 0);
  REQUIRE(to_goal);
  CHECK(*to_goal == active::Policy(6, Action::Forward));
  CHECK_FALSE(floor.route_to(kEast, 0, 3));  // no known floor leads there
}

// A room 3 cells deep east of the start, its far wall predicted on rows -3..3 (as the L-shaped
// policies' forward legs meet it), the rows beyond 3 never imagined.
active::PredictedFloor room_ahead(bool view_reach) {
  active::PredictedFloor floor(1, 0.5F, view_reach);
  floor.stand(kEast);
  for (int y = -3; y <= 3; ++y) {
    floor.note(env::Pose{0, y, 0}, {{Action::Forward, Action::Forward, Action::Forward, Action::Forward}}, imagined({{0.0f, 0.0f, 0.0f, 0.9f}}), 0.5f);
  }
  floor.look(kEast);
  return floor;
}

TEST_CASE("with view_reach, floor a view showed is reached, a predicted wall hides what lies behind, and the edge of the imagined floor is still to explore", "[agent][floor]") {
  active::PredictedFloor floor = room_ahead(true);
  CHECK(floor.reached(3, 0));   // three cells ahead, shown by the view
  CHECK(floor.reached(3, -2));
  CHECK(floor.reached(4, 0));   // the wall itself is shown
  CHECK_FALSE(floor.reached(5, 0));  // behind the predicted wall
  CHECK_FALSE(floor.reached(6, 1));
  CHECK_FALSE(floor.unvisited_floor(2, 0));  // shown, every neighbour imagined
  CHECK(floor.unvisited_floor(3, 3));        // shown, but beside (3, 4), which nothing imagined
  CHECK(floor.unvisited_floor(3, 0));        // beside a wall predicted 4 actions away: looked at from near
  // A wall predicted one action away is trusted.
  floor.note(env::Pose{3, 0, 0}, {{Action::Forward}}, imagined({{0.9f}}), 0.5f);
  CHECK_FALSE(floor.unvisited_floor(3, 0));
  // W1 over this floor: the view stood in shows nothing new; facing south shows the unknown.
  CHECK(floor.view_gain({kEast}) == 0.0);
  CHECK(floor.view_gain({env::Pose{0, 0, 1}}) > 0.0);
  // Each cell counts once per policy, the sum divided by its poses.
  const double south = floor.view_gain({env::Pose{0, 0, 1}});
  CHECK(floor.view_gain({env::Pose{0, 0, 1}, env::Pose{0, 0, 1}}) == Approx(south / 2));
  // Without it, a cell is reached only next to one stood on (the routes walk to the far wall).
  active::PredictedFloor stood_only = room_ahead(false);
  CHECK(stood_only.reached(1, 0));
  CHECK_FALSE(stood_only.reached(3, 0));
  CHECK(stood_only.unvisited_floor(2, 0));
}

}  // namespace
}  // namespace haif
