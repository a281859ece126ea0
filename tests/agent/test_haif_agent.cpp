#include <algorithm>
#include <climits>

#include <catch2/catch.hpp>

#include "haif/active/haif_agent.hpp"
#include "haif/core/video.hpp"
#include "haif/eval/episode.hpp"
#include "haif/eval/suite.hpp"
#include "haif/models/threads.hpp"
#include "test_support.hpp"

namespace haif {
namespace {

agent::AgentFactory factory() {
  agent::AgentFactory f;
  active::add_haif_agent(f);
  return f;
}

// One haif episode of a 2x2 maze, on one thread.
eval::EpisodeSpec small_maze(eval::Suite suite, std::uint64_t seed, bool steps = false, nlohmann::json agent_config = nullptr) {
  models::set_torch_threads(1);
  eval::EpisodeSpec spec;
  spec.agent = "haif";
  spec.suite = suite;
  spec.maze.config.rooms_rows = 2;
  spec.maze.config.rooms_cols = 2;
  spec.maze.label = spec.maze.config.label();
  spec.seed = seed;
  spec.record_steps = steps;
  if (!agent_config.is_null()) spec.agent_options = {{"agent_config", std::move(agent_config)}};
  return spec;
}

eval::EpisodeOutcome run(eval::Suite suite, std::uint64_t seed, bool steps = false) { return eval::run_episode(small_maze(suite, seed, steps), factory()); }

// With the shipped weights, the agent explores small mazes and reaches the goal from its views.
TEST_CASE("the haif agent explores 2x2 mazes to 90 % and reaches their goal", "[agent][haif]") {
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    INFO("seed " << seed);
    const auto explored = run(eval::Suite::Exploration, seed).result;
    CHECK(explored.value("error", std::string()) == "");
    CHECK(explored["success"].get<bool>());
    CHECK(explored["coverage"].get<double>() >= 0.9);
    // Decisions are expected free energy, not fallbacks.
    CHECK(explored["mechanisms"].value("efe", 0) >= explored["total_steps"].get<int>() * 9 / 10);
    // The agent ends the exploration itself, well before the budget, once nothing is left to see.
    CHECK(explored["mechanisms"].value("finished", 0) == 1);
    CHECK(explored["total_steps"].get<int>() < explored["budget"].get<int>() / 2);
    // Rooms visited again keep the place they were first given.
    CHECK(explored["localisation"].get<double>() >= 0.9);
    const auto goal = run(eval::Suite::Goal, seed).result;
    CHECK(goal["success"].get<bool>());
  }
}

TEST_CASE("after an unannounced move in the aliased maze the agent re-localises and reaches the goal", "[agent][haif]") {
  models::set_torch_threads(1);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    INFO("seed " << seed);
    eval::EpisodeSpec spec;
    spec.agent = "haif";
    spec.suite = eval::Suite::Aliasing;
    spec.maze.map_path = eval::default_aliasing_map();
    spec.maze.label = "aliased_2x2";
    spec.seed = seed;
    spec.record_steps = true;
    const auto outcome = eval::run_episode(spec, factory());
    const auto& r = outcome.result;
    CHECK(r.value("error", std::string()) == "");
    CHECK(r["success"].get<bool>());
    // It knew it was lost and settled on a hypothesis: after a doubt of some steps, or at once
    // when the map (walls, doors, floor colour) leaves one.
    int relocalised = 0;
    for (const auto& step : outcome.steps) {
      if (step.contains("diagnostics") && step["diagnostics"].contains("relocalised")) ++relocalised;
    }
    CHECK(relocalised >= 1);
  }
}

TEST_CASE("the same seed gives the same haif episode, step for step", "[agent][haif]") {
  auto text = [](const eval::EpisodeOutcome& o) {
    std::string s;
    for (const auto& step : o.steps) s += step.dump() + "\n";
    return s;
  };
  const auto a = run(eval::Suite::GoalWithPrior, 21, true), b = run(eval::Suite::GoalWithPrior, 21, true);
  REQUIRE(a.steps.size() > 10);
  CHECK(text(a) == text(b));
  // A different seed draws other policies (the maze differs too).
  CHECK(text(run(eval::Suite::GoalWithPrior, 22, true)) != text(a));
}

