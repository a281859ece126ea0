// The Slurm executor's pure parts: chunking runs into array tasks, the sbatch script, and the
// per-task plan a task reads back (the real cluster is exercised by real_slurm_test.sh).
#include <catch2/catch.hpp>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/sweep/slurm.hpp"
#include "test_support.hpp"

using namespace haif;

TEST_CASE("runs are chunked into array tasks in order", "[sweep][slurm]") {
  const std::vector<std::string> ids = {"a", "b", "c", "d", "e"};
  const auto chunks = sweep::chunk_runs(ids, 2);
  REQUIRE(chunks.size() == 3u);
  CHECK(chunks[0] == std::vector<std::string>{"a", "b"});
  CHECK(chunks[2] == std::vector<std::string>{"e"});
  CHECK(sweep::chunk_runs(ids, 1).size() == 5u);
  CHECK(sweep::chunk_runs({}, 3).empty());
  CHECK_THROWS_AS(sweep::chunk_runs(ids, 0), UsageError);
}

TEST_CASE("the sbatch script passes every option through and runs the same binary", "[sweep][slurm]") {
  sweep::SlurmOptions o;
  o.partition = "short";
  o.time = "00:30:00";
  o.mem = "2G";
  o.cpus_per_task = 4;
  o.extra = {"--qos=debug"};
  o.haif_binary = "/opt/haif/build/haif";
  o.working_dir = "/home/me/haif";
  const std::string script = sweep::sbatch_script("/shared/sweep", "/shared/sweep/slurm/submit-1", 3, o);
  for (const char* line : {"#SBATCH --array=0-2\n", "#SBATCH --cpus-per-task=4\n", "#SBATCH --partition=short\n", "#SBATCH --time=00:30:00\n",
                           "#SBATCH --mem=2G\n", "#SBATCH --qos=debug\n", "#SBATCH --output=/shared/sweep/slurm/submit-1/task-%a.log\n",
                           "cd '/home/me/haif'\n"}) {
    CHECK_THAT(script, Catch::Contains(line));
  }
  CHECK_THAT(script, Catch::Contains("exec '/opt/haif/build/haif' sweep task '/shared/sweep' --plan '/shared/sweep/slurm/submit-1/plan.json' "
                                     "--index \"$SLURM_ARRAY_TASK_ID\""));
  CHECK(script.rfind("#!/bin/bash\n", 0) == 0);
}

TEST_CASE("a dry run writes nothing; bad sbatch options are refused", "[sweep][slurm]") {
  const std::string dir = test::scratch_dir("slurm_dry");
  sweep::SlurmOptions o;
  o.haif_binary = "/bin/true";
  o.working_dir = dir;
  const auto submission = sweep::submit_array(dir, {"r1", "r2", "r3"}, o, true);
  CHECK(submission.tasks == 3);
  CHECK(submission.job_id.empty());
  CHECK_FALSE(std::filesystem::exists(dir + "/slurm"));
  o.extra = {"qos=debug"};
  CHECK_THROWS_WITH(sweep::submit_array(dir, {"r1"}, o, true), Catch::Contains("not an sbatch option"));
  o.extra = {};
  o.time = "1:00\nrm -rf /";
  CHECK_THROWS_WITH(sweep::submit_array(dir, {"r1"}, o, true), Catch::Contains("--time: must be one line"));
}

TEST_CASE("a task reads its chunk of the plan, and a bad index is one line", "[sweep][slurm]") {
  const std::string dir = test::scratch_dir("slurm_plan");
  write_file_atomic(dir + "/plan.json", R"({"tasks": [["a", "b"], ["c"]]})");
  CHECK(sweep::task_runs(dir + "/plan.json", 0) == std::vector<std::string>{"a", "b"});
  CHECK(sweep::task_runs(dir + "/plan.json", 1) == std::vector<std::string>{"c"});
  CHECK_THROWS_WITH(sweep::task_runs(dir + "/plan.json", 2), Catch::Contains("the plan has tasks 0..1"));
  write_file_atomic(dir + "/bad.json", R"({"nope": 1})");
  CHECK_THROWS_AS(sweep::task_runs(dir + "/bad.json", 0), FormatError);
}
