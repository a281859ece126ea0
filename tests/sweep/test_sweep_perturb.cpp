// The sweep's perturbation axis: one run per perturbation, a "perturb" column, the clean run's
// id unchanged by the axis, equivalent spellings refused, bad texts one line naming the key, and
// the runs' episodes keyed apart.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "haif/baselines/factory.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/eval/results_file.hpp"
#include "haif/perturb/perturb_spec.hpp"
#include "haif/sweep/spec.hpp"
#include "test_support.hpp"

using namespace haif;
using nlohmann::json;

namespace {

sweep::AgentResolver perturb_resolver() {
  static const agent::AgentFactory factory = [] {
    agent::AgentFactory made;
    baselines::add_baseline_agents(made);
    return made;
  }();
  sweep::AgentResolver r;
  r.check_name = [](const std::string& agent) { factory.description(agent); };
  r.uses_models = [](const std::string&) { return false; };
  r.resolve = [](const std::string& agent, const sweep::AgentSettings& settings) {
    factory.check_options(agent, settings.overrides);
    return sweep::ResolvedAgent{settings.overrides, settings.overrides};
  };
  return r;
}

std::vector<sweep::Run> perturb_expand(const json& spec) { return sweep::expand(sweep::SweepSpec::from_json(spec, "spec"), perturb_resolver()); }

std::string perturb_spec_error(const json& spec) {
  try {
    perturb_expand(spec);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

const json kPerturbBase = {{"agents", {"count"}}, {"rooms", {"2x2"}}, {"seeds", "1:3"}};

}  // namespace

TEST_CASE("a perturb axis makes one run per perturbation and keeps the clean run's id", "[sweep][perturb]") {
  json spec = kPerturbBase;
  spec["perturb"] = {"none", "moderate", "noise=16,drop=0.1"};
  const auto runs = perturb_expand(spec);
  REQUIRE(runs.size() == 3u);
  CHECK(sweep::label_columns(sweep::SweepSpec::from_json(spec, "spec")) ==
        std::vector<std::string>{"suite", "agent", "rooms", "room_size", "perturb"});
  CHECK(runs[0].labels[4] == std::pair<std::string, std::string>{"perturb", "none"});
  CHECK(runs[1].labels[4] == std::pair<std::string, std::string>{"perturb", "moderate"});
  CHECK(runs[0].id == perturb_expand(kPerturbBase).at(0).id);  // the axis does not move the clean run
  CHECK_FALSE(runs[0].execution.contains("perturb"));
  CHECK(runs[1].execution["perturb"] == perturb::level("moderate").canonical());
  CHECK(runs[1].identity["perturb"] == perturb::level("moderate").canonical());
  CHECK(runs[2].execution["perturb"] == "noise=16,drop=0.1");
  CHECK(std::set<std::string>{runs[0].id, runs[1].id, runs[2].id}.size() == 3u);
  // A level spelled out is the same run as the level.
  json spelled = kPerturbBase;
  spelled["perturb"] = {perturb::level("moderate").canonical()};
  CHECK(perturb_expand(spelled).at(0).id == runs[1].id);
}

TEST_CASE("bad perturb axes are one line naming the problem", "[sweep][perturb]") {
  json spec = kPerturbBase;
  spec["perturb"] = {"noise=99"};
  CHECK(perturb_spec_error(spec) == "spec.perturb: noise=99 is outside 0..64 (pixel noise sigma, of 255)");
  spec["perturb"] = {"moderate", perturb::level("moderate").canonical()};
  CHECK(perturb_spec_error(spec) == "spec.perturb: 'moderate' and '" + perturb::level("moderate").canonical() + "' are the same perturbation");
  spec["perturb"] = json::array();
  CHECK(perturb_spec_error(spec).rfind("spec.perturb: name at least one perturbation", 0) == 0);
  spec["perturb"] = "moderate";
  CHECK(perturb_spec_error(spec).rfind("spec.perturb", 0) == 0);
}

TEST_CASE("haif sweep run keys perturbed runs' episodes apart and tables the axis", "[sweep][perturb]") {
  const std::string spec_path = test::scratch_dir("sweep_perturb_specs") + "/spec.json";
  write_file_atomic(spec_path, R"({"agents": ["count"], "rooms": ["2x2"], "seeds": "1:3", "perturb": ["none", "mild"]})");
  const std::string dir = test::scratch_path("sweep_perturb/run");
  const auto r = test::run_command(test::haif_binary() + " sweep run " + spec_path + " --out " + dir + " -q 2>&1");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  std::istringstream csv(read_file(dir + "/sweep.csv"));
  std::string header, row;
  std::getline(csv, header);
  CHECK(header.rfind("id,suite,agent,rooms,room_size,perturb,episodes,", 0) == 0);
  std::set<std::string> values;
  while (std::getline(csv, row)) {
    std::istringstream fields(row);
    std::string field;
    for (int column = 0; column <= 5; ++column) std::getline(fields, field, ',');
    values.insert(field);  // column 5: perturb
  }
  CHECK(values == std::set<std::string>{"none", "mild"});

  std::set<std::string> keys;
  for (const auto& entry : std::filesystem::directory_iterator(dir + "/runs")) {
    for (const auto& e : eval::read_episodes(entry.path().string() + "/episodes.jsonl")) keys.insert(e["key"].get<std::string>());
  }
  const std::string tag = perturb::level("mild").tag();
  CHECK(keys == std::set<std::string>{"count/exploration/2x2/1", "count/exploration/2x2/2", "count/exploration/2x2~" + tag + "/1",
                                      "count/exploration/2x2~" + tag + "/2"});

  write_file_atomic(spec_path, R"({"agents": ["count"], "seeds": "1:3", "perturb": ["mild", "views=loud"]})");
  const auto bad = test::run_command(test::haif_binary() + " sweep run " + spec_path + " --out " + test::scratch_path("sweep_perturb/bad") + " -q 2>&1");
  CHECK(bad.exit_code == 1);
  CHECK(bad.output.rfind("haif: error: " + spec_path + ".perturb: 'views=loud' is not a level", 0) == 0);
  CHECK(std::count(bad.output.begin(), bad.output.end(), '\n') == 1);
}
