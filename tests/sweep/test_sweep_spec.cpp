// Sweep specs: strict reading, expansion into the cartesian product, and run ids that hash what
// a run does (not what the spec calls it), so an edited spec keeps its unchanged runs.
#include <catch2/catch.hpp>

#include <set>

#include "haif/baselines/factory.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/sweep/spec.hpp"
#include "test_support.hpp"

using namespace haif;
using nlohmann::json;

namespace {

const agent::AgentFactory& factory() {
  static const agent::AgentFactory f = [] {
    agent::AgentFactory made;
    baselines::add_baseline_agents(made);
    return made;
  }();
  return f;
}

// The baselines as the haif binary resolves them (the haif agent is tested through the CLI).
sweep::AgentResolver resolver() {
  sweep::AgentResolver r;
  r.check_name = [](const std::string& agent) { factory().description(agent); };
  r.uses_models = [](const std::string&) { return false; };
  r.resolve = [](const std::string& agent, const sweep::AgentSettings& settings) {
    factory().check_options(agent, settings.overrides);
    return sweep::ResolvedAgent{settings.overrides, settings.overrides};
  };
  return r;
}

std::vector<sweep::Run> expand(const json& spec) { return sweep::expand(sweep::SweepSpec::from_json(spec, "spec"), resolver()); }

std::string label(const sweep::Run& run, const std::string& column) {
  for (const auto& [c, v] : run.labels) {
    if (c == column) return v;
  }
  FAIL("no column " << column);
  return "";
}

const json kBase = {{"agents", {"random", "count"}},
                    {"rooms", {"2x2", "3x3"}},
                    {"seeds", "1:4"},
                    {"grid", {{"random:forward_probability", {0.3, 0.9}}}}};

}  // namespace

TEST_CASE("a spec expands to its cartesian product; a key scoped to one agent does not multiply the others", "[sweep]") {
  const auto runs = expand(kBase);
  REQUIRE(runs.size() == 6u);  // random: 2 layouts x 2 values; count: 2 layouts
  std::set<std::string> ids;
  for (const auto& r : runs) ids.insert(r.id);
  CHECK(ids.size() == 6u);
  CHECK(label(runs[0], "agent") == "random");
  CHECK(label(runs[0], "rooms") == "2x2");
  CHECK(label(runs[0], "random:forward_probability") == "0.3");
  CHECK(runs[0].execution["options"] == json{{"forward_probability", 0.3}});
  CHECK(label(runs[1], "random:forward_probability") == "0.9");
  CHECK(label(runs[4], "agent") == "count");
  CHECK(label(runs[4], "random:forward_probability").empty());
  CHECK(runs[4].execution["options"] == json::object());
  CHECK(sweep::label_columns(sweep::SweepSpec::from_json(kBase, "spec")) ==
        std::vector<std::string>{"suite", "agent", "rooms", "room_size", "random:forward_probability"});
}

TEST_CASE("run ids survive edits that do not change the run, and change with what does", "[sweep]") {
  const auto before = expand(kBase);
  json edited = kBase;
  edited["grid"]["random:forward_probability"] = {0.9, 0.5, 0.3};  // reordered, one value added
  edited["rooms"] = {"3x3", "2x2", "3x4"};
  const auto after = expand(edited);
  std::set<std::string> ids_after;
  for (const auto& r : after) ids_after.insert(r.id);
  for (const auto& r : before) CHECK(ids_after.count(r.id) == 1);
  CHECK(after.size() == 3u * 3u + 3u);

  json other_seeds = kBase;
  other_seeds["seeds"] = "1:5";
  for (const auto& r : expand(other_seeds)) {
    for (const auto& b : before) CHECK(r.id != b.id);
  }
  // A variant's name is a label, not part of the run.
  json named = kBase;
  named.erase("grid");
  named["variants"] = {{"straight", {{"random:forward_probability", 0.9}}}};
  const auto variant_runs = expand(named);
  CHECK(variant_runs[0].id == before[1].id);
  CHECK(label(variant_runs[0], "variant") == "straight");
  CHECK(label(variant_runs[2], "variant").empty());  // count: the variant does not touch it
}

TEST_CASE("bad specs are rejected with one line naming the problem", "[sweep]") {
  auto error_of = [](const json& spec) -> std::string {
    try {
      expand(spec);
    } catch (const Error& e) {
      return e.what();
    }
    return "(accepted)";
  };
  json s = kBase;
  s["sedes"] = "1:3";
  CHECK_THAT(error_of(s), Catch::Contains("sedes: unknown key"));
  s = kBase;
  s["grid"]["random:forward_probability"] = json::array();
  CHECK_THAT(error_of(s), Catch::Contains("expected a non-empty list"));
  s = kBase;
  s["grid"] = json::object();
  CHECK_THAT(error_of(s), Catch::Contains("grid: expected a non-empty object"));
  s = kBase;
  s["agents"] = {"random", "nobody"};
  CHECK_THAT(error_of(s), Catch::Contains("unknown agent 'nobody'"));
  s = kBase;
  s["agents"] = json::array();
  CHECK_THAT(error_of(s), Catch::Contains("agents: name at least one agent"));
  s = kBase;
  s["grid"] = {{"forward_probability", {0.5}}};  // count has no such option
  CHECK_THAT(error_of(s), Catch::Contains("count.forward_probability: unknown option") && Catch::Contains("AGENT:KEY"));
  s = kBase;
  s["grid"] = {{"frontier:x", {1}}};
  CHECK_THAT(error_of(s), Catch::Contains("'frontier' is not one of the spec's agents"));
  s = kBase;
  s["grid"] = {{"random:forward_probability", {2.0}}};
  CHECK_THAT(error_of(s), Catch::Contains("random.forward_probability: must lie in [0, 1]"));
  s = kBase;
  s["checkpoints"] = {{"mine", {{"ego", "no/such/ego.pt"}, {"allo", "no/such/allo.pt"}}}};
  CHECK_THAT(error_of(s), Catch::Contains("checkpoints.mine.ego: no such file: no/such/ego.pt"));
  s = kBase;
  s["seeds"] = "5:1";
  CHECK_THAT(error_of(s), Catch::Contains("seeds"));
  s = kBase;
  s["rooms"] = {"3x"};
  CHECK(error_of(s) != "(accepted)");
  s = kBase;
  s["suites"] = {"exploraton"};
  CHECK_THAT(error_of(s), Catch::Contains("suites"));
}

