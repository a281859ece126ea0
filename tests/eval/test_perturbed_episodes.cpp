// Perturbed episodes in the harness: their own keys, configuration labels and "perturb" field
// (clean episodes exactly as before), the agent gets the perturbed views and drifted odometry
// while the metrics read the exact environment, and results independent of the thread count.
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "haif/baselines/factory.hpp"
#include "haif/core/files.hpp"
#include "haif/core/rng.hpp"
#include "haif/env/environment.hpp"
#include "haif/eval/episode.hpp"
#include "haif/eval/harness.hpp"
#include "haif/eval/results_file.hpp"
#include "haif/perturb/perturbed_observations.hpp"
#include "test_support.hpp"

using namespace haif;

namespace {

struct SeenViews {
  std::vector<env::Observation> observations;
  std::vector<env::Action> actions;
};

// Turns and walks at random, and keeps every observation it was given.
class ViewWatcher : public agent::Agent {
 public:
  explicit ViewWatcher(SeenViews* seen) : seen_(seen) {}
  std::string name() const override { return "watcher"; }
  void begin_episode(const agent::TaskInfo& task, const env::Observation& first) override {
    rng_ = Rng(task.seed);
    seen_->observations.push_back(first);
  }
  void change_task(const agent::TaskInfo&, const env::Observation& current) override { seen_->observations.push_back(current); }
  agent::StepOutput act(const env::Observation& observation) override {
    if (seen_->observations.back().step != observation.step) seen_->observations.push_back(observation);
    agent::StepOutput out;
    out.action = static_cast<env::Action>(rng_.uniform_int(0, 2));
    seen_->actions.push_back(out.action);
    return out;
  }

 private:
  SeenViews* seen_;
  Rng rng_{0};
};

agent::AgentFactory factory_with_watcher(SeenViews* seen) {
  agent::AgentFactory factory;
  baselines::add_baseline_agents(factory);
  factory.add("watcher", "a random walker that keeps what it saw", false, [seen](const agent::AgentContext&) { return std::make_unique<ViewWatcher>(seen); });
  return factory;
}

eval::EpisodeSpec perturbed_episode(const std::string& agent, const std::string& perturb) {
  eval::EpisodeSpec spec;
  spec.agent = agent;
  spec.suite = eval::Suite::Exploration;
  spec.maze.label = spec.maze.config.label();
  spec.seed = 100000;
  spec.record_steps = true;
  if (!perturb.empty()) spec.perturb = perturb::parse_perturb_spec(perturb, "test");
  return spec;
}

// The result without what names the perturbation and without wall-clock times.
nlohmann::json outcome_only(nlohmann::json r) {
  for (const char* field : {"key", "config", "perturb", "decision_ms_median", "decision_ms_p95"}) r.erase(field);
  return r;
}

std::vector<std::string> episode_keys_of(const std::string& dir) {
  std::vector<std::string> keys;
  for (const auto& e : eval::read_episodes(dir + "/episodes.jsonl")) keys.push_back(e["key"].get<std::string>());
  return keys;
}

}  // namespace

TEST_CASE("a perturbed episode has its own key and config and records its perturbation; a clean one is as before", "[eval][perturb]") {
  SeenViews seen;
  const agent::AgentFactory factory = factory_with_watcher(&seen);
  const nlohmann::json clean = eval::run_episode(perturbed_episode("frontier", ""), factory).result;
  CHECK(clean["key"] == "frontier/exploration/3x3/100000");
  CHECK(clean["config"] == "3x3");
  CHECK_FALSE(clean.contains("perturb"));
  CHECK_FALSE(clean.contains("odometry_misreports"));

  const perturb::PerturbSpec views = perturb::parse_perturb_spec("views=severe", "test");
  const nlohmann::json perturbed = eval::run_episode(perturbed_episode("frontier", "views=severe"), factory).result;
  CHECK(perturbed["key"] == "frontier/exploration/3x3~" + views.tag() + "/100000");
  CHECK(perturbed["config"] == "3x3~" + views.tag());
  CHECK(perturbed["perturb"] == views.canonical());
  // The frontier explorer reads the symbolic view and odometry, which views leave exact, and the
  // metrics read the environment: the episode is the clean one.
  CHECK(outcome_only(perturbed) == outcome_only(clean));

  const nlohmann::json drifted = eval::run_episode(perturbed_episode("frontier", "drift=severe"), factory).result;
  CHECK(drifted["key"] != perturbed["key"]);
  CHECK(drifted["key"] != clean["key"]);
  CHECK(drifted["odometry_misreports"].get<int>() > 0);
}

