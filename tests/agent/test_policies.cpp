// The candidate policies (agent/active/src/policies.hpp, candidates.hpp, frontier.hpp) on
// hand-built maps.
#include <algorithm>
#include <set>
#include <string>

#include <catch2/catch.hpp>

#include "candidates.hpp"
#include "frontier.hpp"
#include "haif/env/view.hpp"
#include "policies.hpp"

namespace haif {
namespace {

using env::Action;

std::string actions_text(const active::Policy& p) {
  std::string s;
  for (Action a : p) s += a == Action::Forward ? 'F' : a == Action::TurnLeft ? 'L' : 'R';
  return s;
}

// A map of known cells drawn as text: '.' floor, '#' wall, ' ' unknown; row y, column x.
baselines::LocalMap drawn_map(const std::vector<std::string>& rows) {
  baselines::LocalMap map;
  for (int y = 0; y < static_cast<int>(rows.size()); ++y) {
    for (int x = 0; x < static_cast<int>(rows[static_cast<std::size_t>(y)].size()); ++x) {
      const char c = rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
      if (c == ' ') continue;
      // The agent at (x, y) facing east sees its own cell as view cell (3, 6): mark that one only.
      std::array<env::Object, 49> objects;
      objects.fill(env::Object::Unseen);
      objects[static_cast<std::size_t>(3 * env::kViewTiles + 5)] = c == '#' ? env::Object::Wall : env::Object::Floor;
      map.integrate(objects, env::Pose{x - 1, y, 0});
    }
  }
  return map;
}

TEST_CASE("L-shaped policies of lookahead 1 reach the corners of the two quadrants ahead", "[agent][policies]") {
  std::set<std::string> ahead;
  for (const active::Policy& p : active::l_shaped_policies(1, false)) ahead.insert(actions_text(p));
  CHECK(ahead == std::set<std::string>{"F", "LF", "LFRF", "FLF", "RF", "RFLF", "FRF"});
  std::set<std::string> all;
  for (const active::Policy& p : active::l_shaped_policies(1, true)) all.insert(actions_text(p));
  CHECK(all.size() > ahead.size());
  for (const std::string& p : ahead) CHECK(all.count(p) == 1);
}

TEST_CASE("every L-shaped policy is distinct, ends with a step and walks lookahead to twice that cells", "[agent][policies]") {
  for (int lookahead : {2, 4, 6}) {
    const std::vector<active::Policy> policies = active::l_shaped_policies(lookahead, true);
    std::set<active::Policy> distinct(policies.begin(), policies.end());
    CHECK(distinct.size() == policies.size());
    for (const active::Policy& p : policies) {
      CHECK(p.back() == Action::Forward);
      const auto steps = std::count(p.begin(), p.end(), Action::Forward);
      CHECK(steps >= lookahead);
      CHECK(steps <= 2 * lookahead);
    }
  }
}

TEST_CASE("advance and policy_poses follow the headings", "[agent][policies]") {
  const env::Pose start{2, 3, 0};
  CHECK(active::advance(start, Action::Forward) == env::Pose{3, 3, 0});
  CHECK(active::advance(start, Action::TurnRight) == env::Pose{2, 3, 1});
  CHECK(active::advance(start, Action::TurnLeft) == env::Pose{2, 3, 3});
  CHECK(active::advance(start, Action::NoOp) == start);
  const std::vector<env::Pose> poses = active::policy_poses(start, {Action::TurnRight, Action::Forward, Action::Forward});
  REQUIRE(poses.size() == 3);
  CHECK(poses.back() == env::Pose{2, 5, 1});
}

TEST_CASE("a policy is cut before a wall the map knows and after its predicted collision", "[agent][policies]") {
  const baselines::LocalMap drawn = drawn_map({"...#"});
  const auto map = [&drawn](int x, int y) { return drawn.at(x, y) == baselines::Occupancy::Blocked; };
  const active::Policy ahead{Action::Forward, Action::Forward, Action::Forward, Action::TurnLeft};
  const active::Truncation by_wall = active::truncate_policy(ahead, 4, map, env::Pose{0, 0, 0}, false);
  CHECK(actions_text(by_wall.actions) == "FF");
  CHECK(by_wall.imagined == 2);
  const active::Truncation by_model = active::truncate_policy(ahead, 1, map, env::Pose{0, 0, 0}, false);
  CHECK(actions_text(by_model.actions) == "F");
  // Trailing turns are dropped; a real bump empties a policy that starts with a step.
  CHECK(actions_text(active::truncate_policy({Action::TurnLeft, Action::Forward, Action::TurnRight}, 3, map, {0, 0, 0}, false).actions) == "LF");
  CHECK(active::truncate_policy(ahead, 4, map, env::Pose{0, 0, 0}, true).actions.empty());
  CHECK(actions_text(active::truncate_policy({Action::TurnLeft, Action::Forward}, 2, map, {0, 0, 0}, true).actions) == "LF");
}

TEST_CASE("routes lead over known cells to poses that still show unknown cells; a closed room has none", "[agent][policies]") {
  // A corridor walled on both sides, open to the unknown at its east end.
  const baselines::LocalMap corridor = drawn_map({
      "##########",
      "#........ ",
      "##########",
  });
  const env::Pose start{1, 1, 2};  // at the west end, facing its wall
  CHECK(active::cells_revealed_from(corridor, start) == 0);
  const std::vector<active::Policy> routes = active::exploration_routes(corridor, start, 3);
  REQUIRE_FALSE(routes.empty());
  const env::Pose end = active::policy_poses(start, routes.front()).back();
  CHECK(active::cells_revealed_from(corridor, end) > 0);
  CHECK(active::frontier_left(corridor, start));
  const baselines::LocalMap closed = drawn_map({
      "#####",
      "#...#",
      "#...#",
      "#####",
  });
  CHECK(active::exploration_routes(closed, env::Pose{2, 1, 0}, 3).empty());
  CHECK_FALSE(active::frontier_left(closed, env::Pose{2, 1, 0}));
}

}  // namespace
}  // namespace haif
