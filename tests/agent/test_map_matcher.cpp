// Relocation against the occupancy map (agent/active/src/map_matcher.hpp): which poses a view
// leaves possible, and which policies tell look-alike poses apart.
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "haif/env/observation.hpp"
#include "haif/env/view.hpp"
#include "map_matcher.hpp"

namespace haif {
namespace {

using active::Colour;
using active::FloorColours;
using active::MapMatcher;

// A small world drawn as text: '#' wall, 'r' red floor, 'b' blue floor, 'D' door; cells outside
// are walls. Views show every cell (no occlusion), which is all the matcher reads.
struct World {
  std::vector<std::string> rows;

  char at(int x, int y) const {
    if (y < 0 || y >= static_cast<int>(rows.size()) || x < 0 || x >= static_cast<int>(rows[static_cast<std::size_t>(y)].size())) return '#';
    return rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
  }

  struct View {
    std::array<env::Object, 49> objects{};
    std::vector<std::uint8_t> rgb = std::vector<std::uint8_t>(env::kViewBytes, 0);
  };

  View view(const env::Pose& pose) const {
    View v;
    for (int i = 0; i < env::kViewTiles; ++i) {
      for (int j = 0; j < env::kViewTiles; ++j) {
        const env::Vec2 w = env::view_to_world(pose, i, j);
        const char c = at(w.x, w.y);
        env::Object o = c == '#' ? env::Object::Wall : c == 'D' ? env::Object::Door : env::Object::Floor;
        if (i == 3 && j == 6) o = env::Object::Empty;  // the agent's own cell
        v.objects[static_cast<std::size_t>(i * env::kViewTiles + j)] = o;
        const Colour colour = c == 'r' ? Colour{255, 76, 76} : c == 'b' ? Colour{76, 76, 255} : Colour{100, 100, 100};
        for (int py = 0; py < env::kTilePixels; ++py)
          for (int px = 0; px < env::kTilePixels; ++px)
            for (int k = 0; k < 3; ++k)
              v.rgb[static_cast<std::size_t>(((j * env::kTilePixels + py) * env::kViewPixels + i * env::kTilePixels + px) * 3 + k)] = colour[static_cast<std::size_t>(k)];
      }
    }
    return v;
  }
};

// Two rooms alike in every wall (the second is the first moved 8 cells east, far enough that no
// view from one shows the other), each with a door south into a corridor.
World two_rooms(char second_room, char first_corridor, char second_corridor) {
  World w{{
      "##############",
      "#rrrr####XXXX#",
      "#rrrr####XXXX#",
      "#rrrr####XXXX#",
      "##D#######D###",
      "##A#######B###",
      "##A#######B###",
      "##############",
  }};
  for (std::string& row : w.rows) {
    for (char& c : row) c = c == 'X' ? second_room : c == 'A' ? first_corridor : c == 'B' ? second_corridor : c;
  }
  return w;
}

struct Memory {
  baselines::LocalMap map;
  FloorColours colours;
  std::vector<env::Vec2> free_cells;

  void see(const World& world, const env::Pose& pose) {
    const World::View v = world.view(pose);
    map.integrate(v.objects, pose);
    for (int i = 0; i < env::kViewTiles; ++i) {
      for (int j = 0; j < env::kViewTiles; ++j) {
        const env::Object o = v.objects[static_cast<std::size_t>(i * env::kViewTiles + j)];
        if (o != env::Object::Floor && o != env::Object::Door) continue;
        const env::Vec2 w = env::view_to_world(pose, i, j);
        if (o == env::Object::Floor) colours[{w.x, w.y}] = active::tile_colour(v.rgb.data(), i, j);
        bool known = false;
        for (const env::Vec2& c : free_cells) known = known || (c.x == w.x && c.y == w.y);
        if (!known) free_cells.push_back(w);
      }
    }
  }
};

bool contains(const std::vector<env::Pose>& poses, const env::Pose& p) {
  for (const env::Pose& q : poses)
    if (q.x == p.x && q.y == p.y && q.dir == p.dir) return true;
  return false;
}

// What the agent saw while exploring: every cell of both rooms and their corridors.
Memory seen(const World& world) {
  Memory m;
  // A cell the agent stands on shows as itself only from elsewhere, hence two spots per room.
  for (int dir = 0; dir < 4; ++dir) {
    for (const env::Pose& p : {env::Pose{2, 2, dir}, env::Pose{3, 3, dir}, env::Pose{10, 2, dir}, env::Pose{11, 3, dir}}) m.see(world, p);
  }
  m.see(world, {2, 4, 1});
  m.see(world, {10, 4, 1});
  return m;
}

TEST_CASE("the true pose never contradicts the map; a wrong one does", "[agent][relocation]") {
  const World world = two_rooms('r', 'r', 'r');
  const Memory m = seen(world);
  const MapMatcher matcher(m.map, m.colours, true);
  const env::Pose truth{3, 3, 3};
  const World::View v = world.view(truth);
  const active::MapAgreement right = matcher.compare(v.objects, v.rgb.data(), truth);
  CHECK(right.compared > 20);
  CHECK(right.contradicted == 0);
  CHECK(matcher.compare(v.objects, v.rgb.data(), {3, 2, 3}).contradicted > 0);
}

TEST_CASE("floor colour tells apart rooms alike in walls and doors", "[agent][relocation]") {
  const World world = two_rooms('b', 'r', 'r');
  const Memory m = seen(world);
  const env::Pose in_red{2, 2, 1}, in_blue{10, 2, 1};
  const World::View v = world.view(in_red);
  const auto by_walls = MapMatcher(m.map, m.colours, false).consistent_poses(v.objects, v.rgb.data(), m.free_cells, 0.0, 64);
  CHECK(contains(by_walls, in_red));
  CHECK(contains(by_walls, in_blue));
  const auto by_colour = MapMatcher(m.map, m.colours, true).consistent_poses(v.objects, v.rgb.data(), m.free_cells, 0.0, 64);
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
