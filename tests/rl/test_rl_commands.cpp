// `haif train rl`, `haif export rl` and `haif eval --agents rl:*` from the command line: one-line
// errors that leave nothing behind, a card bound to the shipped bytes, and the policy evaluated
// by the harness like every other agent.
#include <algorithm>
#include <filesystem>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "haif/core/config.hpp"
#include "haif/core/files.hpp"
#include "haif/core/hash.hpp"
#include "rl_checkpoint.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using haif::test::run_command;

namespace {

const char* kTinyConfig = R"({"net": {"conv_channels": 8, "hidden": 16, "embedding": 8},
  "learner": {"envs": 4, "unroll": 10, "updates": 4, "log_every": 2, "validate_every": 100, "checkpoint_every": 100},
  "mazes": {"rows": 2, "cols": 2, "room_sizes": [3], "mazes_per_size": 10, "max_steps": 60},
  "validation": {"rows": 2, "cols": 2, "room_size": 3, "episodes": 4, "max_steps": 60}})";

void expect_one_line_error(const haif::test::CommandResult& r, const std::string& fragment) {
  INFO(r.output);
  CHECK(r.exit_code != 0);
  CHECK(r.output.rfind("haif: error: ", 0) == 0);
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  CHECK(r.output.find(fragment) != std::string::npos);
}

}  // namespace

TEST_CASE("haif train rl refuses bad flags and configs in one line, leaving no run folder", "[rl][cli]") {
  const std::string dir = haif::test::scratch_dir("rl-cli-errors");
  const std::string haif = haif::test::haif_binary() + " train rl --quiet --out " + dir + "/run";
  expect_one_line_error(run_command(haif + " 2>&1"), "name the method with --method");
  expect_one_line_error(run_command(haif + " --method dreamer 2>&1"), "expected count, rnd, icm, cbet, noveld or e3b");
  haif::write_file_atomic(dir + "/bad.json", R"({"learner": {"unrol": 5}})");
  expect_one_line_error(run_command(haif + " --method count --config " + dir + "/bad.json 2>&1"), "learner.unrol");
  haif::write_file_atomic(dir + "/broken.json", "{\"learner\": ");
  expect_one_line_error(run_command(haif + " --method count --config " + dir + "/broken.json 2>&1"), "broken.json");
  expect_one_line_error(run_command(haif::test::haif_binary() + " train rl --resume " + dir + "/none 2>&1"), "checkpoint.pt");
  CHECK_FALSE(fs::exists(dir + "/run"));
}

TEST_CASE("haif export rl binds the card to the shipped bytes and haif eval runs the policy as rl:cbet", "[rl][cli][export]") {
  const std::string dir = haif::test::scratch_dir("rl-cli-export");
  haif::write_file_atomic(dir + "/tiny.json", kTinyConfig);
  const auto trained = run_command(haif::test::haif_binary() + " train rl --quiet --threads 1 --method cbet --config " + dir +
                                   "/tiny.json --out " + dir + "/run 2>&1");
  INFO(trained.output);
  REQUIRE(trained.exit_code == 0);
  const auto shipped = run_command(haif::test::haif_binary() + " export rl --run " + dir + "/run --out " + dir + "/weights/cbet.pt 2>&1");
  INFO(shipped.output);
  REQUIRE(shipped.exit_code == 0);
  const nlohmann::json card = haif::load_json_file(dir + "/weights/cbet.json");
  CHECK(card["sha256"] == haif::sha256_file_hex(dir + "/weights/cbet.pt"));
  CHECK(card["kind"] == "rl:cbet");
  CHECK(card["step"] == 4);
  CHECK(card["train"]["method"] == "cbet");
  CHECK(card.contains("goal_success"));
  CHECK(card["data"]["frames"] == 160);

  // A validation of other bytes is refused, and nothing is written.
  nlohmann::json other = haif::load_json_file(dir + "/run/validation.json");
  other["checkpoint_sha256"] = std::string(64, '0');
  haif::write_file_atomic(dir + "/other.json", other.dump());
  expect_one_line_error(run_command(haif::test::haif_binary() + " export rl --run " + dir + "/run --eval " + dir + "/other.json --out " + dir +
                                    "/weights/again.pt 2>&1"),
                        "the evaluation measured");
  CHECK_FALSE(fs::exists(dir + "/weights/again.pt"));

  const auto evaluated = run_command(haif::test::haif_binary() + " eval --quiet --suite goal --agents rl:cbet --rl-weights cbet=" + dir +
                                     "/weights/cbet.pt --rooms 2x2 --room-size 3 --seeds 0:2 --out " + dir + "/eval 2>&1");
  INFO(evaluated.output);
  REQUIRE(evaluated.exit_code == 0);
  CHECK(haif::read_file(dir + "/eval/episodes.jsonl").find("rl:cbet") != std::string::npos);
  // Sampling is another agent variant: its episodes do not mix with the greedy ones.
  const auto sampled = run_command(haif::test::haif_binary() + " eval --quiet --suite goal --agents rl:cbet --rl-sample --rl-weights cbet=" + dir +
                                   "/weights/cbet.pt --rooms 2x2 --room-size 3 --seeds 0:2 --out " + dir + "/eval 2>&1");
  INFO(sampled.output);
  REQUIRE(sampled.exit_code == 0);
  CHECK(sampled.output.find("2 run now") != std::string::npos);
  expect_one_line_error(run_command(haif::test::haif_binary() + " eval --quiet --agents random --rl-sample --rooms 2x2 --seeds 0:1 --out " + dir +
                                    "/eval4 2>&1"),
                        "--rl-sample: --agents names no rl:* agent");
  expect_one_line_error(run_command(haif::test::haif_binary() + " eval --quiet --suite goal --agents rl:count --rl-weights cbet=" + dir +
                                    "/weights/cbet.pt --rooms 2x2 --seeds 0:1 --out " + dir + "/eval2 2>&1"),
                        "--agents does not name rl:cbet");
  expect_one_line_error(run_command(haif::test::haif_binary() + " eval --quiet --suite goal --agents rl:count --rl-weights count=" + dir +
                                    "/weights/cbet.pt --rooms 2x2 --seeds 0:1 --out " + dir + "/eval3 2>&1"),
                        "a policy trained with cbet, not count");
}

