// `haif eval`: the evaluation harness (agent/eval/harness.hpp). It is also the parent of later
// evaluation commands ({"eval", "ego"}, {"eval", "place"}), which register themselves beside it.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>


#include "agent_options.hpp"
#include "command_registry.hpp"
#include "maze_sources.hpp"
#include "perturb_options.hpp"
#include "haif/core/error.hpp"
#include "haif/core/hash.hpp"
#include "haif/core/stop.hpp"
#include "haif/env/maze_config.hpp"
#include "haif/eval/harness.hpp"

namespace haif::tools {
namespace cmd_eval {

struct EvalCommandOptions {
  std::string suite = "exploration";
  std::vector<std::string> agents = {"oracle", "frontier", "bounce", "random", "count"};
  std::vector<std::string> rooms = {"3x3", "3x4", "4x4", "4x5"};
  int room_size = 4;
  std::string seeds = "100000:100050";
  int jobs = 1;
  std::string out;
  std::vector<std::string> maps;  // map files instead of generated mazes
  bool rooms_given = false;       // --rooms on the command line (not its default)
  int record_steps = 1;
  int curve_stride = 10;
  int max_episodes = -1;
  bool quiet = false;
  HaifAgentFlags haif;
  std::vector<std::string> rl_weights;  // METHOD=PATH: the policy file of agent rl:METHOD
  bool rl_sample = false;               // the rl:* agents sample their actions instead of the argmax
  PerturbFlag perturb;
};

// --rl-weights count=runs/c/final.pt: the options {"weights": PATH, "sha256": ITS HASH} of agent rl:count, which
// --agents must name; --rl-sample: {"greedy": false} for every rl:* agent named. The factory
// checks the file (and its method) before anything runs.
void add_rl_options(const EvalCommandOptions& o, const agent::AgentFactory& factory, eval::EvalOptions& options) {
  std::map<std::string, nlohmann::json> by_agent;
  for (const std::string& item : o.rl_weights) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) throw UsageError("--rl-weights: expected METHOD=PATH, got '" + item + "'");
    const std::string agent = "rl:" + item.substr(0, eq);
    if (std::find(o.agents.begin(), o.agents.end(), agent) == o.agents.end()) throw UsageError("--rl-weights: --agents does not name " + agent);
    const std::string path = item.substr(eq + 1);
    if (!std::filesystem::is_regular_file(path)) throw UsageError("--rl-weights: no such file: " + path);
    by_agent[agent]["weights"] = path;
    // The file's hash is part of the episode keys: a retrained policy at the same path is another agent.
    by_agent[agent]["sha256"] = sha256_file_hex(path);
  }
  if (o.rl_sample) {
    bool any = false;
    for (const std::string& agent : o.agents) {
      if (agent.rfind("rl:", 0) != 0) continue;
      by_agent[agent]["greedy"] = false;
      any = true;
    }
    if (!any) throw UsageError("--rl-sample: --agents names no rl:* agent");
  }
  for (const auto& [agent, agent_options] : by_agent) {
    factory.check_options(agent, agent_options);
    options.options_by_agent[agent] = agent_options;
  }
}

