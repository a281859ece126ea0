// The `haif` command line as a user meets it: help works, bad input is one line and a non-zero
// exit, and the commands produce what they promise.
#include <algorithm>
#include <filesystem>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "haif/core/files.hpp"
#include "test_support.hpp"

using haif::test::run_command;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

std::string haif_command(const std::string& arguments) { return haif::test::haif_binary() + " " + arguments; }

std::size_t line_count(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

void check_one_line_error(const std::string& arguments, const std::string& expected) {
  INFO("haif " << arguments);
  const auto result = run_command(haif_command(arguments));
  CHECK(result.exit_code != 0);
  CHECK(line_count(result.output) == 1);
  CHECK_THAT(result.output, StartsWith("haif: error: ") && Contains(expected));
}

std::string scratch_dir(const std::string& name) { return haif::test::scratch_dir(name); }

}  // namespace

void check_help(const char* command) {
  INFO("haif " << command << " --help");
  const auto result = run_command(haif_command(std::string(command) + " --help"));
  CHECK(result.exit_code == 0);
  CHECK_THAT(result.output, Contains("Usage"));
}

TEST_CASE("every command has --help", "[cli]") {
  for (const char* command : {"", "render", "play", "bench", "bench env", "eval", "report", "map build", "sweep", "sweep run", "sweep status"}) {
    check_help(command);
  }
}

#ifdef HAIF_HAS_LEARNING
TEST_CASE("every learning command has --help", "[cli]") {
  for (const char* command : {"collect", "train", "train ego", "eval ego", "export ego", "bench ego", "train allo", "eval place", "export allo",
                              "bench allo", "run", "bench agent", "train rl", "export rl", "train view", "eval view", "export view"}) {
    check_help(command);
  }
}

// LibTorch is a module beside the binary (tools/learning_module.hpp), loaded only by the command
// lines that need it: a binary copied without it still runs everything else, which proves those
// never load it, and a learning command says in one line what is missing.
TEST_CASE("without its learning module haif still runs the commands that need no LibTorch, and names the module for the others", "[cli]") {
  const std::string dir = scratch_dir("no_learning_module");
  std::filesystem::copy_file(haif::test::haif_binary(), dir + "/haif", std::filesystem::copy_options::overwrite_existing);
  const std::string alone = dir + "/haif ";
  CHECK(run_command(alone + "render --rooms 2x2 --seed 3 --out " + dir + "/m.png").exit_code == 0);
  CHECK(run_command(alone + "eval --agents frontier,count --rooms 2x2 --seeds 1:3 -q --out " + dir + "/eval").exit_code == 0);
  CHECK(run_command(alone + "eval --help").exit_code != 0);  // its help lists `eval ego` and `eval place`
  for (const char* command : {"train ego --help", "run --out x", "eval --agents haif --out y", "--help"}) {
    INFO("haif " << command);
    const auto result = run_command(alone + command);
    CHECK(result.exit_code == 1);
    CHECK(line_count(result.output) == 1);
    CHECK_THAT(result.output, StartsWith("haif: error: ") && Contains("libhaif_learning.so is missing"));
  }
}

TEST_CASE("the learning commands reject bad input with one line", "[cli]") {
  check_one_line_error("train", "name a command");
  check_one_line_error("collect --out /tmp/x --mazes-per-width 0", "mazes-per-width");
  check_one_line_error("train ego --data /no/such/data --out /tmp/haif-test-run", "manifest");
  check_one_line_error("eval ego --checkpoint /no/such.pt --data /no/such/data", "/no/such.pt");
  check_one_line_error("train allo --data /no/such/data --out /tmp/haif-test-run-allo", "manifest");
  check_one_line_error("eval place --checkpoint /no/such.pt", "/no/such.pt");
  check_one_line_error("eval place --checkpoint " + haif::test::source_dir() + "/weights/ego.pt --mazes 1", "not an allocentric-model checkpoint");
  check_one_line_error("eval place --checkpoint x.pt --widths 9", "--widths");
  check_one_line_error("run --seed 99999999999999999999 --out /tmp/haif-test-run-seed", "99999999999999999999");
  check_one_line_error("collect --out /tmp/haif-test-collect-seed --first-maze-seed 18446744073709551616", "18446744073709551616");
  const std::string dir = scratch_dir("bad_learning_config");
  haif::write_file_atomic(dir + "/allo.json", R"({"train": {"view": 40}})");
  check_one_line_error("train allo --config " + dir + "/allo.json --out " + dir + "/run", "view");
  // The view reader draws its views as it trains: no --data; its checkpoints are refused as others'.
  check_one_line_error("train view --data /no/such/data --out " + dir + "/view-run", "--data");
  haif::write_file_atomic(dir + "/view.json", R"({"train": {"layouts": ["3by3"]}})");
  check_one_line_error("train view --config " + dir + "/view.json --out " + dir + "/view-run", "ROWSxCOLS");
  CHECK_FALSE(std::filesystem::exists(dir + "/view-run"));
  const std::string ego = haif::test::source_dir() + "/weights/ego.pt";
  check_one_line_error("eval view --checkpoint " + ego, "not a view-reader checkpoint");
  check_one_line_error("eval --agents haif --set cell_reader=learned --checkpoint-view " + ego + " --rooms 2x2 --seeds 1:2 -q --out " + dir + "/e",
                       "not a view-reader checkpoint");
  check_one_line_error("eval --agents haif --set preset=paper --set cell_reader=learned --rooms 2x2 --seeds 1:2 -q --out " + dir + "/e",
                       "agent.cell_reader");
}
#else
TEST_CASE("without LibTorch the learning commands do not exist, and say nothing else", "[cli]") {
  check_one_line_error("train ego --data x --out y", "train");
  check_one_line_error("eval --agents haif --out /tmp/x", "haif");
  check_one_line_error("eval --agents rl:count --out /tmp/x", "rl:count");
}
#endif

