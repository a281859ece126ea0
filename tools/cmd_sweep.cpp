// `haif sweep run SPEC --out DIR`: an ablation sweep (agent/sweep/): the spec's runs through the
// evaluation harness, here (--executor local) or as one Slurm job array (--executor slurm), and
// `haif sweep task`, what each array task runs. Resumable: a finished run never runs again.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "agent_options.hpp"
#include "command_registry.hpp"
#include "haif/core/config.hpp"
#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/output_lock.hpp"
#include "haif/core/stop.hpp"
#include "haif/sweep/collect.hpp"
#include "haif/sweep/execute.hpp"
#include "haif/sweep/slurm.hpp"
#include "haif/sweep/store.hpp"
#include "learning_module.hpp"
#include "sweep_training.hpp"

namespace haif::tools {
namespace cmd_sweep {

struct SweepRunFlags {
  std::string spec;
  std::string out;
  std::string executor = "local";
  int jobs = 0;
  bool dry_run = false;
  bool quiet = false;
  bool wait = false;
  double poll_seconds = 5.0;
  sweep::SlurmOptions slurm;
};

std::string absolute(const std::string& path) { return std::filesystem::absolute(path).lexically_normal().string(); }

std::string this_binary() {
  std::error_code error;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw Error("cannot find the haif binary's own path (/proc/self/exe)");
  return path.string();
}

std::string labels_text(const sweep::Run& run) {
  std::string text;
  for (const auto& [column, value] : run.labels) {
    if (!value.empty()) text += (text.empty() ? "" : " ") + column + "=" + value;
  }
  return text;
}

// A run's state as status reports it: the folder's, refined by squeue for submitted runs.
struct RunStatus {
  std::string state;   // done, running, failed, pending
  std::string detail;  // "queued in Slurm", the failure message, ...
};

RunStatus status_of(const std::string& dir, const sweep::Run& run, const sweep::QueueView& queue) {
  const sweep::RunState local = sweep::local_state(dir, run.id);
  if (local == sweep::RunState::Done) return {"done", ""};
  const auto queued = queue.runs.find(run.id);
  if (queued != queue.runs.end()) {
    if (queued->second == "RUNNING" || queued->second == "COMPLETING") return {"running", "Slurm " + queued->second};
    return {"pending", "Slurm " + queued->second};
  }
  if (local == sweep::RunState::Running) return {"running", "here or on another node"};
  if (local == sweep::RunState::Failed) return {"failed", sweep::failure_message(dir, run.id)};
  return {"pending", ""};
}

// What a Slurm submission takes: failed runs, and pending ones that no queued task holds.
bool needs_submission(const RunStatus& s) { return s.state == "failed" || (s.state == "pending" && s.detail.empty()); }

sweep::QueueView ask_queue(const std::string& dir) {
  if (!sweep::has_submissions(dir)) return {true, {}};
  sweep::QueueView queue = sweep::queued_runs(dir);
  if (!queue.available) std::fprintf(stderr, "warning: squeue could not be asked; Slurm tasks are reported from the files only\n");
  return queue;
}

struct Counts {
  int done = 0, running = 0, failed = 0, pending = 0;
};

Counts print_status(const std::string& dir, const std::vector<sweep::Run>& runs, bool per_run) {
  const sweep::QueueView queue = ask_queue(dir);
  Counts c;
  for (const auto& run : runs) {
    const RunStatus s = status_of(dir, run, queue);
    if (s.state == "done") ++c.done;
    if (s.state == "running") ++c.running;
    if (s.state == "failed") ++c.failed;
    if (s.state == "pending") ++c.pending;
    if (per_run) std::printf("%s  %-8s %s%s\n", run.id.c_str(), s.state.c_str(), labels_text(run).c_str(), s.detail.empty() ? "" : ("  (" + s.detail + ")").c_str());
  }
  std::printf("%zu runs: %d done, %d running, %d failed, %d pending\n", runs.size(), c.done, c.running, c.failed, c.pending);
  return c;
}

sweep::ExecuteOptions execute_options(const agent::AgentFactory& factory, int jobs, bool quiet) {
  sweep::ExecuteOptions options;
  options.jobs = jobs > 0 ? jobs : default_thread_count();
  options.factory = &factory;
  options.set_model_threads = set_model_threads;
  options.progress = !quiet;
  // Loaded when a training run comes, not before: a sweep of the baselines never starts LibTorch.
  options.train = [](const nlohmann::json& execution, const std::string& folder, bool progress) {
    if (!load_learning_module() || !sweep_trainer().run) throw Error("this haif was built without the RL trainer (LibTorch), so it cannot run a training sweep");
    return sweep_trainer().run(execution, folder, progress);
  };
  return options;
}

void report_batch(const sweep::BatchResult& result, std::size_t total) {
  std::printf("runs: %zu in total, %d already done, %d run now", total, result.already_done, result.ran);
  if (result.busy > 0) std::printf(", %d held by another process", result.busy);
  std::printf(", %zu failed\n", result.failures.size());
  for (const auto& failure : result.failures) std::printf("failed: %s\n", failure.c_str());
  if (!result.failures.empty()) throw Error(std::to_string(result.failures.size()) + " run(s) failed; rerun the same command to retry them");
}

void wait_for_queue(const std::string& dir, const std::vector<sweep::Run>& runs, double poll_seconds, bool quiet) {
  for (;;) {
    const sweep::QueueView queue = sweep::queued_runs(dir);
    if (!queue.available) throw Error("squeue could not be asked while waiting; `haif sweep status " + dir + "` shows what finished");
    if (queue.runs.empty()) return;
    int done = 0;
    for (const auto& run : runs) done += sweep::local_state(dir, run.id) == sweep::RunState::Done ? 1 : 0;
    if (!quiet) std::fprintf(stderr, "\rwaiting for Slurm: %d of %zu runs done, %zu queued or running   ", done, runs.size(), queue.runs.size());
    throw_if_stop_requested("no longer waiting; the submitted tasks keep running, `haif sweep status " + dir + "` follows them");
    std::this_thread::sleep_for(std::chrono::duration<double>(poll_seconds));
  }
}

void run_sweep(SweepRunFlags f) {
  if (f.out.empty()) throw UsageError("--out DIR is required");
  if (f.executor != "local" && f.executor != "slurm") throw UsageError("--executor: '" + f.executor + "' is not local or slurm");
  if (f.wait && f.executor != "slurm") throw UsageError("--wait is for --executor slurm (the local executor always waits)");
  const std::string dir = absolute(f.out);
  const sweep::SweepSpec spec = sweep::load_spec(f.spec);
  const agent::AgentFactory factory = make_agent_factory(spec.agents);
  sweep::SweepPlan plan;
  plan.spec = load_json_file(f.spec);
  plan.columns = sweep::label_columns(spec);
  plan.runs = sweep::expand(spec, make_sweep_resolver(factory));

  if (f.dry_run) {
    std::printf("%zu runs (columns: ", plan.runs.size());
    for (std::size_t i = 0; i < plan.columns.size(); ++i) std::printf("%s%s", i ? ", " : "", plan.columns[i].c_str());
    std::printf(")\n");
    std::vector<std::string> pending;
    const sweep::QueueView queue = std::filesystem::exists(dir + "/sweep.json") ? ask_queue(dir) : sweep::QueueView{true, {}};
    for (const auto& run : plan.runs) {
      const RunStatus s = status_of(dir, run, queue);
      std::printf("%s  %-8s %s\n", run.id.c_str(), s.state.c_str(), labels_text(run).c_str());
      if (needs_submission(s)) pending.push_back(run.id);
    }
    if (f.executor == "slurm") {
      f.slurm.haif_binary = this_binary();
      f.slurm.working_dir = absolute(".");
      const sweep::Submission submission = sweep::submit_array(dir, pending, f.slurm, true);
      if (submission.tasks == 0) {
        std::printf("nothing to submit\n");
      } else {
        std::printf("\n# %s/array.sbatch (%d tasks)\n%s", submission.folder.c_str(), submission.tasks, submission.script.c_str());
      }
    }
    return;
  }

  // One `sweep run` per folder; Slurm tasks (`haif sweep task`) share it, each run under its own lock.
  const OutputLock lock(dir);
  remove_stale_temporaries(dir, false);
  install_stop_handlers();
  sweep::write_plan(dir, plan);
  if (f.executor == "local") {
    const sweep::BatchResult result = sweep::execute_runs(dir, plan.runs, execute_options(factory, f.jobs, f.quiet));
    const sweep::CollectResult collected = sweep::collect(dir);
    std::printf("table:    %s/sweep.csv (%d of %d runs)\n", dir.c_str(), collected.done, collected.runs);
    report_batch(result, plan.runs.size());
    return;
  }

  f.slurm.haif_binary = this_binary();
  f.slurm.working_dir = absolute(".");
  const sweep::QueueView queue = ask_queue(dir);
  if (!queue.available) throw Error("squeue could not be asked, so runs already queued cannot be told apart; nothing submitted");
  std::vector<std::string> pending;
  for (const auto& run : plan.runs) {
    if (needs_submission(status_of(dir, run, queue))) pending.push_back(run.id);
  }
  const sweep::Submission submission = sweep::submit_array(dir, pending, f.slurm, false);
  if (submission.tasks == 0) {
    std::printf("nothing to submit: every run is done, queued or running\n");
  } else {
    std::printf("submitted job %s: %d array tasks for %zu runs (%s/array.sbatch)\n", submission.job_id.c_str(), submission.tasks, pending.size(),
                submission.folder.c_str());
  }
  if (!f.wait) {
    std::printf("follow it with: haif sweep status %s\n", f.out.c_str());
    return;
  }
  wait_for_queue(dir, plan.runs, f.poll_seconds, f.quiet);
  if (!f.quiet) std::fprintf(stderr, "\n");
  const sweep::CollectResult collected = sweep::collect(dir);
  std::printf("table:    %s/sweep.csv (%d of %d runs)\n", dir.c_str(), collected.done, collected.runs);
  const Counts c = print_status(dir, plan.runs, false);
  if (c.done != static_cast<int>(plan.runs.size())) {
    throw Error(std::to_string(plan.runs.size() - static_cast<std::size_t>(c.done)) + " run(s) did not finish; `haif sweep status " + f.out +
                "` says why, and the same command resubmits them");
  }
}

void setup_run(CLI::App& app) {
  auto f = std::make_shared<SweepRunFlags>();
  app.add_option("spec", f->spec, "sweep spec (JSON, docs/SWEEPS.md)")->required()->check(CLI::ExistingFile);
  app.add_option("--out,-o", f->out, "sweep folder (created; rerun the same command to resume)")->required();
  app.add_option("--executor", f->executor, "local (this machine) or slurm (one job array)")->capture_default_str();
  app.add_option("--jobs,-j", f->jobs, "local: episodes in parallel within a run (0: every core)")->capture_default_str()->check(CLI::Range(0, 256));
  app.add_flag("--dry-run", f->dry_run, "print the expanded runs (and the sbatch script) and stop");
  app.add_flag("--quiet,-q", f->quiet, "no progress output");
  app.add_option("--partition", f->slurm.partition, "slurm: partition");
  app.add_option("--time", f->slurm.time, "slurm: time limit per task, e.g. 01:00:00");
  app.add_option("--cpus-per-task", f->slurm.cpus_per_task, "slurm: cores per task (its episodes run in parallel)")->capture_default_str()->check(CLI::Range(1, 256));
  app.add_option("--mem", f->slurm.mem, "slurm: memory per task, e.g. 4G");
  app.add_option("--sbatch", f->slurm.extra, "slurm: a further sbatch option, e.g. --sbatch=--qos=short (repeatable)");
  app.add_option("--runs-per-task", f->slurm.runs_per_task, "slurm: runs per array task")->capture_default_str()->check(CLI::Range(1, 100000));
  app.add_flag("--wait", f->wait, "slurm: wait for the array, then collect the table");
  app.add_option("--poll-seconds", f->poll_seconds, "slurm: seconds between squeue polls while waiting")->capture_default_str()->check(CLI::Range(0.1, 3600.0));
  app.callback([f] { run_sweep(*f); });
}

struct TaskFlags {
  std::string dir;
  std::string plan;
  int index = -1;
  int jobs = 1;
  bool quiet = false;
};

void run_task(const TaskFlags& f) {
  install_stop_handlers();
  std::vector<sweep::Run> runs;
  std::vector<std::string> agents;
  for (const auto& id : sweep::task_runs(f.plan, f.index)) {
    const std::string path = sweep::run_dir(f.dir, id) + "/run.json";
    runs.push_back(sweep::run_from_json(load_json_file(path), path));
    if (runs.back().execution.contains("agent")) agents.push_back(runs.back().execution["agent"].get<std::string>());
  }
  const agent::AgentFactory factory = make_agent_factory(agents);
  report_batch(sweep::execute_runs(f.dir, runs, execute_options(factory, f.jobs, f.quiet)), runs.size());
}

void setup_task(CLI::App& app) {
  auto f = std::make_shared<TaskFlags>();
  app.add_option("dir", f->dir, "sweep folder")->required()->check(CLI::ExistingDirectory);
  app.add_option("--plan", f->plan, "a submission's plan.json")->required()->check(CLI::ExistingFile);
  app.add_option("--index", f->index, "array task index (SLURM_ARRAY_TASK_ID)")->required();
  app.add_option("--jobs,-j", f->jobs, "episodes in parallel within a run")->capture_default_str()->check(CLI::Range(1, 256));
  app.add_flag("--quiet,-q", f->quiet, "no progress output");
  app.callback([f] { run_task(*f); });
}

void setup_status(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  app.add_option("dir", *dir, "sweep folder")->required();
  app.callback([dir] { print_status(*dir, sweep::read_plan(*dir).runs, true); });
}

void setup_collect(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  app.add_option("dir", *dir, "sweep folder")->required();
  app.callback([dir] {
    const sweep::CollectResult c = sweep::collect(*dir);
    std::printf("table: %s/sweep.csv (%d of %d runs done), decision times: %s/sweep_timing.csv\n", dir->c_str(), c.done, c.runs, dir->c_str());
  });
}

const bool group = register_group("sweep", "Ablation sweeps over the evaluation harness, here or on Slurm (docs/SWEEPS.md)");
HAIF_REGISTER_COMMAND({{"sweep", "run"}, "Run a sweep spec's runs (resumable): --executor local, or slurm (one job array)", setup_run});
HAIF_REGISTER_COMMAND({{"sweep", "task"}, "One Slurm array task of a sweep (written into the sbatch script)", setup_task});
HAIF_REGISTER_COMMAND({{"sweep", "status"}, "Each run of a sweep: done, running, failed or pending", setup_status});
HAIF_REGISTER_COMMAND({{"sweep", "collect"}, "Write a sweep's table, DIR/sweep.csv, from its finished runs", setup_collect});

}  // namespace cmd_sweep
}  // namespace haif::tools