void run_eval(const EvalCommandOptions& o) {
  if (o.out.empty()) throw UsageError("--out DIR is required");
  eval::EvalOptions options;
  options.suite = eval::parse_suite(o.suite);
  options.agents = o.agents;
  options.seeds = eval::parse_seed_range(o.seeds);
  options.jobs = o.jobs;
  options.out_dir = o.out;
  options.record_steps = o.record_steps;
  options.curve_stride = o.curve_stride;
  options.max_episodes = o.max_episodes;
  options.progress = !o.quiet;
  options.perturb = o.perturb.spec();
  o.haif.check_paths();
  const agent::AgentFactory factory = make_agent_factory(options.agents);
  for (const auto& a : options.agents) factory.description(a);  // unknown names fail before any model loads
  const bool runs_haif = std::find(options.agents.begin(), options.agents.end(), "haif") != options.agents.end();
  if (o.haif.any() && !runs_haif) throw UsageError("--checkpoint-ego/--checkpoint-allo/--agent-config/--set configure the haif agent, which --agents does not name");
  if (runs_haif) options.options_by_agent["haif"] = o.haif.resolve();
  add_rl_options(o, factory, options);
  options.set_model_threads = set_model_threads;
  if (!o.maps.empty() && o.rooms_given) throw UsageError("--map and --rooms: give one or the other");
  std::vector<std::string> maps = o.maps;
  if (options.suite == eval::Suite::Detour && o.rooms_given) throw UsageError("--rooms: the detour suite runs on map files with a block (--map; default: env/maps/tolman_detour*.map)");
  if (maps.empty()) maps = eval::default_maps(options.suite);
  for (const auto& path : maps) options.mazes.push_back(map_source(path));
  if (maps.empty()) {
    for (const auto& layout : o.rooms) options.mazes.push_back(layout_source(layout, o.room_size));
  }
  for (std::size_t i = 0; i < options.mazes.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (options.mazes[i].label == options.mazes[j].label) {
        throw UsageError((maps.empty() ? "--rooms: '" : "--map: '") + options.mazes[i].label + "' is named twice");
      }
    }
  }
  install_stop_handlers();
  const eval::EvalRun run = eval::run_evaluation(options, factory);
  if (run.dropped_partial_line) std::printf("dropped an unfinished last line of %s/episodes.jsonl (its episode ran again)\n", o.out.c_str());
  std::printf("episodes: %d in total, %d already recorded, %d run now (%.1f s)\n", run.total, run.skipped, run.ran, run.wall_seconds);
  if (run.complete) {
    std::printf("summary:  %s/summary.json, %s/summary.csv\n", o.out.c_str(), o.out.c_str());
  } else {
    std::printf("incomplete: %d episodes left; rerun the same command to resume\n", run.total - run.skipped - run.ran);
  }
}

void setup(CLI::App& app) {
  auto o = std::make_shared<EvalCommandOptions>();
  app.add_option("--suite", o->suite, "exploration, goal, goal-with-prior, aliasing, explore-then-goal, repaint, door-closes or detour")->capture_default_str();
  app.add_option("--agents", o->agents, "comma-separated agents: haif, oracle, frontier, bounce, random, count")->delimiter(',')->capture_default_str();
  CLI::Option* rooms = app.add_option("--rooms", o->rooms, "comma-separated room layouts ROWSxCOLS")->delimiter(',')->capture_default_str();
  app.add_option("--room-size", o->room_size, "walkable tiles per room side")->capture_default_str()->check(CLI::Range(3, 12));
  app.add_option("--seeds", o->seeds, "maze seeds FIRST:END (END excluded) or one seed; >= 100000 are held out")->capture_default_str();
  app.add_option("--jobs,-j", o->jobs, "episodes run in parallel threads")->capture_default_str()->check(CLI::Range(1, 256));
  app.add_option("--out,-o", o->out, "results folder (episodes.jsonl, summary.json, summary.csv, steps/)");
  app.add_option("--map", o->maps, "comma-separated map files instead of --rooms (docs/MAP_FORMAT.md; the aliasing suite's default: env/maps/aliased_2x2.map, the detour suite's: env/maps/tolman_detour.map, _a.map, _b.map)")
      ->delimiter(',');
  app.add_option("--steps", o->record_steps, "write steps/<agent>/<suite>/<config>/<seed>.jsonl for the first N seeds")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--curve-stride", o->curve_stride, "steps between coverage-curve samples")->capture_default_str()->check(CLI::Range(1, 1000));
  app.add_option("--max-episodes", o->max_episodes, "stop after this many new episodes (resume later)")->check(CLI::NonNegativeNumber);
  app.add_flag("--quiet,-q", o->quiet, "no progress bar");
  add_haif_agent_flags(app, o->haif);
  app.add_option("--rl-weights", o->rl_weights, "METHOD=PATH: policy file of agent rl:METHOD (default weights/rl/METHOD.pt; repeatable)");
  app.add_flag("--rl-sample", o->rl_sample, "the rl:* agents sample from their policy instead of taking its argmax");
  add_perturb_flag(app, o->perturb);
  // CLI11 runs a parent's callback after its chosen sub-command's: `haif eval ego ...` must not
  // also start the harness.
  app.callback([o, node = &app, rooms] {
    o->rooms_given = rooms->count() > 0;
    if (node->get_subcommands().empty()) run_eval(*o);
  });
}

HAIF_REGISTER_COMMAND({{"eval"}, "Evaluate agents on a suite of mazes (resumable; writes episodes.jsonl and a summary)", setup});

}  // namespace cmd_eval
}  // namespace haif::tools
