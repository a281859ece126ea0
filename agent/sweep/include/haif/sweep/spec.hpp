#pragma once
// A sweep spec (docs/SWEEPS.md) and its expansion into runs. A run is one agent configuration on
// one suite and maze configuration over the spec's seeds: one `haif eval` results folder. Its id
// is a hash of what determines its episodes (suite, agent, maze, seeds, the agent's resolved
// options with checkpoints and maps by content hash), never of the names the spec gives, so
// editing a spec keeps the ids, and the results, of the runs it does not change.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace haif::sweep {

struct CheckpointPair {
  std::string ego;
  std::string allo;
};

// A training sweep: every method trained once per seed (docs/SWEEPS.md, "Training sweeps").
// Methods and config files mean what the tools layer's trainer says; the sweep only crosses them.
struct TrainSpec {
  std::string trainer = "rl";  // `haif train rl`: the RL baselines
  std::vector<std::string> methods;
  std::vector<std::uint64_t> seeds = {1};
  std::map<std::string, std::string> configs;  // method (or a stage, e.g. "cbet-explore") -> config file; else the trainer's default
  std::int64_t updates = 0;                    // 0: each config's own
};

struct SweepSpec {
  // Set for a training sweep, which takes no other key; the evaluation axes below are then unused.
  std::optional<TrainSpec> train;
  std::vector<std::string> suites = {"exploration"};
  std::vector<std::string> agents;  // required
  std::vector<std::string> rooms = {"3x3"};
  std::vector<int> room_sizes = {4};
  std::string seeds;  // required, "FIRST:END" (END excluded) or one seed
  std::string map;    // aliasing suite: map file ("" = the default aliased map)
  // Perturbations of what the agents get (docs/ROBUSTNESS.md), one axis: spec texts such as
  // "none", "moderate" or "noise=16,drop=0.1". Empty: no axis, every run clean.
  std::vector<std::string> perturb;
  // Axes that apply only to agents that run the learned models (the haif agent).
  std::map<std::string, CheckpointPair> checkpoints;  // name -> files
  std::string agent_config;                            // JSON file
  // Named sets of option overrides, crossed with the grid. A key "AGENT:KEY" applies to that
  // agent only; a plain key to every agent of the spec.
  std::map<std::string, nlohmann::json> variants;
  std::map<std::string, std::vector<nlohmann::json>> grid;  // key -> values (cartesian product)
  int record_steps = 0;  // steps files for the first N seeds of each run

  // Reads strictly: ConfigError names an unknown key, an empty list or a bad value.
  static SweepSpec from_json(const nlohmann::json& object, const std::string& where);
};

SweepSpec load_spec(const std::string& path);  // FormatError / ConfigError naming the file

// How the tools layer turns an agent and its settings into harness options: the sweep library
// knows nothing of any one agent.
struct AgentSettings {
  const CheckpointPair* checkpoints = nullptr;  // null: the agent's defaults
  std::string agent_config;                     // "" for none
  nlohmann::json overrides = nlohmann::json::object();
};
struct ResolvedAgent {
  nlohmann::json options;   // handed to the agent (absolute paths, so Slurm tasks find the files)
  nlohmann::json identity;  // what of them the run id hashes (files by content)
};
struct AgentResolver {
  // True for agents that take checkpoints and an agent config.
  std::function<bool(const std::string& agent)> uses_models;
  // Throws UsageError / ConfigError / FormatError (one line) for settings the agent rejects.
  std::function<ResolvedAgent(const std::string& agent, const AgentSettings& settings)> resolve;
  // Throws UsageError for an agent the binary does not have.
  std::function<void(const std::string& agent)> check_name;
  // A training sweep's point: what trains (options, absolute paths) and what of it decides the
  // weights (identity). Empty in a binary without the trainer; throws one line for a bad point.
  std::function<ResolvedAgent(const TrainSpec& train, const std::string& method, std::uint64_t seed)> resolve_training;
};

struct Run {
  std::string id;            // 12 hex digits
  nlohmann::json identity;   // hashed into the id
  nlohmann::json execution;  // suite, agent, maze, seeds, options, record_steps
  // Column -> value, in column order; "" where the column does not apply to this run's agent.
  std::vector<std::pair<std::string, std::string>> labels;
};

// Every run of the spec in a stable order (suites, agents, mazes, checkpoints, variants, grid).
// Points that resolve to the same run (a key scoped to another agent) appear once. Throws one
// line for anything bad, before a single episode runs.
std::vector<Run> expand(const SweepSpec& spec, const AgentResolver& resolver);

// True for a run of a training sweep: its execution trains (and validates) instead of evaluating.
bool is_training_run(const Run& run);

// The label columns of a spec's table, in order.
std::vector<std::string> label_columns(const SweepSpec& spec);

nlohmann::json run_to_json(const Run& run);
Run run_from_json(const nlohmann::json& object, const std::string& where);

}  // namespace haif::sweep