TEST_CASE("a training spec crosses methods with seeds, ids hashing what trains, and is read strictly", "[sweep][train]") {
  sweep::AgentResolver r = resolver();
  r.resolve_training = [](const sweep::TrainSpec& train, const std::string& method, std::uint64_t seed) {
    const json config = {{"method", method}, {"seed", seed}, {"updates", train.updates}};
    return sweep::ResolvedAgent{config, config};
  };
  const json spec = {{"train", {{"methods", {"count", "cbet"}}, {"seeds", {1, 2}}}}};
  const auto runs = sweep::expand(sweep::SweepSpec::from_json(spec, "spec"), r);
  REQUIRE(runs.size() == 4);
  CHECK(sweep::is_training_run(runs[0]));
  CHECK(runs[0].labels == std::vector<std::pair<std::string, std::string>>{{"method", "count"}, {"seed", "1"}});
  CHECK(runs[3].labels == std::vector<std::pair<std::string, std::string>>{{"method", "cbet"}, {"seed", "2"}});
  CHECK(sweep::label_columns(sweep::SweepSpec::from_json(spec, "spec")) == std::vector<std::string>{"method", "seed"});
  std::set<std::string> ids;
  for (const auto& run : runs) ids.insert(run.id);
  CHECK(ids.size() == 4);
  // More updates is another training run; the same point in another spec is the same one.
  json longer = spec;
  longer["train"]["updates"] = 10;
  CHECK(sweep::expand(sweep::SweepSpec::from_json(longer, "spec"), r)[0].id != runs[0].id);
  json one = {{"train", {{"methods", {"count"}}, {"seeds", {1}}}}};
  CHECK(sweep::expand(sweep::SweepSpec::from_json(one, "spec"), r)[0].id == runs[0].id);

  auto error_of = [&r](const json& bad) -> std::string {
    try {
      sweep::expand(sweep::SweepSpec::from_json(bad, "spec"), r);
    } catch (const Error& e) {
      return e.what();
    }
    return "(accepted)";
  };
  json s = spec;
  s["agents"] = {"random"};
  CHECK_THAT(error_of(s), Catch::Contains("spec.agents: a training sweep takes \"train\" alone"));
  s = spec;
  s["train"]["methods"] = json::array();
  CHECK_THAT(error_of(s), Catch::Contains("train.methods: name at least one method"));
  s = spec;
  s["train"]["seeds"] = {1, 1};
  CHECK_THAT(error_of(s), Catch::Contains("train.seeds: 1 is named twice"));
  s = spec;
  s["train"]["epochs"] = 3;
  CHECK_THAT(error_of(s), Catch::Contains("train.epochs: unknown key"));
  s = spec;
  s["train"]["configs"] = {{"count", "no/such/config.json"}};
  CHECK_THAT(error_of(s), Catch::Contains("train.configs.count: no such file: no/such/config.json"));
}

TEST_CASE("a training spec is refused by a binary without the trainer", "[sweep][train]") {
  try {
    sweep::expand(sweep::SweepSpec::from_json({{"train", {{"methods", {"count"}}}}}, "spec"), resolver());
    FAIL("accepted");
  } catch (const ConfigError& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("built without the RL trainer"));
  }
}

TEST_CASE("a run record reads back as the same run", "[sweep]") {
  for (const auto& run : expand(kBase)) {
    const sweep::Run back = sweep::run_from_json(sweep::run_to_json(run), "run.json");
    CHECK(back.id == run.id);
    CHECK(back.labels == run.labels);
    CHECK(back.identity == run.identity);
    CHECK(back.execution == run.execution);
  }
  CHECK_THROWS_AS(sweep::run_from_json(json{{"id", "x"}}, "run.json"), FormatError);
}

TEST_CASE("a detour sweep runs on the three Tolman maps unless the spec names one", "[sweep]") {
  json spec = kBase;
  spec["suites"] = {"detour"};
  spec.erase("grid");
  const auto runs = expand(spec);
  REQUIRE(runs.size() == 6u);  // 2 agents x 3 maps; the rooms axis is not the maze here
  std::set<std::string> maps;
  for (const auto& r : runs) {
    maps.insert(label(r, "rooms"));
    CHECK(r.execution["maze"].contains("map"));
  }
  CHECK(maps == std::set<std::string>{"tolman_detour", "tolman_detour_a", "tolman_detour_b"});
  spec["map"] = haif::test::source_dir() + "/env/maps/tolman_detour_a.map";
  const auto one = expand(spec);
  REQUIRE(one.size() == 2u);
  CHECK(label(one[0], "rooms") == "tolman_detour_a");
}
