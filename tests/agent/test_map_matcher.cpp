// Relocation against the occupancy map (agent/active/src/relocation/map_matcher.hpp): which poses a view
// leaves possible, and which policies tell look-alike poses apart.
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "haif/env/observation.hpp"
#include "haif/env/view.hpp"
#include "world_support.hpp"

namespace haif {
namespace {

using active::MapMatcher;
using test::Memory;
using test::World;
using test::seen;
using test::two_rooms;

bool contains(const std::vector<env::Pose>& poses, const env::Pose& p) {
  for (const env::Pose& q : poses)
    if (q.x == p.x && q.y == p.y && q.dir == p.dir) return true;
  return false;
}

TEST_CASE("the true pose never contradicts the map; a wrong one does", "[agent][relocation]") {
  const World world = two_rooms('r', 'r', 'r');
  const Memory m = seen(world);
  const MapMatcher matcher(m.map, m.colours, true);
  const env::Pose truth{3, 3, 3};
  const World::View v = world.view(truth);
  const active::MapAgreement right = matcher.compare(v.objects, active::tile_colours(v.rgb.data()), truth);
  CHECK(right.compared > 20);
  CHECK(right.contradicted == 0);
  CHECK(matcher.compare(v.objects, active::tile_colours(v.rgb.data()), {3, 2, 3}).contradicted > 0);
}

TEST_CASE("floor colour tells apart rooms alike in walls and doors", "[agent][relocation]") {
  const World world = two_rooms('b', 'r', 'r');
  const Memory m = seen(world);
  const env::Pose in_red{2, 2, 1}, in_blue{10, 2, 1};
  const World::View v = world.view(in_red);
  const auto by_walls = MapMatcher(m.map, m.colours, false).consistent_poses(v.objects, active::tile_colours(v.rgb.data()), m.free_cells, 0.0, 64);
  CHECK(contains(by_walls, in_red));
  CHECK(contains(by_walls, in_blue));
  const auto by_colour = MapMatcher(m.map, m.colours, true).consistent_poses(v.objects, active::tile_colours(v.rgb.data()), m.free_cells, 0.0, 64);
  CHECK(contains(by_colour, in_red));
  CHECK_FALSE(contains(by_colour, in_blue));
}

TEST_CASE("a policy that looks where look-alike poses differ separates them; one that looks elsewhere does not", "[agent][relocation]") {
  // Two red rooms; only the corridors behind their doors differ in colour.
  const World world = two_rooms('r', 'b', 'r');
  const Memory m = seen(world);
  const MapMatcher matcher(m.map, m.colours, true);
  const std::vector<env::Pose> lookalikes{{2, 2, 0}, {10, 2, 0}};
  // Turning north shows walls and red floor alike in both rooms.
  CHECK(matcher.separation(lookalikes, {env::Action::TurnLeft}) == 0.0);
  // Turning south the door is two cells ahead and closed to sight; one step on it opens onto
  // the corridor, blue behind one door and red behind the other: told apart at the second step.
  CHECK(matcher.separation(lookalikes, {env::Action::TurnRight, env::Action::Forward}) == Approx(0.5));
  // Walls alone cannot tell these rooms apart at all.
  CHECK(MapMatcher(m.map, m.colours, false).separation(lookalikes, {env::Action::TurnRight, env::Action::Forward}) == 0.0);
  // What the agent's own motion since the move has shown is the same under every pose: a view
  // from a pose it has stood at, or a step it has bumped at, tells nothing apart.
  const std::vector<MapMatcher::KnownStep> viewed_before{{false, false}, {false, true}};
  CHECK(matcher.separation(lookalikes, {env::Action::TurnRight, env::Action::Forward}, viewed_before) == 0.0);
  const std::vector<MapMatcher::KnownStep> bumped_before{{false, false}, {true, false}};
  CHECK(matcher.separation(lookalikes, {env::Action::TurnRight, env::Action::Forward}, bumped_before) == 0.0);
  // A step into a wall that one map knows and the other does not reach is told apart at once.
  CHECK(matcher.separation({{1, 2, 2}, {2, 2, 2}}, {env::Action::Forward}) == Approx(1.0));
}

}  // namespace
}  // namespace haif