TEST_CASE("the agent gets the perturbed views and drifted odometry, the steps record the truth", "[eval][perturb]") {
  SeenViews seen;
  const agent::AgentFactory factory = factory_with_watcher(&seen);
  const eval::EpisodeSpec spec = perturbed_episode("watcher", "moderate");
  const eval::EpisodeOutcome outcome = eval::run_episode(spec, factory);
  REQUIRE(seen.observations.size() == seen.actions.size());

  // Replay the actions: the clean environment, and the perturbation applied on its own.
  env::Environment environment(eval::build_maze(spec.maze, spec.seed, spec.suite));
  perturb::PerturbedObservations expected(spec.perturb, perturb::perturbation_seed(spec.seed));
  const env::Observation* truth = &environment.reset();
  int rgb_differs = 0, odometry_differs = 0;
  for (std::size_t k = 0; k < seen.observations.size(); ++k) {
    const env::Observation& got = seen.observations[k];
    const env::Observation& want = expected.next(*truth);
    REQUIRE(got.rgb == want.rgb);  // byte for byte the perturbation of this seed and frame
    REQUIRE(got.odometry == want.odometry);
    REQUIRE(got.symbolic == truth->symbolic);  // exact
    REQUIRE(got.collision == truth->collision);
    rgb_differs += got.rgb != truth->rgb ? 1 : 0;
    odometry_differs += got.odometry == truth->odometry ? 0 : 1;
    // The steps file holds the true pose, and the odometry the agent was told.
    const nlohmann::json& s = outcome.steps[k];
    REQUIRE(s["x"] == environment.ground_truth().pose.x);
    REQUIRE(s["y"] == environment.ground_truth().pose.y);
    REQUIRE(s["odometry"] == nlohmann::json({got.odometry.x, got.odometry.y, got.odometry.heading}));
    if (k < seen.actions.size()) truth = &environment.step(seen.actions[k]);
  }
  CHECK(rgb_differs == static_cast<int>(seen.observations.size()));
  CHECK(odometry_differs > 0);
}

TEST_CASE("perturbed runs share a folder with clean ones without skipping them, on any thread count", "[eval][perturb]") {
  SeenViews seen;
  const agent::AgentFactory factory = factory_with_watcher(&seen);
  const std::string dir = haif::test::scratch_dir("eval_perturb/shared");
  eval::EvalOptions options;
  options.agents = {"oracle", "frontier", "count"};
  eval::MazeSource maze;
  maze.config.rooms_rows = 2;
  maze.config.rooms_cols = 2;
  maze.label = maze.config.label();
  options.mazes = {maze};
  options.seeds = {100000, 100001, 100002};
  options.out_dir = dir;
  options.progress = false;
  const eval::EvalRun clean = eval::run_evaluation(options, factory);
  CHECK(clean.ran == 9);
  const auto clean_keys = episode_keys_of(dir);
  CHECK(std::set<std::string>(clean_keys.begin(), clean_keys.end()).count("frontier/exploration/2x2/100001") == 1);

  options.perturb = perturb::level("moderate");
  const eval::EvalRun perturbed = eval::run_evaluation(options, factory);
  CHECK(perturbed.skipped == 0);
  CHECK(perturbed.ran == 9);
  const auto all = episode_keys_of(dir);
  CHECK(std::set<std::string>(all.begin(), all.end()).size() == 18);
  const auto summary = nlohmann::json::parse(read_file(dir + "/summary.json"));
  const std::string config = "2x2~" + options.perturb.tag();
  CHECK(summary["count"].contains(config));
  CHECK_FALSE(summary["count"].contains("2x2"));
  CHECK(std::filesystem::exists(dir + "/steps/count/exploration/" + config + "/100000.jsonl"));
  CHECK(std::filesystem::exists(dir + "/steps/count/exploration/2x2/100000.jsonl"));

  const std::string two = haif::test::scratch_dir("eval_perturb/jobs2");
  options.out_dir = two;
  options.jobs = 2;
  eval::run_evaluation(options, factory);
  CHECK(read_file(two + "/summary.json") == read_file(dir + "/summary.json"));
}
