// The checkpoint axis's quality figures: read from the model card beside each weights file, and
// refused (with the reason) when the card is missing or belongs to other bytes.
#include <catch2/catch.hpp>

#include "haif/core/files.hpp"
#include "haif/core/hash.hpp"
#include "haif/sweep/checkpoint_quality.hpp"
#include "test_support.hpp"

using namespace haif;
using nlohmann::json;

namespace {

// Weights whose card reports `card`, with the card's sha256 set to that of the bytes.
std::string weights_with_card(const std::string& dir, const std::string& name, json card, bool bind = true) {
  const std::string weights = dir + "/" + name + ".pt";
  write_file_atomic(weights, "weights of " + name);
  card["sha256"] = bind ? sha256_file_hex(weights) : std::string(64, '0');
  write_file_atomic(dir + "/" + name + ".json", card.dump());
  return weights;
}

sweep::Run run_with(const std::string& checkpoint, const std::string& ego, const std::string& allo) {
  sweep::Run run;
  run.id = checkpoint;
  run.labels = {{"agent", "haif"}, {"checkpoint", checkpoint}};
  run.execution = {{"options", {{"checkpoint_ego", ego}, {"checkpoint_allo", allo}}}};
  return run;
}

}  // namespace

TEST_CASE("each checkpoint's quality comes from its own model cards", "[sweep]") {
  const std::string dir = test::scratch_dir("sweep_checkpoint_quality");
  const std::string early_ego = weights_with_card(dir, "early_ego", {{"step", 250}, {"mse_ratio_5", 0.5}});
  const std::string early_allo = weights_with_card(dir, "early_allo", {{"step", 250}, {"mse_unvisited_after_3", {{"4", 0.02}, {"5", 0.04}}}});
  const std::string late_ego = weights_with_card(dir, "late_ego", {{"step", 9000}, {"mse_ratio_5", 0.12}});
  const std::string stale_allo = weights_with_card(dir, "stale_allo", {{"step", 9000}, {"mse_unvisited_after_3", {{"4", 0.01}}}}, false);
  const std::string bare_ego = dir + "/bare_ego.pt";
  write_file_atomic(bare_ego, "no card beside me");

  sweep::SweepPlan plan;
  plan.columns = {"agent", "checkpoint"};
  plan.runs = {run_with("early", early_ego, early_allo), run_with("late", late_ego, stale_allo), run_with("bare", bare_ego, early_allo)};
  const auto q = sweep::checkpoint_qualities(plan);
  REQUIRE(q.size() == 3);

  REQUIRE(q.at("early").ego.error);
  CHECK(*q.at("early").ego.error == Approx(0.5));
  CHECK(q.at("early").ego.step == 250);
  REQUIRE(q.at("early").allo.error);
  CHECK(*q.at("early").allo.error == Approx(0.03));  // the mean over the card's room widths

  CHECK(*q.at("late").ego.error == Approx(0.12));
  CHECK_FALSE(q.at("late").allo.error);
  CHECK_THAT(q.at("late").allo.problem, Catch::Contains("its sha256 is not that of"));

  CHECK_FALSE(q.at("bare").ego.error);
  CHECK_THAT(q.at("bare").ego.problem, Catch::Contains("no model card"));
}

TEST_CASE("a plan without a checkpoint axis has no checkpoint qualities", "[sweep]") {
  sweep::SweepPlan plan;
  plan.columns = {"agent"};
  sweep::Run run;
  run.labels = {{"agent", "frontier"}};
  plan.runs = {run};
  CHECK(sweep::checkpoint_qualities(plan).empty());
}
