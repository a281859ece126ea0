#pragma once
// The Slurm executor: the pending runs of a sweep as one job array (`sbatch --array`), one task
// per chunk of runs. Each task runs `haif sweep task` with the same binary on the shared
// filesystem and writes only the folders of its own runs. Submissions are recorded in
// DIR/slurm/jobs.jsonl, so that status can ask `squeue` about them (accounting, hence `sacct`,
// is often off on small clusters; the files are the ground truth).
#include <map>
#include <string>
#include <vector>

#include "haif/sweep/spec.hpp"

namespace haif::sweep {

struct SlurmOptions {
  std::string partition;
  std::string time;  // --time, e.g. "01:00:00"
  std::string mem;   // --mem, e.g. "4G"
  int cpus_per_task = 1;
  int runs_per_task = 1;
  std::vector<std::string> extra;  // further sbatch options, e.g. "--qos=short"
  std::string haif_binary;         // absolute path of the binary the tasks run
  std::string working_dir;         // the tasks' working directory (absolute)
};

struct Submission {
  std::string folder;  // DIR/slurm/submit-N
  std::string script;  // the sbatch script's text
  int tasks = 0;
  std::string job_id;  // empty for a dry run
};

// Chunks of run ids, in order, `runs_per_task` per chunk.
std::vector<std::vector<std::string>> chunk_runs(const std::vector<std::string>& ids, int runs_per_task);

std::string sbatch_script(const std::string& dir, const std::string& submit_folder, int tasks, const SlurmOptions& options);

// Writes the submission's plan and script and runs sbatch (nothing is written for a dry run).
// Throws UsageError for bad options, Error with sbatch's message when it refuses.
Submission submit_array(const std::string& dir, const std::vector<std::string>& pending_ids, const SlurmOptions& options, bool dry_run);

// Run id -> squeue state ("PENDING", "RUNNING", ...) of every task of this folder's submissions
// that squeue still lists. `available` is false when squeue could not be asked.
struct QueueView {
  bool available = false;
  std::map<std::string, std::string> runs;
};
QueueView queued_runs(const std::string& dir);
// True when the folder has recorded a Slurm submission.
bool has_submissions(const std::string& dir);

// The run ids of task `index` of a submission (its plan.json).
std::vector<std::string> task_runs(const std::string& plan_path, int index);

}  // namespace haif::sweep
