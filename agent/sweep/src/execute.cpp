#include "haif/sweep/execute.hpp"

#include <cstdio>
#include <filesystem>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/stop.hpp"
#include "haif/env/maze_config.hpp"
#include "haif/eval/harness.hpp"
#include "haif/perturb/perturb_spec.hpp"
#include "haif/sweep/store.hpp"

namespace haif::sweep {
namespace {

eval::EvalOptions eval_options(const std::string& dir, const Run& run, const ExecuteOptions& options) {
  const nlohmann::json& e = run.execution;
  eval::EvalOptions o;
  o.suite = eval::parse_suite(e.at("suite").get<std::string>());
  const std::string agent = e.at("agent").get<std::string>();
  o.agents = {agent};
  o.seeds = eval::parse_seed_range(e.at("seeds").get<std::string>());
  o.jobs = options.jobs;
  o.out_dir = run_dir(dir, run.id);
  o.record_steps = e.at("record_steps").get<int>();
  o.progress = options.progress;
  o.options_by_agent[agent] = e.at("options");
  if (e.contains("perturb")) o.perturb = perturb::parse_perturb_spec(e.at("perturb").get<std::string>(), "run " + run.id + ": perturb");
  o.set_model_threads = options.set_model_threads;
  eval::MazeSource source;
  const nlohmann::json& maze = e.at("maze");
  if (maze.contains("map")) {
    source.map_path = maze.at("map").get<std::string>();
    source.label = std::filesystem::path(source.map_path).stem().string();
  } else {
    env::parse_room_layout(maze.at("rooms").get<std::string>(), source.config.rooms_rows, source.config.rooms_cols);
    source.config.room_tiles = maze.at("room_size").get<int>();
    source.config.validate();
    source.label = source.config.label();
  }
  o.mazes = {source};
  return o;
}

// The run's summary.json, in the evaluation's shape (one configuration under one name), so that
// the sweep's state, table and report read a training run as they read an evaluation.
void train_run(const std::string& dir, const Run& run, const ExecuteOptions& options) {
  if (!options.train) throw Error("this haif was built without the RL trainer (LibTorch), so it cannot run a training sweep");
  const std::string folder = run_dir(dir, run.id);
  const nlohmann::json metrics = options.train(run.execution, folder, options.progress);
  const std::string name = run.execution.at("trainer").get<std::string>() + ":" + run.execution.at("method").get<std::string>();
  const nlohmann::json summary = {{name, {{"validation", metrics}}}};
  write_file_atomic(folder + "/summary.json", summary.dump(2) + "\n");
}

std::string describe(const Run& run) {
  std::string text;
  for (const auto& [column, value] : run.labels) {
    if (!value.empty()) text += (text.empty() ? "" : " ") + column + "=" + value;
  }
  return text;
}

}  // namespace

BatchResult execute_runs(const std::string& dir, const std::vector<Run>& runs, const ExecuteOptions& options) {
  if (options.factory == nullptr) throw Error("execute_runs: no agent factory");
  BatchResult result;
  std::size_t index = 0;
  for (const auto& run : runs) {
    ++index;
    throw_if_stop_requested(std::to_string(result.already_done + result.ran) + " of " + std::to_string(runs.size()) +
                            " runs done; rerun the same command to resume");
    if (local_state(dir, run.id) == RunState::Done) {
      ++result.already_done;
      continue;
    }
    RunLock lock(dir, run.id);
    if (!lock.acquired()) {
      ++result.busy;
      continue;
    }
    // Checked again under the lock: another process may have finished it meanwhile.
    if (local_state(dir, run.id) == RunState::Done) {
      ++result.already_done;
      continue;
    }
    const std::string failed = run_dir(dir, run.id) + "/failed.txt";
    std::filesystem::remove(failed);
    if (options.progress) std::fprintf(stderr, "[%zu/%zu] run %s  %s\n", index, runs.size(), run.id.c_str(), describe(run).c_str());
    try {
      if (is_training_run(run)) {
        train_run(dir, run, options);
      } else {
        const eval::EvalRun eval_run = eval::run_evaluation(eval_options(dir, run, options), *options.factory);
        if (!eval_run.complete) throw Error("the evaluation stopped before its last episode");
      }
      ++result.ran;
    } catch (const Stopped& e) {
      // Not a failure: the run keeps its recorded episodes and resumes from them.
      throw Stopped(e.signal_number(), "run " + run.id + ": " + e.what());
    } catch (const std::exception& e) {
      try {
        write_file_atomic(failed, std::string(e.what()) + "\n");
      } catch (const Error&) {
        // A full disk fails this write too; the failure is still reported below, by its own cause.
      }
      result.failures.push_back(run.id + ": " + e.what());
    }
  }
  return result;
}

}  // namespace haif::sweep