TEST_CASE("an episode that needs more places than max_places fails naming the knob, never sharing an identity", "[agent][haif]") {
  // One place per room: the third room entered needs a third identity.
  const auto r = eval::run_episode(small_maze(eval::Suite::Exploration, 11, false, {{"max_places", 2}}), factory()).result;
  CHECK_THAT(r.value("error", std::string()), Catch::Contains("max_places"));
}

// The learned models carry the paper preset: with the shipped weights it maps the floor its
// egocentric model predicts, explores small mazes with one place per room, and reaches a goal it
// has seen.
TEST_CASE("the paper preset explores 2x2 mazes to 90 % with one place per room, and reaches their goal", "[agent][haif][paper]") {
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    INFO("seed " << seed);
    const auto explored = eval::run_episode(small_maze(eval::Suite::Exploration, seed, false, {{"preset", "paper"}}), factory()).result;
    CHECK(explored.value("error", std::string()) == "");
    CHECK(explored["success"].get<bool>());
    CHECK(explored["coverage"].get<double>() >= 0.9);
    // One place per room, read from the floor it predicts.
    CHECK(explored["rooms_merged"].get<int>() == 0);
    CHECK(explored["rooms_split"].get<int>() == 0);
    CHECK(explored["place_graph_equal"].get<bool>());
    const auto goal = eval::run_episode(small_maze(eval::Suite::Goal, seed, false, {{"preset", "paper"}}), factory()).result;
    CHECK(goal["success"].get<bool>());
  }
}

// The longest run of policy evaluations on one believed cell, and how many evaluations past the
// `limit`-th of such a run still chose a local policy.
struct TurnsOnOneCell {
  int longest = 0;
  int local_past_limit = 0;
  int routes_past_limit = 0;
};

TurnsOnOneCell turns_on_one_cell(const std::vector<nlohmann::json>& steps, int limit) {
  TurnsOnOneCell t;
  int run = 0;
  std::pair<int, int> previous{INT_MIN, INT_MIN};
  for (const auto& step : steps) {
    if (!step.contains("diagnostics") || !step["diagnostics"].contains("policies")) continue;  // a committed step, no evaluation
    const auto& d = step["diagnostics"];
    const std::pair<int, int> cell{d["believed"]["x"].get<int>(), d["believed"]["y"].get<int>()};
    run = cell == previous ? run + 1 : 1;
    previous = cell;
    t.longest = std::max(t.longest, run);
    if (run <= limit) continue;
    (d["policy_kind"] == "local" ? t.local_past_limit : t.routes_past_limit) += 1;
  }
  return t;
}

// Two turns that each expect a gain the other undoes keep the local gain above the plateau
// threshold; `plateau_after_turns` ends such a run with the routes over the map.
TEST_CASE("the paper preset routes on after plateau_after_turns decisions on one cell", "[agent][haif][paper]") {
  const auto episode = [](int turns) {
    return eval::run_episode(small_maze(eval::Suite::Exploration, 5, true, {{"preset", "paper"}, {"plateau_after_turns", turns}}), factory());
  };
  const eval::EpisodeOutcome off = episode(0);
  const TurnsOnOneCell free_running = turns_on_one_cell(off.steps, 2);
  CHECK(free_running.longest > 3);
  CHECK(free_running.local_past_limit > 0);
  const eval::EpisodeOutcome on = episode(2);
  CHECK(on.result["success"].get<bool>());
  const TurnsOnOneCell bounded = turns_on_one_cell(on.steps, 2);
  CHECK(bounded.local_past_limit == 0);
  CHECK(bounded.routes_past_limit > 0);
  CHECK(on.result["total_steps"].get<int>() < off.result["total_steps"].get<int>());
}

