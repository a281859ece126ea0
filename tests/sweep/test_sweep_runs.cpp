// `haif sweep` with the local executor, as a user runs it: the table does not depend on --jobs,
// a sweep killed mid-run resumes with nothing run twice or lost, a failed run is reported and
// retried, bad specs fail before anything runs, and the report plots each swept key.
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "haif/core/files.hpp"
#include "haif/eval/gnuplot.hpp"
#include "test_support.hpp"

using namespace haif;
namespace fs = std::filesystem;

namespace {

// 2 agents x 2 layouts, random's forward probability at 2 values: 6 runs of 5 episodes.
const char* kSpec = R"({
  "suites": ["exploration"],
  "agents": ["random", "count"],
  "rooms": ["2x2", "3x3"],
  "seeds": "1:6",
  "grid": {"random:forward_probability": [0.4, 0.9]}
})";

std::string write_spec(const std::string& name, const std::string& text) {
  const std::string path = test::scratch_dir("sweep_specs") + "/" + name + ".json";
  write_file_atomic(path, text);
  return path;
}

test::CommandResult run_sweep(const std::string& spec, const std::string& dir, const std::string& extra = "") {
  return test::run_command(test::haif_binary() + " sweep run " + spec + " --out " + dir + " -q " + extra + " 2>&1");
}

std::multiset<std::string> all_keys(const std::string& dir) {
  std::multiset<std::string> keys;
  for (const auto& entry : fs::directory_iterator(dir + "/runs")) {
    const std::string file = entry.path().string() + "/episodes.jsonl";
    if (!fs::exists(file)) continue;
    std::istringstream in(read_file(file));
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty()) keys.insert(entry.path().filename().string() + "/" + nlohmann::json::parse(line)["key"].get<std::string>());
    }
  }
  return keys;
}

}  // namespace

TEST_CASE("a sweep's table is the same for any --jobs and names every swept key", "[sweep]") {
  const std::string spec = write_spec("base", kSpec);
  const std::string one = test::scratch_path("sweep/jobs1"), two = test::scratch_path("sweep/jobs2");
  const auto a = run_sweep(spec, one, "--jobs 1");
  INFO(a.output);
  REQUIRE(a.exit_code == 0);
  REQUIRE(run_sweep(spec, two, "--jobs 2").exit_code == 0);
  const std::string csv = read_file(one + "/sweep.csv");
  CHECK(csv == read_file(two + "/sweep.csv"));
  std::istringstream lines(csv);
  std::string header, row;
  std::getline(lines, header);
  CHECK(header.rfind("id,suite,agent,rooms,room_size,random:forward_probability,episodes,successes,success_rate,", 0) == 0);
  int rows = 0;
  while (std::getline(lines, row)) {
    ++rows;
    CHECK_THAT(row, Catch::Contains(",exploration,"));
  }
  CHECK(rows == 6);
  CHECK_THAT(csv, Catch::Contains(",count,2x2,4,,5,"));  // count: no forward probability, 5 episodes
  // Running it again runs nothing.
  const auto again = run_sweep(spec, one, "--jobs 2");
  CHECK_THAT(again.output, Catch::Contains("6 already done, 0 run now"));
  const auto status = test::run_command(test::haif_binary() + " sweep status " + one);
  CHECK_THAT(status.output, Catch::Contains("6 runs: 6 done, 0 running, 0 failed, 0 pending"));
}

TEST_CASE("a killed sweep resumes to the uninterrupted table, nothing run twice or lost", "[sweep]") {
  const std::string spec = write_spec("kill", kSpec);
  const std::string reference = test::scratch_path("sweep/reference"), killed = test::scratch_path("sweep/killed");
  REQUIRE(run_sweep(spec, reference, "--jobs 2").exit_code == 0);
  // SIGKILL once a dozen episodes are recorded, in the middle of the third run; the wait is
  // bounded (60 s), and should it expire the checks below fail. The sweep runs at the lowest
  // priority: on a loaded machine a watcher at the sweep's priority can miss the whole sweep.
  const std::string count = "cat " + killed + "/runs/*/episodes.jsonl 2>/dev/null | wc -l";
  const auto first = test::run_command("(nice -n 19 " + test::haif_binary() + " sweep run " + spec + " --out " + killed + " -q --jobs 2 >/dev/null 2>&1 & pid=$!; i=0;"
                                       " while [ \"$(" + count + ")\" -lt 12 ] && [ $i -lt 12000 ]; do sleep 0.005; i=$((i+1)); done;"
                                       " kill -KILL $pid; wait $pid; echo \"status $?\")");
  const auto partial = all_keys(killed).size();
  INFO("killed sweep: " << first.output << " after " << partial << " episodes");
  CHECK_THAT(first.output, Catch::Contains("status 137"));
  CHECK(partial >= 12u);
  CHECK(partial < 30u);
  const auto status = test::run_command(test::haif_binary() + " sweep status " + killed);
  CHECK_THAT(status.output, Catch::Contains("pending"));
  const auto second = run_sweep(spec, killed, "--jobs 2");
  INFO(second.output);
  REQUIRE(second.exit_code == 0);
  CHECK(read_file(killed + "/sweep.csv") == read_file(reference + "/sweep.csv"));
  const auto keys = all_keys(killed);
  CHECK(keys.size() == 30u);
  CHECK(std::set<std::string>(keys.begin(), keys.end()).size() == keys.size());
}

