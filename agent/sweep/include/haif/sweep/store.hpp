#pragma once
// The folder of a sweep, which is all of its state (so a sweep resumes from any machine that
// sees the folder, and Slurm tasks need nothing else):
//   DIR/sweep.json           the spec as given, its table columns and the run ids in table order
//   DIR/runs/ID/run.json     one run (labels, identity, execution)
//   DIR/runs/ID/...          its `haif eval` results: episodes.jsonl, summary.json, timing.json
//   DIR/runs/ID/failed.txt   the one-line error of its last failed attempt
//   DIR/runs/ID/lock         held (flock) by the process running it
//   DIR/slurm/               submissions (slurm.hpp)
//   DIR/sweep.csv            the table (collect.hpp)
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/sweep/spec.hpp"

namespace haif::sweep {

struct SweepPlan {
  nlohmann::json spec;               // as given
  std::vector<std::string> columns;  // label columns of the table
  std::vector<Run> runs;             // in table order
};

enum class RunState { Pending, Running, Done, Failed };
const char* state_name(RunState state);  // "pending", "running", "done", "failed"

std::string run_dir(const std::string& dir, const std::string& id);

// Writes sweep.json and every run.json (atomically). A spec edited since the last plan replaces
// the table's list of runs; folders of runs it no longer names stay on disk, unused.
void write_plan(const std::string& dir, const SweepPlan& plan);
// Throws FormatError naming the folder when it holds no sweep.
SweepPlan read_plan(const std::string& dir);
// True for the plan of a training sweep (a spec's runs are all of one kind).
bool is_training_plan(const SweepPlan& plan);

// What the folder says of a run: done (summary written), running (its lock is held), failed
// (failed.txt), else pending. A run whose process was killed is pending: it resumes.
RunState local_state(const std::string& dir, const std::string& id);
std::string failure_message(const std::string& dir, const std::string& id);  // "" when none

// Held while a process runs a run, so that two processes (a local sweep and a Slurm task, or two
// tasks) never write one results file; released when the process ends, however it ends.
class RunLock {
 public:
  // `acquired()` is false when another process holds it.
  RunLock(const std::string& dir, const std::string& id);
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  bool acquired() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

}  // namespace haif::sweep
