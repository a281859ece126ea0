// The small owners of a decision, each on its own rules: the commitment, the goal routing over
// places, the fallbacks' order and the goal sighting. No episode, no model.
#include <catch2/catch.hpp>

#include "commitment.hpp"
#include "fallbacks.hpp"
#include "haif/core/error.hpp"
#include "place_routing.hpp"
#include "world/goal_sighting.hpp"
#include "world/tile_world.hpp"

namespace haif {
namespace {

using env::Action;

active::Candidate candidate(active::Policy actions) { return active::make_candidate(env::Pose{0, 0, 0}, std::move(actions), active::CandidateKind::Local); }

const auto kOpen = [](int, int) { return true; };

TEST_CASE("a commitment executes its steps, then stops; a surprise or a refused cell ends it at once", "[agent][commitment]") {
  active::Commitment c;
  CHECK_FALSE(c.active());
  c.begin(candidate({Action::Forward, Action::TurnLeft, Action::Forward, Action::Forward, Action::Forward}), 3, {"FLFFF", active::CandidateKind::Local, -2.0, 1.5, 1.5});
  REQUIRE(c.active());
  CHECK(c.decision().policy == "FLFFF");
  // Steps 2 and 3 of 3 (the first was taken when it was chosen), then planning again.
  CHECK(c.next({1, 0, 0}, false, kOpen) == Action::TurnLeft);
  CHECK(c.next({1, 0, 3}, false, kOpen) == Action::Forward);
  CHECK_FALSE(c.next({1, -1, 3}, false, kOpen).has_value());
  CHECK_FALSE(c.active());

  c.begin(candidate({Action::Forward, Action::Forward, Action::Forward}), 3, {});
  CHECK_FALSE(c.next({1, 0, 0}, true, kOpen).has_value());  // surprised
  CHECK_FALSE(c.active());

  // A forward step into a cell the world refuses ends it; a turn does not ask.
  c.begin(candidate({Action::Forward, Action::Forward, Action::TurnRight}), 3, {});
  const auto wall_at_2_0 = [](int x, int y) { return !(x == 2 && y == 0); };
  CHECK_FALSE(c.next({1, 0, 0}, false, wall_at_2_0).has_value());
  c.begin(candidate({Action::Forward, Action::TurnRight, Action::Forward}), 3, {});
  CHECK(c.next({1, 0, 0}, false, wall_at_2_0) == Action::TurnRight);
}

TEST_CASE("routing by places goes door by door, passes a door stood on, and gives up after a loop", "[agent][place_routing]") {
  active::PlaceRouting routing;
  const std::vector<active::PlaceHop> hops{{0, env::Vec2{5, 5}}, {1, env::Vec2{4, 2}}, {2, env::Vec2{8, 2}}};
  REQUIRE(routing.count_entry(0));
  // Another experience of the place it stands in is skipped: the next place's door is the target.
  CHECK(routing.next_door(hops, 0, {1, 1, 0}) == env::Vec2{4, 2});
  // Standing on that door passes it: the one after is the target now, and stays so.
  CHECK(routing.next_door(hops, 0, {4, 2, 0}) == env::Vec2{8, 2});
  CHECK(routing.next_door(hops, 0, {5, 2, 0}) == env::Vec2{8, 2});
  // An unknown place or a hop without a door: straight to the goal.
  CHECK_FALSE(routing.next_door({{-1, env::Vec2{1, 1}}}, 0, {0, 0, 0}).has_value());
  CHECK_FALSE(routing.next_door({{1, std::nullopt}}, 0, {0, 0, 0}).has_value());
  // Entering a place the third time while routing is a loop, for good.
  REQUIRE(routing.count_entry(1));
  REQUIRE(routing.count_entry(0));
  REQUIRE(routing.count_entry(1));
  CHECK_FALSE(routing.count_entry(0));
  CHECK_FALSE(routing.count_entry(2));
}

TEST_CASE("a place entered anew clears the doors passed in the last one", "[agent][place_routing]") {
  active::PlaceRouting routing;
  const std::vector<active::PlaceHop> hops{{1, env::Vec2{4, 2}}, {2, env::Vec2{8, 2}}};
  routing.count_entry(0);
  CHECK(routing.next_door(hops, 0, {4, 2, 0}) == env::Vec2{8, 2});
  routing.count_entry(1);
  routing.count_entry(0);
  CHECK(routing.next_door(hops, 0, {1, 1, 0}) == env::Vec2{4, 2});
}

TEST_CASE("fallbacks are tried in the config's order and the first that acts decides", "[agent][fallbacks]") {
  const active::Fallbacks fallbacks(active::load_agent_config("", {"fallbacks=[\"ego_push\",\"grow_lookahead\"]"}).fallbacks);
  REQUIRE(fallbacks.order() == std::vector<active::Fallback>{active::Fallback::EgoPush, active::Fallback::GrowLookahead});
  std::vector<active::Fallback> tried;
  const auto only_grow_acts = [&](active::Fallback f) -> std::optional<int> {
    tried.push_back(f);
    return f == active::Fallback::GrowLookahead ? std::optional<int>(7) : std::nullopt;
  };
  CHECK(fallbacks.first<int>(only_grow_acts) == 7);
  CHECK(tried == fallbacks.order());
  const auto none_acts = [](active::Fallback) -> std::optional<int> { return std::nullopt; };
  CHECK_FALSE(fallbacks.first<int>(none_acts).has_value());
  CHECK_THROWS_AS(active::load_agent_config("", {"fallbacks=[\"ego_push\",\"teleport\"]"}), ConfigError);
}

TEST_CASE("a goal is where a view last showed a preferred tile, in the map frame, until forgotten", "[agent][goal]") {
  const active::GoalPreference white({235, 235, 235}, {255, 255, 255});
  active::GoalSighting sighting(white);
  std::vector<std::uint8_t> rgb(env::kViewBytes, 40);
  sighting.look(rgb.data(), {0, 0, 0});
  CHECK_FALSE(sighting.cell().has_value());
  // A white tile two cells ahead (view column 3, row 4) of an agent at (3, 1) facing east.
  for (int py = 0; py < env::kTilePixels; ++py) {
    for (int px = 0; px < env::kTilePixels; ++px) {
      for (int k = 0; k < 3; ++k) rgb[static_cast<std::size_t>(((4 * env::kTilePixels + py) * env::kViewPixels + 3 * env::kTilePixels + px) * 3 + k)] = 255;
    }
  }
  sighting.look(rgb.data(), {3, 1, 0});
  REQUIRE(sighting.cell().has_value());
  CHECK(*sighting.cell() == env::Vec2{5, 1});
  std::vector<std::uint8_t> dark(env::kViewBytes, 40);
  sighting.look(dark.data(), {0, 0, 0});  // not seen now: still remembered
  CHECK(sighting.cell().has_value());
  sighting.forget();
  CHECK_FALSE(sighting.cell().has_value());
}

TEST_CASE("on decoded tiles the goal route leads to a cell the map holds as the goal now", "[agent][goal]") {
  active::TileWorld world;
  const std::vector<std::uint8_t> rgb(env::kViewBytes, 0);
  active::ViewCells cells;
  cells.fill(env::Object::Floor);
  cells[3 * env::kViewTiles + 6] = env::Object::Empty;  // the agent's own cell
  cells[3 * env::kViewTiles + 4] = env::Object::Goal;   // two cells ahead
  world.observe(cells, rgb.data(), {0, 0, 0});
  REQUIRE(world.goal().has_value());
  CHECK_FALSE(world.goal()->remembered);
  CHECK(world.route_to_goal({0, 0, 0}) == active::Policy{Action::Forward, Action::Forward});
  // A later view shows floor there (after a wrong relocation, say): no goal is left to route to,
  // though one was seen.
  cells[3 * env::kViewTiles + 4] = env::Object::Floor;
  world.observe(cells, rgb.data(), {0, 0, 0});
  CHECK(world.goal().has_value());
  CHECK_FALSE(world.route_to_goal({0, 0, 0}).has_value());
}

}  // namespace
}  // namespace haif