// A goal remembered in another place: Dijkstra over the cognitive map's places gives a route
// (and its cost in cells), the predicted floor another; the agent walks the floor's where it is no
// longer. The places' graph holds only the doors crossed while exploring, so in a small maze it
// never is: the episode is the floor's step for step, where before it followed place routes.
TEST_CASE("the paper preset reaches a remembered goal by the floor's way where the places' is no shorter", "[agent][haif][paper]") {
  const auto episode = [](const std::string& goal_route) {
    return eval::run_episode(small_maze(eval::Suite::GoalWithPrior, 18, true, {{"preset", "paper"}, {"goal_route", goal_route}}), factory());
  };
  const eval::EpisodeOutcome by_places = episode("places");
  const eval::EpisodeOutcome floor = episode("floor");
  REQUIRE(by_places.result["success"].get<bool>());
  REQUIRE(floor.result["success"].get<bool>());
  CHECK(by_places.result["mechanisms"].value("place_route", 0) == 0);
  CHECK(by_places.result["mechanisms"].value("goal_route", 0) > 0);
  CHECK(by_places.result["steps"] == floor.result["steps"]);
  CHECK(floor.result["mechanisms"].value("place_route", 0) == 0);
}

// Put back at its start after exploring (goal-with-prior), the agent is in the place it first
// stood in there, not in the one it was carried out of: the routes it plans start from it.
TEST_CASE("the paper preset put back at its start is in its start place again", "[agent][haif][paper]") {
  int carried_away = 0;
  for (const std::uint64_t seed : {18, 19, 20}) {
    const eval::EpisodeOutcome o = eval::run_episode(small_maze(eval::Suite::GoalWithPrior, seed, true, {{"preset", "paper"}}), factory());
    int start_place = -1, last_explored = -1, first_after = -1;
    for (const auto& step : o.steps) {
      if (!step.contains("diagnostics") || !step["diagnostics"].contains("place")) continue;
      const int place = step["diagnostics"]["place"].get<int>();
      const std::string phase = step.value("phase", "");
      if (start_place < 0) start_place = place;
      if (phase == "explore") last_explored = place;
      if (phase == "goal" && first_after < 0) first_after = place;
    }
    INFO("seed " << seed << ": start place " << start_place << ", last explored " << last_explored << ", first after the return " << first_after);
    REQUIRE(first_after >= 0);
    CHECK(first_after == start_place);
    carried_away += last_explored != start_place ? 1 : 0;
  }
  CHECK(carried_away > 0);  // else the return never had a place to leave behind
}

TEST_CASE("bad checkpoints and agent configs are one-line errors", "[agent][haif][cli]") {
  const std::string haif = test::haif_binary();
  const std::string out = " --out " + test::scratch_path("run_errors") + " --no-video --quiet --rooms 2x2";
  for (const std::string& flags : {std::string(" --checkpoint-ego ") + test::source_dir() + "/README.md",
                                   std::string(" --checkpoint-allo ") + test::source_dir() + "/weights/ego.pt",
                                   std::string(" --set lookahead=0"), std::string(" --set no_such_key=1"),
                                   std::string(" --agent-config /nonexistent.json"), std::string(" --task fly")}) {
    INFO(flags);
    const test::CommandResult r = test::run_command(haif + " run" + out + flags);
    CHECK(r.exit_code != 0);
    CHECK(r.output.rfind("haif: error: ", 0) == 0);
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  }
}

TEST_CASE("haif run writes a summary, the steps, the timings and a video", "[agent][haif][cli]") {
  const std::string dir = test::scratch_path("run");
  const test::CommandResult r = test::run_command(test::haif_binary() + " run --task explore --rooms 2x2 --seed 11 --quiet --out " + dir);
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  for (const char* file : {"/summary.json", "/steps.jsonl", "/timing.jsonl", "/episode.mp4"}) {
    INFO(file);
    CHECK(test::run_command("test -s " + dir + file).exit_code == 0);
  }
  CHECK(test::run_command("grep -q '\"mechanism\":\"efe\"' " + dir + "/steps.jsonl").exit_code == 0);
  CHECK(video_codec_of_file(dir + "/episode.mp4") == "h264");  // what browsers play (mp4v is refused)
}

}  // namespace
}  // namespace haif
