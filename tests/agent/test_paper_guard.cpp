// The paper preset decides from pixels, odometry and its learned models alone. Two guards that
// bite: every tile reader on the agent's thread refuses to decode while it decides (so a fresh
// reader for the goal cell, or the decoded view fed to a map, fails the episode), and the
// symbolic view and every other field the environment fills from the truth can be scrambled
// without changing a single step.
#include <catch2/catch.hpp>

#include "haif/active/haif_agent.hpp"
#include "haif/core/rng.hpp"
#include "haif/eval/episode.hpp"
#include "haif/eval/suite.hpp"
#include "haif/models/threads.hpp"

namespace haif {
namespace {

// Hands the agent its observations with the symbolic view, the motion, the reward and the
// budget flag replaced by noise: none of them may reach a paper decision.
class ScramblingAgent : public agent::Agent {
 public:
  explicit ScramblingAgent(std::unique_ptr<agent::Agent> inner) : inner_(std::move(inner)) {}
  std::string name() const override { return inner_->name(); }
  void begin_episode(const agent::TaskInfo& task, const env::Observation& first) override { inner_->begin_episode(task, scrambled(first)); }
  void change_task(const agent::TaskInfo& task, const env::Observation& current) override { inner_->change_task(task, scrambled(current)); }
  agent::StepOutput act(const env::Observation& observation) override { return inner_->act(scrambled(observation)); }

 private:
  env::Observation scrambled(env::Observation o) {
    for (std::uint8_t& b : o.symbolic) b = static_cast<std::uint8_t>(rng_.uniform_int(0, 255));
    o.motion = env::Motion{static_cast<int>(rng_.uniform_int(-3, 3)), static_cast<int>(rng_.uniform_int(-3, 3))};
    o.reward = rng_.uniform() * 20.0 - 10.0;
    o.done = rng_.bernoulli(0.5);
    return o;
  }

  std::unique_ptr<agent::Agent> inner_;
  Rng rng_{20261223};
};

agent::AgentFactory factory(bool scramble) {
  auto real = std::make_shared<agent::AgentFactory>();
  active::add_haif_agent(*real);
  if (!scramble) return std::move(*real);
  agent::AgentFactory f;
  f.add("haif", "the haif agent, fed scrambled privileged fields", false,
        [real](const agent::AgentContext& context) { return std::make_unique<ScramblingAgent>(real->create("haif", context)); });
  return f;
}

eval::EpisodeSpec paper_episode(eval::Suite suite, std::uint64_t seed) {
  models::set_torch_threads(1);
  eval::EpisodeSpec spec;
  spec.agent = "haif";
  spec.suite = suite;
  if (suite == eval::Suite::Aliasing) {
    spec.maze.map_path = eval::default_aliasing_map();
    spec.maze.label = "aliased_2x2";
  } else {
    spec.maze.config.rooms_rows = 2;
    spec.maze.config.rooms_cols = 2;
    spec.maze.label = spec.maze.config.label();
  }
  spec.seed = seed;
  spec.record_steps = true;
  spec.agent_options = {{"agent_config", {{"preset", "paper"}}}};
  return spec;
}

std::string trace(const eval::EpisodeOutcome& o) {
  std::string s;
  for (const auto& step : o.steps) s += step.dump() + "\n";
  return s;
}

TEST_CASE("a paper episode is the same step for step with the symbolic view and every truth field scrambled, in every suite", "[agent][haif][paper]") {
  const std::vector<std::pair<eval::Suite, std::uint64_t>> episodes = {
      {eval::Suite::Exploration, 5}, {eval::Suite::Goal, 12}, {eval::Suite::GoalWithPrior, 13}, {eval::Suite::Aliasing, 1}};
  for (const auto& [suite, seed] : episodes) {
    INFO(eval::suite_name(suite) << " seed " << seed);
    const eval::EpisodeOutcome plain = eval::run_episode(paper_episode(suite, seed), factory(false));
    // An episode that failed on a guard (a tile decoded) would also be the same twice.
    REQUIRE(plain.result.value("error", std::string()).empty());
    REQUIRE(plain.steps.size() > 10);
    const eval::EpisodeOutcome scrambled = eval::run_episode(paper_episode(suite, seed), factory(true));
    CHECK(scrambled.result.value("error", std::string()).empty());
    CHECK(trace(scrambled) == trace(plain));
  }
}

TEST_CASE("a learned-preset episode reads its cells from the pixels alone: scrambled truth fields change no step", "[agent][haif][view_reader]") {
  // The learned preset's world keeps an occupancy map (the guard's map leak would reach it first)
  // from the view reader's cells, with every tile reader refusing to decode.
  for (const eval::Suite suite : {eval::Suite::Exploration, eval::Suite::Aliasing}) {
    INFO(eval::suite_name(suite));
    eval::EpisodeSpec spec = paper_episode(suite, 5);
    spec.agent_options = {{"agent_config", {{"preset", "learned"}}}};
    const eval::EpisodeOutcome plain = eval::run_episode(spec, factory(false));
    REQUIRE(plain.result.value("error", std::string()).empty());
    REQUIRE(plain.steps.size() > 10);
    const eval::EpisodeOutcome scrambled = eval::run_episode(spec, factory(true));
    CHECK(scrambled.result.value("error", std::string()).empty());
    CHECK(trace(scrambled) == trace(plain));
  }
}

}  // namespace
}  // namespace haif
