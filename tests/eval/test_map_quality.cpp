// Map quality (haif/eval/map_quality.hpp): the rooms an agent's places merge or split, and whether
// its place graph is the graph of the rooms it visited, on walks with known answers and on whole
// episodes of agents that report the true room, merge rooms or split them.
#include <catch2/catch.hpp>

#include "haif/baselines/factory.hpp"
#include "haif/env/environment.hpp"
#include "haif/eval/episode.hpp"
#include "haif/eval/map_quality.hpp"
#include "reporting_agent.hpp"

namespace haif {
namespace {

using eval::MapQuality;

// (room, place) per step; room -1 is a corridor; place -1 is no report.
MapQuality walked(const std::vector<std::pair<int, int>>& steps) {
  MapQuality q;
  for (const auto& [room, place] : steps) q.observe(room, place < 0 ? std::nullopt : std::optional<int>(place));
  return q;
}

TEST_CASE("one place per room, linked as the rooms were walked, is a map of the maze", "[eval][map_quality]") {
  // Rooms 0 -> corridor -> 1 -> corridor -> 2 -> back to 1; the place changes in the corridor.
  const MapQuality q = walked({{0, 5}, {0, 5}, {-1, 5}, {-1, 7}, {1, 7}, {-1, 7}, {2, 9}, {2, 9}, {-1, 9}, {1, 7}});
  CHECK(q.rooms_visited() == 3);
  CHECK(q.rooms_merged() == 0);
  CHECK(q.rooms_split() == 0);
  CHECK(q.place_graph_equal());
  nlohmann::json r;
  q.write(r);
  CHECK(r == nlohmann::json{{"rooms_visited", 3}, {"rooms_merged", 0}, {"rooms_split", 0}, {"place_graph_equal", true}});
}

TEST_CASE("a room that shares its place is merged, a room given two places is split, and neither is a map", "[eval][map_quality]") {
  // Rooms 0 and 1 both get place 3: both merged.
  const MapQuality merged = walked({{0, 3}, {-1, 3}, {1, 3}, {-1, 3}, {2, 4}});
  CHECK(merged.rooms_merged() == 2);
  CHECK(merged.rooms_split() == 0);
  CHECK_FALSE(merged.place_graph_equal());
  // Room 0 gets a new place when visited again: split.
  const MapQuality split = walked({{0, 1}, {1, 2}, {0, 3}});
  CHECK(split.rooms_split() == 1);
  CHECK(split.rooms_merged() == 0);
  CHECK_FALSE(split.place_graph_equal());
  // A place begun in a corridor and never carried into a room is a place no room has.
  CHECK_FALSE(walked({{0, 1}, {-1, 2}, {-1, 1}, {0, 1}}).place_graph_equal());
  // One place per room, but a link the rooms do not have: in the corridor from room 0 to room 1
  // the agent took itself to be in room 2's place for a step.
  const MapQuality detour = walked({{0, 10}, {-1, 12}, {-1, 11}, {1, 11}, {-1, 11}, {2, 12}});
  CHECK(detour.rooms_merged() == 0);
  CHECK(detour.rooms_split() == 0);
  CHECK_FALSE(detour.place_graph_equal());
}

TEST_CASE("a teleport joins neither rooms nor places", "[eval][map_quality]") {
  // Rooms 3 <- 0 -> 1 -> 2 walked (places 11, 5, 7, 9), then carried from room 2 to the corridor
  // between rooms 0 and 3, which place 5 first stood on: the agent, knowing where it is, says 5
  // there and 11 in room 3, the map of the rooms walked. Counted across the jump, the rooms would
  // gain 2-3 and the places 9-5 (rooms 2-0): no map, though the agent's is right.
  MapQuality q = walked({{0, 5}, {-1, 5}, {3, 11}, {-1, 11}, {0, 5}, {-1, 5}, {1, 7}, {-1, 7}, {2, 9}});
  q.carried_off();
  q.observe(-1, 5);
  q.observe(3, 11);
  CHECK(q.place_graph_equal());
  // An agent that keeps the place it was carried out of reports it in another room: a merge.
  MapQuality stale = walked({{0, 5}, {-1, 5}, {1, 7}});
  stale.carried_off();
  stale.observe(0, 7);
  stale.observe(0, 5);
  CHECK(stale.rooms_merged() == 2);
  CHECK_FALSE(stale.place_graph_equal());
}

TEST_CASE("an agent that reports no place gets no map quality", "[eval][map_quality]") {
  nlohmann::json r = nlohmann::json::object();
  walked({{0, -1}, {1, -1}}).write(r);
  CHECK(r.empty());
  CHECK(eval::reported_place(nlohmann::json{{"place", 4}}) == 4);
  CHECK_FALSE(eval::reported_place(nlohmann::json{{"place", "new_map"}}));
  CHECK_FALSE(eval::reported_place(nlohmann::json()));
}

// The oracle's tour reporting a place made from the true room: the room itself (kept in
// corridors), one place for every room, or two places per room taken in turn.
nlohmann::json reporter_episode(const std::string& mode) {
  agent::AgentFactory factory;
  baselines::add_baseline_agents(factory);
  test::add_reporting_agent(factory, "room_reporter", "oracle", [mode] {
    return [mode, last_room = 0, steps = 0](const env::Environment& environment) mutable {
      const int room = environment.ground_truth().room;
      if (room >= 0) last_room = room;
      ++steps;
      return mode == "one" ? 0 : mode == "two" ? 2 * last_room + steps % 2 : last_room;
    };
  });
  eval::EpisodeSpec spec;
  spec.agent = "room_reporter";
  spec.suite = eval::Suite::Exploration;
  spec.maze.config.rooms_rows = 2;
  spec.maze.config.rooms_cols = 3;
  spec.maze.label = spec.maze.config.label();
  spec.seed = 5;
  return eval::run_episode(spec, factory).result;
}

TEST_CASE("on a 2x3 maze the true rooms make a map; one place for all merges them, two per room split them", "[eval][map_quality]") {
  const nlohmann::json truth = reporter_episode("truth");
  INFO(truth.dump());
  const int visited = truth["rooms_visited"].get<int>();
  CHECK(visited >= 4);  // the oracle stops at 90 % coverage
  CHECK(truth["rooms_merged"].get<int>() == 0);
  CHECK(truth["rooms_split"].get<int>() == 0);
  CHECK(truth["place_graph_equal"].get<bool>());
  const nlohmann::json one = reporter_episode("one");
  CHECK(one["rooms_visited"].get<int>() == visited);
  CHECK(one["rooms_merged"].get<int>() == visited);
  CHECK_FALSE(one["place_graph_equal"].get<bool>());
  const nlohmann::json two = reporter_episode("two");
  CHECK(two["rooms_merged"].get<int>() == 0);
  CHECK(two["rooms_split"].get<int>() == visited);
  CHECK_FALSE(two["place_graph_equal"].get<bool>());
}

}  // namespace
}  // namespace haif