TEST_CASE("a failed run is reported, the others finish, and the same command retries it", "[sweep]") {
  const std::string spec = write_spec("fail", kSpec);
  const std::string dir = test::scratch_path("sweep/fail");
  REQUIRE(test::run_command(test::haif_binary() + " sweep run " + spec + " --out " + dir + " --dry-run").exit_code == 0);
  CHECK_FALSE(fs::exists(dir));  // a dry run writes nothing
  // Plan the sweep, then break one run's results file so that its evaluation fails.
  REQUIRE(run_sweep(spec, dir, "--jobs 2").exit_code == 0);
  std::string broken;
  for (const auto& entry : fs::directory_iterator(dir + "/runs")) {
    broken = entry.path().string();
    break;
  }
  fs::remove(broken + "/summary.json");
  write_file_atomic(broken + "/episodes.jsonl", "{\"key\": \"x\", \"steps\": 1}\n{\"key\": \"x\", \"steps\": 2}\n");
  const auto failed = run_sweep(spec, dir, "--jobs 2");
  INFO(failed.output);
  CHECK(failed.exit_code == 1);
  CHECK_THAT(failed.output, Catch::Contains("1 failed"));
  CHECK_THAT(failed.output, Catch::Contains("rerun the same command"));
  const auto status = test::run_command(test::haif_binary() + " sweep status " + dir);
  CHECK_THAT(status.output, Catch::Contains("5 done, 0 running, 1 failed, 0 pending"));
  CHECK_THAT(status.output, Catch::Contains("episodes.jsonl:2: episode x appears twice with different results (lines 1 and 2)"));  // the failure's one line
  fs::remove(broken + "/episodes.jsonl");
  const auto retried = run_sweep(spec, dir, "--jobs 2");
  INFO(retried.output);
  CHECK(retried.exit_code == 0);
  CHECK_THAT(retried.output, Catch::Contains("5 already done, 1 run now, 0 failed"));
}

TEST_CASE("bad specs and flags fail with one line before anything runs", "[sweep]") {
  const std::string dir = test::scratch_path("sweep/bad");
  for (const auto& [text, message] : std::vector<std::pair<std::string, std::string>>{
           {R"({"agents": ["random"], "seeds": "1:3", "grid": {"forward_probability": []}})", "expected a non-empty list"},
           {R"({"agents": ["randoom"], "seeds": "1:3"})", "unknown agent 'randoom'"},
           {R"({"agents": ["random"], "seeds": "1:3", "grid": {"speed": [1]}})", "random.speed: unknown key"},
           {R"({"agents": ["haif"], "seeds": "1:3", "checkpoints": {"a": {"ego": "missing.pt", "allo": "weights/allo.pt"}}})", "no such file: missing.pt"},
#ifdef HAIF_HAS_AGENT
           {R"({"agents": ["haif"], "seeds": "1:3", "grid": {"gama": [1, 2]}})", "did you mean 'gamma'"},
#endif
           {R"({"agents": ["random"], "seeds": "1:3", "rooms": []})", "rooms: name at least one"},
           {R"({"agents": ["random"], "seeds": "1:3",)", "invalid JSON"}}) {
    const auto result = run_sweep(write_spec("bad", text), dir);
    INFO(text << "\n" << result.output);
    CHECK(result.exit_code != 0);
    CHECK_THAT(result.output, Catch::Contains(message));
    CHECK(std::count(result.output.begin(), result.output.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(dir));
  }
  const std::string spec = write_spec("ok", kSpec);
  CHECK_THAT(run_sweep(spec, dir, "--executor pbs").output, Catch::Contains("--executor: 'pbs' is not local or slurm"));
  CHECK_THAT(run_sweep(spec, dir, "--wait").output, Catch::Contains("--wait is for --executor slurm"));
  CHECK_THAT(test::run_command(test::haif_binary() + " sweep status " + dir + " 2>&1").output, Catch::Contains("not a sweep folder"));
}

#ifdef HAIF_HAS_AGENT
TEST_CASE("the haif agent's variants and checkpoints expand with their own ids", "[sweep]") {
  const std::string spec = write_spec("haif", R"({
    "agents": ["haif", "frontier"], "rooms": ["3x4"], "seeds": "1:3",
    "checkpoints": {"shipped": {"ego": "weights/ego.pt", "allo": "weights/allo.pt"}},
    "variants": {"full": {}, "no-W2": {"haif:w_ego_gain": 0}, "authors": {"haif:preset": "authors"}}
  })");
  const auto dry = test::run_command(test::haif_binary() + " sweep run " + spec + " --out " + test::scratch_path("sweep/haif") +
                                     " --dry-run --executor slurm --partition short 2>&1");
  INFO(dry.output);
  REQUIRE(dry.exit_code == 0);
  CHECK_THAT(dry.output, Catch::Contains("4 runs"));
  CHECK_THAT(dry.output, Catch::Contains("agent=haif rooms=3x4 room_size=4 checkpoint=shipped variant=no-W2"));
  CHECK_THAT(dry.output, Catch::Contains("agent=frontier rooms=3x4 room_size=4\n"));
  CHECK_THAT(dry.output, Catch::Contains("#SBATCH --array=0-3"));
  CHECK_THAT(dry.output, Catch::Contains("#SBATCH --partition=short"));
}
#else
TEST_CASE("without LibTorch a spec naming the haif agent is refused before anything runs", "[sweep]") {
  const std::string spec = write_spec("haif", R"({"agents": ["haif"], "seeds": "1:3"})");
  const auto result = run_sweep(spec, test::scratch_path("sweep/haif"));
  CHECK(result.exit_code != 0);
  CHECK_THAT(result.output, Catch::Contains("unknown agent 'haif'"));
}
#endif