TEST_CASE("haif sweep trains each method and seed of a training spec, as haif train rl would, and resumes", "[rl][cli][sweep]") {
  const std::string dir = haif::test::scratch_dir("rl-cli-sweep");
  haif::write_file_atomic(dir + "/tiny.json", kTinyConfig);
  nlohmann::json explore = nlohmann::json::parse(kTinyConfig);
  explore["intrinsic"] = {{"extrinsic", false}};
  haif::write_file_atomic(dir + "/explore.json", explore.dump());
  nlohmann::json transfer = nlohmann::json::parse(kTinyConfig);
  transfer["intrinsic"] = {{"transfer_from", "the run's own first stage"}};
  haif::write_file_atomic(dir + "/transfer.json", transfer.dump());
  const nlohmann::json spec = {{"train",
                                {{"methods", {"count", "cbet"}},
                                 {"seeds", {3}},
                                 {"configs", {{"count", dir + "/tiny.json"}, {"cbet-explore", dir + "/explore.json"}, {"cbet", dir + "/transfer.json"}}}}}};
  haif::write_file_atomic(dir + "/spec.json", spec.dump());
  const std::string sweep = haif::test::haif_binary() + " sweep run " + dir + "/spec.json --out " + dir + "/sweep -q 2>&1";
  const auto first = run_command(sweep);
  INFO(first.output);
  REQUIRE(first.exit_code == 0);
  CHECK(first.output.find("2 run now, 0 failed") != std::string::npos);
  const std::string table = haif::read_file(dir + "/sweep/sweep.csv");
  CHECK(table.rfind("id,method,seed,updates,frames,", 0) == 0);
  CHECK(std::count(table.begin(), table.end(), '\n') == 3);

  // The sweep's count run is the one command's run, weight for weight (one thread, its seed;
  // the files differ in the wall time their run records hold).
  const auto alone = run_command(haif::test::haif_binary() + " train rl --quiet --threads 1 --minutes 0 --seed 3 --method count --config " + dir +
                                 "/tiny.json --out " + dir + "/alone 2>&1");
  INFO(alone.output);
  REQUIRE(alone.exit_code == 0);
  std::string count_run;
  for (const auto& entry : fs::directory_iterator(dir + "/sweep/runs")) {
    if (fs::exists(entry.path() / "count" / "final.pt")) count_run = entry.path().string();
  }
  REQUIRE_FALSE(count_run.empty());
  const haif::rl::RlCheckpoint swept = haif::rl::load_rl_checkpoint(count_run + "/count/final.pt");
  const haif::rl::RlCheckpoint single = haif::rl::load_rl_checkpoint(dir + "/alone/final.pt");
  const auto swept_parameters = swept.models.policy->named_parameters();
  const auto single_parameters = single.models.policy->named_parameters();
  REQUIRE(swept_parameters.size() == single_parameters.size());
  for (const auto& item : swept_parameters) CHECK(torch::equal(item.value(), single_parameters[item.key()]));

  const auto again = run_command(sweep);
  INFO(again.output);
  REQUIRE(again.exit_code == 0);
  CHECK(again.output.find("2 already done, 0 run now") != std::string::npos);
  if (run_command("command -v gnuplot >/dev/null 2>&1").exit_code != 0) {
    HAIF_SKIP_OR_FAIL("gnuplot is missing: the training sweep's report was not built (tools/setup.sh installs it)");
    return;
  }
  const auto report = run_command(haif::test::haif_binary() + " report " + dir + "/sweep --out " + dir + "/report.html 2>&1");
  INFO(report.output);
  REQUIRE(report.exit_code == 0);
  CHECK(haif::read_file(dir + "/report.html").find("Learning curves") != std::string::npos);
}

TEST_CASE("weights/rl/ holds the six policies, each matching its card and loading as its method", "[rl][weights]") {
  for (const std::string method : {"count", "rnd", "icm", "cbet", "noveld", "e3b"}) {
    INFO(method);
    const std::string weights = haif::test::source_dir() + "/weights/rl/" + method + ".pt";
    REQUIRE(fs::exists(weights));
    const nlohmann::json card = haif::load_json_file(haif::test::source_dir() + "/weights/rl/" + method + ".json");
    CHECK(haif::sha256_file_hex(weights) == card.at("sha256").get<std::string>());
    // The card's validation was measured on these very bytes, and the card names no machine's path.
    CHECK(card.at("evaluation").at("checkpoint_sha256") == card.at("sha256"));
    CHECK(card.dump().find("\"/") == std::string::npos);
    CHECK(fs::file_size(weights) < 20u * 1024u * 1024u);
    CHECK(card.at("kind") == "rl:" + method);
    CHECK(card.at("reproduce") == "tools/train_rl_weights.sh " + method);
    const haif::rl::RlCheckpoint shipped = haif::rl::load_rl_checkpoint(weights);
    CHECK(haif::rl::method_name(shipped.config.method) == method);
    CHECK(shipped.step == card.at("step").get<std::int64_t>());
    CHECK_FALSE(shipped.has_optimizer);
    // C-BET's transfer policy carries its frozen explorer, so the one file is the whole agent.
    CHECK(static_cast<bool>(shipped.models.explorer) == (method == "cbet"));
  }
}
