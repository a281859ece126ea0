#include "haif/eval/harness.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <set>
#include <thread>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/output_lock.hpp"
#include "haif/core/stop.hpp"
#include "haif/core/progress.hpp"
#include "haif/eval/episode.hpp"
#include "haif/eval/results_file.hpp"
#include "haif/eval/summary.hpp"

namespace haif::eval {
namespace {

struct Job {
  std::string agent;
  std::size_t maze = 0;
  std::uint64_t seed = 0;
  bool record_steps = false;
  std::string key;
  std::string label;  // agent, or agent@variant
};

std::string steps_path(const std::string& dir, const Job& job, Suite suite, const std::string& label) {
 return dir + "/steps/" + job.label + "/" + suite_name(suite) + "/" + label + "/" + std::to_string(job.seed) + ".jsonl";
}

const nlohmann::json& options_for(const EvalOptions& options, const std::string& agent) {
  const auto it = options.options_by_agent.find(agent);
  return it == options.options_by_agent.end() ? options.agent_options : it->second;
}

void check_options(const EvalOptions& options, const agent::AgentFactory& factory) {
  if (options.agents.empty()) throw UsageError("--agents: no agent named");
  if (options.mazes.empty()) throw UsageError("no maze configuration to run");
  if (options.seeds.empty()) throw UsageError("--seeds: no seed");
  if (options.jobs < 1) throw UsageError("--jobs must be at least 1");
  if (options.curve_stride < 1) throw UsageError("--curve-stride must be at least 1");
  std::set<std::string> unique;
  for (const auto& a : options.agents) {
    factory.description(a);  // throws UsageError listing the known agents
    if (!unique.insert(a).second) throw UsageError("--agents: '" + a + "' is named twice");
  }
}

// Every episode the options describe that `results` does not hold yet; `wanted` gets every key.
std::vector<Job> plan_jobs(const EvalOptions& options, const ResultsFile& results, EvalRun& run, std::set<std::string>& wanted) {
  std::vector<Job> jobs;
  for (const auto& agent : options.agents) {
    for (std::size_t m = 0; m < options.mazes.size(); ++m) {
      for (std::size_t s = 0; s < options.seeds.size(); ++s) {
        const std::string variant = options_variant(options_for(options, agent));
        Job job{agent, m, options.seeds[s], static_cast<int>(s) < options.record_steps,
                episode_key(agent, options.suite, config_label(options.mazes[m], options.perturb), options.seeds[s], variant),
                agent + (variant.empty() ? "" : "@" + variant)};
        ++run.total;
        wanted.insert(job.key);
        if (results.contains(job.key)) {
          ++run.skipped;
        } else {
          jobs.push_back(std::move(job));
        }
      }
    }
  }
  if (options.max_episodes >= 0 && jobs.size() > static_cast<std::size_t>(options.max_episodes)) {
    jobs.resize(static_cast<std::size_t>(options.max_episodes));
  }
  return jobs;
}

void run_job(const EvalOptions& options, const agent::AgentFactory& factory, const Job& job, ResultsFile& results) {
  EpisodeSpec spec;
  spec.agent = job.agent;
  spec.suite = options.suite;
  spec.maze = options.mazes[job.maze];
  spec.seed = job.seed;
  spec.curve_stride = options.curve_stride;
  spec.record_steps = job.record_steps;
  spec.agent_options = options_for(options, job.agent);
  spec.variant = options_variant(spec.agent_options);
  spec.perturb = options.perturb;
  const EpisodeOutcome outcome = run_episode(spec, factory);
  if (job.record_steps) {
    // The steps file lands before the episode line, so a recorded episode always has it.
    const std::string path = steps_path(options.out_dir, job, options.suite, config_label(spec.maze, spec.perturb));
    ensure_directory(path.substr(0, path.rfind('/')));
    std::string text;
    for (const auto& s : outcome.steps) text += s.dump() + "\n";
    write_file_atomic(path, text);
  }
  results.append(outcome.result);
}

// Runs the jobs on options.jobs threads; the first error stops the others and is rethrown once
// every thread has finished its episode. A stop request ends each thread at its next step, its
// episode unrecorded. Returns how many episodes were recorded.
std::size_t run_jobs(const EvalOptions& options, const agent::AgentFactory& factory, const std::vector<Job>& jobs, ResultsFile& results) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr first_error;
  std::mutex error_mutex;
  ProgressBar progress(std::string("eval ") + suite_name(options.suite), jobs.size(), options.progress);
  auto worker = [&] {
    for (;;) {
      if (failed.load() || stop_requested()) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= jobs.size()) return;
      try {
        run_job(options, factory, jobs[i], results);
        progress.advance();
      } catch (const Stopped&) {
        return;
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!first_error) first_error = std::current_exception();
        failed.store(true);
      }
    }
  };
  if (options.set_model_threads) options.set_model_threads(1);
  std::vector<std::thread> threads;
  const int n = std::min<int>(options.jobs, static_cast<int>(std::max<std::size_t>(jobs.size(), 1)));
  for (int t = 0; t < n; ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  progress.finish();
  if (first_error) std::rethrow_exception(first_error);
  return static_cast<std::size_t>(progress.done());
}

}  // namespace

EvalRun run_evaluation(const EvalOptions& options, const agent::AgentFactory& factory) {
  check_options(options, factory);
  const auto start = std::chrono::steady_clock::now();
  const OutputLock lock(options.out_dir);
  remove_stale_temporaries(options.out_dir, true);
  ResultsFile results(options.out_dir + "/episodes.jsonl");

  EvalRun run;
  run.dropped_partial_line = results.dropped_partial_line();
  run.dropped_duplicates = results.dropped_duplicates();
  std::set<std::string> wanted;
  const std::vector<Job> jobs = plan_jobs(options, results, run, wanted);
  const std::size_t recorded = run_jobs(options, factory, jobs, results);
  if (stop_requested() && recorded < jobs.size()) {
    throw Stopped(stop_signal(), std::to_string(run.skipped + static_cast<int>(recorded)) + " of " + std::to_string(run.total) +
                                     " episodes recorded in " + results.path() + "; rerun the same command to resume");
  }
  run.ran = static_cast<int>(jobs.size());

  std::vector<nlohmann::json> episodes;
  for (auto& e : read_episodes(results.path())) {
    if (wanted.count(e["key"].get<std::string>())) episodes.push_back(std::move(e));
  }
  run.complete = static_cast<int>(episodes.size()) == run.total;
  if (run.complete) {
    write_summary(options.out_dir, summarise(episodes, options.suite));
    write_file_atomic(options.out_dir + "/timing.json", timing_summary(episodes).dump(2) + "\n");
  }
  run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace haif::eval
