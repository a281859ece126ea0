#pragma once
// The evaluation harness: every (agent, maze, seed) episode of a suite, on N threads, appended
// to DIR/episodes.jsonl as it finishes (resumable), then DIR/summary.json and DIR/summary.csv.
// Results do not depend on the thread count: each episode depends only on its key, and the
// summary reads the episodes sorted by key.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/agent/factory.hpp"
#include "haif/eval/suite.hpp"

namespace haif::eval {

struct EvalOptions {
  Suite suite = Suite::Exploration;
  std::vector<std::string> agents;
  std::vector<MazeSource> mazes;
  std::vector<std::uint64_t> seeds;
  int jobs = 1;
  std::string out_dir;
  int record_steps = 1;   // write DIR/steps/<agent>/<suite>/<config>/<seed>.jsonl for this many first seeds
  int curve_stride = 10;  // steps between coverage-curve samples
  int max_episodes = -1;  // stop after this many new episodes (-1: all); a later run resumes
  bool progress = true;
  nlohmann::json agent_options = nlohmann::json::object();  // handed to every agent without its own below
  // Options of one agent by name (the haif agent's checkpoints and config). An agent's options
  // make it a variant: its episode keys carry their hash (options_variant), so two configurations
  // in one folder never skip each other.
  std::map<std::string, nlohmann::json> options_by_agent;
  // Every episode's views and odometry are perturbed so (EpisodeSpec::perturb).
  perturb::PerturbSpec perturb;
  // LibTorch intra-op threads while the run lasts (the haif agent); 1 per job keeps N jobs on N
  // cores. Applied through this hook so that the harness itself stays free of LibTorch.
  std::function<void(int)> set_model_threads;
};

struct EvalRun {
  int total = 0;    // episodes the options describe
  int skipped = 0;  // already in episodes.jsonl
  int ran = 0;
  bool complete = false;  // every episode is recorded, and the summary was written
  bool dropped_partial_line = false;
  int dropped_duplicates = 0;  // repeated records removed from episodes.jsonl
  double wall_seconds = 0.0;
};

// Holds DIR's OutputLock while it runs (Error when another process writes DIR). Throws UsageError
// for an unknown agent or empty lists; Error when an episode cannot be built (a maze error), after
// the finished episodes are safely recorded; Stopped on SIGTERM/SIGINT (install_stop_handlers),
// with the finished episodes recorded and the summary not written.
EvalRun run_evaluation(const EvalOptions& options, const agent::AgentFactory& factory);

}  // namespace haif::eval
