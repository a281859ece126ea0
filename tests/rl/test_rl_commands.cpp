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
  expect_one_line_error(run_command(haif + " --method dreamer 2>&1"), "expected count, rnd, icm or cbet");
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