TEST_CASE("haif report on a sweep plots each swept key", "[sweep][report]") {
  if (!eval::gnuplot_available()) {
    HAIF_SKIP_OR_FAIL("gnuplot is not installed: the sweep report is not tested (tools/setup.sh installs it)");
    return;
  }
  const std::string spec = write_spec("report", kSpec);
  const std::string dir = test::scratch_path("sweep/report");
  REQUIRE(run_sweep(spec, dir, "--jobs 2").exit_code == 0);
  const std::string html = test::scratch_dir("sweep_report") + "/report.html";
  const auto result = test::run_command(test::haif_binary() + " report " + dir + " --out " + html + " 2>&1");
  INFO(result.output);
  REQUIRE(result.exit_code == 0);
  const std::string page = read_file(html);
  CHECK_THAT(page, Catch::Contains("Swept: random:forward_probability"));
  CHECK_THAT(page, Catch::Contains("Swept: agent"));
  CHECK_THAT(page, Catch::Contains("Swept: rooms"));
  CHECK_THAT(page, Catch::Contains("6 of 6 runs finished"));
  CHECK_THAT(page, Catch::Contains("data:image/png;base64,"));
  // Rows and series are named by what differs; the runs' hashes stay in the id column.
  CHECK_THAT(page, Catch::Contains("<th>id</th>"));
  CHECK_THAT(page, Catch::Contains("random forward_probability=0.4"));
  CHECK_THAT(page, Catch::Contains("random forward_probability=0.9"));
  CHECK_THAT(page, !Catch::Contains("random@"));
}

// The first "out/..." file a spec names that this checkout lacks, in the order the spec reader
// checks them (checkpoints by name, ego before allo); "" when it has them all.
std::string first_missing_generated_file(const std::string& spec_path) {
  const nlohmann::json spec = nlohmann::json::parse(haif::read_file(spec_path));
  if (!spec.contains("checkpoints")) return "";
  for (const auto& pair : spec["checkpoints"]) {
    for (const char* model : {"ego", "allo"}) {
      const std::string file = pair.value(model, "");
      if (file.rfind("out/", 0) == 0 && !fs::exists(test::source_dir() + "/" + file)) return file;
    }
  }
  return "";
}

TEST_CASE("the example specs of docs/SWEEPS.md expand", "[sweep][docs]") {
  int specs = 0;
  for (const auto& entry : fs::directory_iterator(test::source_dir() + "/docs/sweeps")) {
    if (entry.path().extension() != ".json") continue;
    ++specs;
    const auto dry = test::run_command(test::haif_binary() + " sweep run " + entry.path().string() + " --out " + test::scratch_path("sweep/docs") +
                                       " --dry-run 2>&1");
    INFO(entry.path().string() << "\n" << dry.output);
    // The specs that compare checkpoints need weights that scripts write under out/
    // (tools/untrained_weights.sh, tools/checkpoint_weights.sh); the spec's files are checked
    // before its agents, so a clone without them is told which file is missing.
    if (const std::string missing = first_missing_generated_file(entry.path().string()); !missing.empty()) {
      CHECK_THAT(dry.output, Catch::Contains("no such file: " + missing));
      continue;
    }
#ifndef HAIF_HAS_AGENT
    if (read_file(entry.path().string()).find("\"haif\"") != std::string::npos) {
      CHECK_THAT(dry.output, Catch::Contains("unknown agent 'haif'"));
      continue;
    }
#endif
    if (read_file(entry.path().string()).find("\"train\"") != std::string::npos) {
#ifdef HAIF_HAS_RL
      CHECK(dry.exit_code == 0);
      CHECK_THAT(dry.output, Catch::Contains(" runs (columns: method, seed)"));
#else
      CHECK_THAT(dry.output, Catch::Contains("built without the RL trainer"));
#endif
      continue;
    }
    CHECK(dry.exit_code == 0);
    CHECK_THAT(dry.output, Catch::Contains(" runs (columns: suite, agent, rooms, room_size"));
  }
  CHECK(specs >= 4);
}
