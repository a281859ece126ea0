// The detour suite (Tolman's detour maze, env/maps/tolman_detour*.map): the three paths out of the
// start room and which of them each block cuts, the trials scored against the shortest path after
// the change, and the walks counted before and after the block was seen.
#include <catch2/catch.hpp>

#include <fstream>

#include "haif/baselines/factory.hpp"
#include "haif/core/files.hpp"
#include "haif/eval/episode.hpp"
#include "haif/eval/gnuplot.hpp"
#include "haif/eval/suite.hpp"
#include "haif/eval/summary.hpp"
#include "test_support.hpp"

namespace haif {
namespace {

// The default maps in order: no block, block A, block B.
eval::MazeSource detour_map(int index) {
  eval::MazeSource source;
  source.map_path = eval::default_detour_maps().at(static_cast<std::size_t>(index));
  source.label = "detour" + std::to_string(index);
  return source;
}

nlohmann::json detour_episode(const std::string& agent, int map, std::uint64_t seed) {
  agent::AgentFactory factory;
  baselines::add_baseline_agents(factory);
  eval::EpisodeSpec spec;
  spec.agent = agent;
  spec.suite = eval::Suite::Detour;
  spec.maze = detour_map(map);
  spec.seed = seed;
  return eval::run_episode(spec, factory).result;
}

std::vector<int> choices(const nlohmann::json& trial) { return trial["choices"].get<std::vector<int>>(); }

TEST_CASE("detour: three paths of 3, 5 and 7 room moves; block A cuts path 1, block B paths 1 and 2", "[eval][detour]") {
  const std::vector<std::vector<bool>> blocked = {{false, false, false}, {true, false, false}, {true, true, false}};
  for (int map = 0; map < 3; ++map) {
    const nlohmann::json r = detour_episode("oracle", map, 5);
    INFO(r.dump());
    REQUIRE(r["detour_paths"].size() == 3);
    for (std::size_t k = 0; k < 3; ++k) {
      CHECK(r["detour_paths"][k]["room_moves"] == 3 + 2 * static_cast<int>(k));
      CHECK(r["detour_paths"][k]["blocked"] == blocked[static_cast<std::size_t>(map)][k]);
    }
  }
}

TEST_CASE("detour: the oracle walks the shortest path left, three times; frontier meets the block once, then never again", "[eval][detour]") {
  for (int map = 0; map < 3; ++map) {
    const nlohmann::json r = detour_episode("oracle", map, 7);
    INFO(r.dump());
    CHECK(r["success"] == true);
    CHECK(r["steps"] == r["oracle_steps"]);
    REQUIRE(r["detour_trials"].size() == 3);
    int oracle_sum = 0;
    for (const auto& t : r["detour_trials"]) {
      CHECK(choices(t) == std::vector<int>{map + 1});  // the oracle reads the changed maze
      oracle_sum += t["oracle_steps"].get<int>();
    }
    CHECK(r["oracle_steps"] == oracle_sum);
  }
  // Frontier reads the exact symbols it saw: with block B it tries path 1, sees the wall in J, and
  // takes path 3; the next two trials go there straight.
  std::vector<nlohmann::json> episodes;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const nlohmann::json r = detour_episode("frontier", 2, seed);
    INFO(r.dump());
    CHECK(r["success"] == true);
    CHECK(choices(r["detour_trials"][0]) == std::vector<int>{1, 3});
    CHECK(r["detour_trials"][0]["choices_after_block_seen"] == nlohmann::json::array({false, true}));
    CHECK(choices(r["detour_trials"][1]) == std::vector<int>{3});
    CHECK(choices(r["detour_trials"][2]) == std::vector<int>{3});
    CHECK(r["detour_block_seen"] == true);
    CHECK(r["detour_block_met"] == false);  // it saw the wall in time: never walked into it
    CHECK(r["detour_choices"] == nlohmann::json::array({1, 0, 3}));
    CHECK(r["detour_choices_after_block_seen"] == nlohmann::json::array({0, 0, 3}));
    episodes.push_back(r);
  }
  const nlohmann::json m = eval::summarise(episodes, eval::Suite::Detour)["frontier"]["detour2"];
  CHECK(m["detour_choices"] == nlohmann::json::array({3.0, 0.0, 9.0}));
  CHECK(m["detour_blocked_share_after_seen"] == 0.0);
  CHECK(m["detour_blocked_share_after_met"].is_null());
  CHECK(m["detour_trial_success_rate"] == 1.0);
}

TEST_CASE("detour: every seed starts in the map's start room", "[eval][detour]") {
  const eval::MazeSource source = detour_map(1);
  const env::Maze declared = eval::build_maze(source, 0, eval::Suite::Detour);
  const int start_room = declared.room_at(declared.start.x, declared.start.y);
  REQUIRE(start_room >= 0);
  bool elsewhere = false;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const env::Maze m = eval::build_maze(source, seed, eval::Suite::Detour);
    CHECK(m.room_at(m.start.x, m.start.y) == start_room);
    const env::Maze any = eval::build_maze(source, seed, eval::Suite::GoalWithPrior);
    elsewhere = elsewhere || any.room_at(any.start.x, any.start.y) != start_room;
  }
  CHECK(elsewhere);  // without the rule the seeds draw starts in other rooms
}

#ifdef HAIF_HAS_AGENT
TEST_CASE("haif eval and run take the detour suite on its maps and refuse generated mazes", "[eval][detour][cli]") {
  const std::string dir = test::scratch_path("detour_run");
  const auto r = test::run_command(test::haif_binary() + " run -q --agent count --task detour --seed 3 --no-video --out " + dir);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  std::ifstream in(dir + "/summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  CHECK(summary["suite"] == "detour");
  CHECK(summary["detour_trials"].size() == 3);
  const auto refused = test::run_command(test::haif_binary() + " eval -q --suite detour --agents oracle --rooms 3x3 --seeds 1 --out " +
                                         test::scratch_path("detour_refused"));
  CHECK(refused.exit_code != 0);
  CHECK_THAT(refused.output, Catch::Matchers::Contains("the detour suite runs on map files"));

  // The report counts the paths: frontier with block B, two seeds, walks 1 then 3, 3, 3.
  const std::string results = test::scratch_path("detour_eval");
  const auto evaluated = test::run_command(test::haif_binary() + " eval -q --suite detour --agents frontier --map " +
                                           eval::default_detour_maps().back() + " --seeds 1:3 --out " + results);
  REQUIRE(evaluated.exit_code == 0);
  if (!eval::gnuplot_available()) {
    HAIF_SKIP_OR_FAIL("gnuplot is missing: the detour report table was not tested (tools/setup.sh installs it)");
    return;
  }
  const auto reported = test::run_command(test::haif_binary() + " report " + results + " --out " + results + "/report.html");
  INFO(reported.output);
  REQUIRE(reported.exit_code == 0);
  const std::string html = read_file(results + "/report.html");
  CHECK(html.find("Paths chosen") != std::string::npos);
  CHECK(html.find("<td>frontier</td><td>tolman_detour_b</td><td>2 / 0 / 6</td><td>0 / 0 / 6</td><td>0 %</td><td>0 / 0 / 0</td><td>&ndash;</td><td>100 %</td>") != std::string::npos);
}
#endif

}  // namespace
}  // namespace haif