TEST_CASE("bad flags and inputs give one line and a non-zero exit", "[cli]") {
  check_one_line_error("render --rooms 4y5 --out /tmp/x.png", "4y5");
  check_one_line_error("render --rooms 11x2 --out /tmp/x.png", "rooms_rows");
  check_one_line_error("render --room-size 2 --out /tmp/x.png", "room_tiles");
  check_one_line_error("render --no-such-flag", "no-such-flag");
  check_one_line_error("render --map /no/such.map --out /tmp/x.png", "/no/such.map");
  check_one_line_error("render --seed -3 --out /tmp/x.png", "seed");
  // A seed too large for 64 bits is refused, never replaced by the largest one.
  check_one_line_error("render --seed 99999999999999999999 --out /tmp/x.png", "99999999999999999999");
  check_one_line_error("render --seed 12abc --out /tmp/x.png", "12abc");
  check_one_line_error("bench env --seconds 0", "--seconds");
  check_one_line_error("frobnicate", "frobnicate");
  const std::string dir = scratch_dir("bad_config");
  haif::write_file_atomic(dir + "/c.json", R"({"maze": {"room_tile": 5}})");
  check_one_line_error("render --config " + dir + "/c.json --out " + dir + "/m.png", "room_tile");
  haif::write_file_atomic(dir + "/broken.json", R"({"maze": {)");
  check_one_line_error("render --config " + dir + "/broken.json --out " + dir + "/m.png", "broken.json");
}

TEST_CASE("render writes a PNG from a seed or a map file", "[cli]") {
  const std::string dir = scratch_dir("render");
  const auto result = run_command(haif_command("render --rooms 2x3 --seed 5 --out " + dir + "/maze.png --save-map " + dir + "/maze.map"));
  REQUIRE(result.exit_code == 0);
  CHECK_THAT(result.output, Contains("2x3"));
  CHECK(haif::read_file(dir + "/maze.png").substr(1, 3) == "PNG");
  const auto again = run_command(haif_command("render --map " + dir + "/maze.map --out " + dir + "/again.png"));
  REQUIRE(again.exit_code == 0);
  CHECK(haif::read_file(dir + "/again.png") == haif::read_file(dir + "/maze.png"));
}

TEST_CASE("play with scripted keys saves an episode in the fixture format", "[cli]") {
  const std::string dir = scratch_dir("play");
  const auto result = run_command(haif_command("play --rooms 2x2 --seed 3 --keys wwdwwaw --quiet --save " + dir + " --name walk"));
  REQUIRE(result.exit_code == 0);
  const auto episode = nlohmann::json::parse(haif::read_file(dir + "/walk.json"));
  CHECK(episode.at("steps").size() == 8);  // the reset state and seven actions
  CHECK(haif::read_file(dir + "/walk.frames.png").substr(1, 3) == "PNG");
  check_one_line_error("play --keys wxz --quiet", "'x'");
}

TEST_CASE("bench env --json prints one object with the documented figures", "[cli][bench]") {
  const auto result = run_command(haif_command("bench env --json --seconds 0.05"));
  REQUIRE(result.exit_code == 0);
  const auto figures = nlohmann::json::parse(result.output);
  for (const char* key : {"symbolic_steps_per_s", "rgb_steps_per_s", "mazes_per_s"}) {
    INFO(key);
    REQUIRE(figures.contains(key));
    CHECK(figures[key].get<double>() > 0.0);
  }
}
