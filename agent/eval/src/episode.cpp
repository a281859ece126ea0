#include "haif/eval/episode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string_view>

#include "haif/baselines/oracle_planner.hpp"
#include "haif/core/error.hpp"
#include "haif/core/rng.hpp"
#include "haif/core/stop.hpp"
#include "haif/env/coverage.hpp"
#include "haif/env/environment.hpp"
#include "haif/eval/map_quality.hpp"
#include "haif/eval/room_tour.hpp"
#include "changed_maze.hpp"
#include "detour.hpp"
#include "repaint_check.hpp"
#include "haif/perturb/perturbed_observations.hpp"
#include "rounding.hpp"

namespace haif::eval {
namespace {

constexpr double kCoverageSuccess = 0.9;

bool on_goal(const env::Environment& environment) {
  const env::Pose p = environment.ground_truth().pose;
  return environment.maze().grid.at(p.x, p.y).object == env::Object::Goal;
}

// The localisation metric from the agent's "place" diagnostic and the true room: a visit is a run
// of steps in one room; its id is the place the agent gave at the visit's last step. The score is
// the share of visits that got the id their room received on its first visit. (It cannot see a
// room that shares its place with another: MapQuality counts those.)
class Localisation {
 public:
  void observe(int room, const nlohmann::json& diagnostics) {
    if (room != current_room_) close_visit();
    current_room_ = room;
    if (room >= 0 && diagnostics.is_object() && diagnostics.contains("place") && diagnostics["place"].is_number_integer()) {
      current_id_ = diagnostics["place"].get<int>();
      reported_ = true;
    }
  }
  void write(nlohmann::json& r) const {
    Localisation copy = *this;
    copy.close_visit();
    if (!copy.reported_ || copy.visits_ == 0) return;
    r["localisation"] = std::round(static_cast<double>(copy.consistent_) / copy.visits_ * 10000.0) / 10000.0;
    r["room_visits"] = copy.visits_;
  }

 private:
  void close_visit() {
    if (current_room_ >= 0 && current_id_ != kNone) {
      ++visits_;
      const auto first = first_id_.find(current_room_);
      if (first == first_id_.end()) {
        first_id_.emplace(current_room_, current_id_);
        ++consistent_;
      } else if (first->second == current_id_) {
        ++consistent_;
      }
    }
    current_id_ = kNone;
  }
  static constexpr int kNone = -1000000;
  int current_room_ = -1;
  int current_id_ = kNone;
  bool reported_ = false;
  int visits_ = 0;
  int consistent_ = 0;
  std::map<int, int> first_id_;
};

// Runs the episode and fills `out`; an exception escaping from the agent propagates to the caller.
class EpisodeRunner {
 public:
  EpisodeRunner(const EpisodeSpec& spec, const env::Maze& maze, EpisodeOutcome& out)
      : spec_(spec), environment_(maze), observable_(maze), coverage_(maze, observable_), out_(out) {
    if (has_exploration_phase(spec.suite)) room_tour_.emplace(environment_.maze());
    if (spec.suite == Suite::Repaint) {
      const auto goal = environment_.maze().main_goal();
      repaint_check_.emplace(goal ? environment_.maze().room_at(goal->position.x, goal->position.y) : -1);
    }
    if (spec.perturb.active()) perturbed_.emplace(spec.perturb, perturb::perturbation_seed(spec.seed));
    if (spec.suite == Suite::Detour) detour_.emplace(environment_.maze(), environment_.maze().room_at(environment_.maze().start.x, environment_.maze().start.y));
  }

  void run(const agent::AgentFactory& factory) {
    nlohmann::json& r = out_.result;
    const int budget = step_budget(environment_.maze());
    r["budget"] = budget;
    agent::AgentContext context;
    if (factory.privileged(spec_.agent)) context.privileged_environment = &environment_;
    context.options = spec_.agent_options;
    agent_ = factory.create(spec_.agent, context);

    agent::TaskInfo task;
    task.seed = derive_seed(spec_.seed, name_hash(spec_.agent));
    task.step_budget = budget;
    task.task = has_exploration_phase(spec_.suite) ? agent::Task::Explore : agent::Task::ReachGoal;
    see(environment_.reset());
    coverage_.update(environment_.ground_truth());
    record_step(nullptr, "start");
    agent_->begin_episode(task, *seen_);

    if (has_exploration_phase(spec_.suite)) explore(budget);
    if (!has_goal_phase(spec_.suite)) return;
    if (spec_.suite == Suite::Detour) return run_detour_trials(budget, task);

    if (spec_.suite == Suite::GoalWithPrior || spec_.suite == Suite::Repaint || spec_.suite == Suite::DoorCloses) {
      environment_.teleport(environment_.maze().start);
      if (spec_.suite == Suite::Repaint) repaint_goal_room();
      if (spec_.suite == Suite::DoorCloses) wall_up_a_door();
      see(environment_.observation());
      task.returned_to_start = true;
    } else if (spec_.suite == Suite::Aliasing) {
      environment_.teleport(random_room_pose(environment_.maze(), derive_seed(spec_.seed, 2)));
      see(environment_.observation());
      task.relocated = true;
    }
    if (spec_.suite != Suite::Goal) {
      task.task = agent::Task::ReachGoal;
      coverage_.update(environment_.ground_truth());
      map_quality_.carried_off();
      record_step(nullptr, "teleport");
      agent_->change_task(task, *seen_);
    }
    const GoalRun goal = seek_goal(budget);
    finish(goal.success, goal.failure, goal.steps, goal.oracle);
  }

 private:
  // The changed maze of the repaint suite: the goal's room takes another of the six room colours,
  // drawn from the seed.
  void repaint_goal_room() {
    const env::Maze& maze = environment_.maze();
    const auto goal = maze.main_goal();
    if (!goal) throw Error("repaint: the maze has no goal");
    const int room = maze.room_at(goal->position.x, goal->position.y);
    if (room < 0) throw Error("repaint: the goal is not in a room");
    const env::Colour from = maze.rooms[static_cast<std::size_t>(room)].colour;
    std::vector<env::Colour> others;
    for (int c = 0; c <= static_cast<int>(env::Colour::Grey); ++c) {
      if (static_cast<env::Colour>(c) != from) others.push_back(static_cast<env::Colour>(c));
    }
    Rng rng(derive_seed(spec_.seed, 3));
    const env::Colour to = others[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(others.size()) - 1))];
    environment_.repaint_room(room, to);
    out_.result["repainted_room"] = room;
    out_.result["repainted_from"] = env::colour_name(from);
    out_.result["repainted_to"] = env::colour_name(to);
    repaint_check_->repainted();
  }

  // The changed maze of the door-closes suite, made while the agent stands at the start again.
  void wall_up_a_door() {
    const env::Maze& maze = environment_.maze();
    const std::optional<env::Vec2> door = door_to_wall_up(maze, maze.start);
    out_.result["closed_door"] = door ? nlohmann::json{door->x, door->y} : nlohmann::json();
    if (!door) return;
    closed_door_ = *door;
    last_room_walked_ = -1;  // the agent was put back at the start: no walk leads on from before
    for (const env::Door& d : maze.doors) {
      if (d.position == *door) out_.result["closed_door_rooms"] = {d.room_a, d.room_b};
    }
    environment_.wall_up_door(*door);
  }

  // The detour suite: the map's blocks are walled up while the agent is put back at the start, then
  // it walks from the start to the goal goal_walks(Detour) times, put back at the start after each
  // trial. The episode succeeds when every trial does; its steps and oracle steps are their sums.
  void run_detour_trials(int budget, agent::TaskInfo task) {
    const std::vector<env::Vec2> blocks = environment_.maze().blocks;
    for (const env::Vec2 b : blocks) environment_.wall_up_door(b);
    bool success = true;
    std::string failure;
    int steps = 0, oracle = 0;
    for (int trial = 0; trial < goal_walks(Suite::Detour); ++trial) {
      environment_.teleport(environment_.maze().start);
      see(environment_.observation());
      detour_->begin_trial();
      detour_->observe(environment_.ground_truth().room, environment_.ground_truth().visible_cells);
      task.task = agent::Task::ReachGoal;
      task.returned_to_start = true;
      coverage_.update(environment_.ground_truth());
      map_quality_.carried_off();
      record_step(nullptr, "teleport");
      agent_->change_task(task, *seen_);
      const GoalRun run = seek_goal(budget);
      detour_->end_trial(run.success, run.failure, run.steps, run.oracle);
      if (!run.success && success) failure = run.failure;
      success = success && run.success;
      steps += run.steps;
      oracle = oracle >= 0 && run.oracle >= 0 ? oracle + run.oracle : -1;
    }
    finish(success, failure, steps, oracle);
  }

  // A link of its map the agent says a bump closed ("link_closed": [place, place]).
  void note_closed_link(const nlohmann::json& d) {
    if (spec_.suite != Suite::DoorCloses || !d.is_object() || !d.contains("link_closed")) return;
    const nlohmann::json& l = d["link_closed"];
    if (l.is_array() && l.size() == 2 && l[0].is_number_integer() && l[1].is_number_integer()) closed_links_.push_back({l[0].get<int>(), l[1].get<int>()});
  }

  // door-closes: whether the agent bumped into the walled-up door and, where it had walked between
  // the door's two rooms before (so its map could hold that link), whether it closed the link
  // between their places (each place judged by the rooms it was reported in). An agent that never
  // met the door has had nothing to notice.
  void write_closed_link(nlohmann::json& r) const {
    if (spec_.suite != Suite::DoorCloses || !closed_door_) return;
    r["closed_door_met"] = met_closed_door_;
    if (!met_closed_door_ || !r.contains("closed_door_rooms") || !map_quality_.reported()) return;
    const int a = r["closed_door_rooms"][0].get<int>(), b = r["closed_door_rooms"][1].get<int>();
    if (walked_room_pairs_.count({std::min(a, b), std::max(a, b)}) == 0) return;
    bool removed = false;
    for (const auto& [p, q] : closed_links_) {
      const std::set<int> rp = map_quality_.rooms_of(p), rq = map_quality_.rooms_of(q);
      removed = removed || (rp.count(a) > 0 && rq.count(b) > 0) || (rp.count(b) > 0 && rq.count(a) > 0);
    }
    r["closed_door_link_removed"] = removed;
  }

  // What the agent gets of the environment's latest observation: itself, or its perturbed copy
  // (one frame per reset, step and move).
  void see(const env::Observation& truth) { seen_ = perturbed_ ? &perturbed_->next(truth) : &truth; }

  void record_step(const agent::StepOutput* output, const char* phase) {
    if (!spec_.record_steps) return;
    const env::GroundTruth& truth = environment_.ground_truth();
    nlohmann::json s = {{"step", total_steps_},
                        {"phase", phase},
                        {"x", truth.pose.x},
                        {"y", truth.pose.y},
                        {"dir", truth.pose.dir},
                        {"room", truth.room},
                        {"coverage", round4(coverage_.fraction_seen())}};
    if (perturbed_ && spec_.perturb.drift.active()) {
      const env::Odometry& o = seen_->odometry;
      s["odometry"] = {o.x, o.y, o.heading};  // as the agent was told; x, y, dir above are true
    }
    if (output != nullptr) {
      s["action"] = env::action_name(output->action);
      if (!output->diagnostics.is_null()) s["diagnostics"] = output->diagnostics;
    }
    out_.steps.push_back(std::move(s));
  }

  agent::StepOutput step(const char* phase) {
    // A stop abandons the episode: it is not recorded, and the rerun plays it from the start.
    throw_if_stop_requested("the episode in progress was abandoned");
    const int room = environment_.ground_truth().room;
    const auto started = std::chrono::steady_clock::now();
    const agent::StepOutput output = agent_->act(*seen_);
    decision_ms_.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count());
    localisation_.observe(room, output.diagnostics);
    map_quality_.observe(room, reported_place(output.diagnostics));
    if (repaint_check_) repaint_check_->observe(room, reported_place(output.diagnostics));
    note_closed_link(output.diagnostics);
    if (room_tour_ && std::string_view(phase) == "explore") room_tour_->observe(total_steps_, room, map_quality_);
    if (output.diagnostics.is_object() && output.diagnostics.contains("mechanism") && output.diagnostics["mechanism"].is_string()) {
      ++mechanisms_[output.diagnostics["mechanism"].get<std::string>()];
    }
    if (!output.finished) {
      const env::Pose before = environment_.ground_truth().pose;
      see(environment_.step(output.action));
      const int room_after = environment_.ground_truth().room;
      if (room_after >= 0) {
        if (last_room_walked_ >= 0 && room_after != last_room_walked_) walked_room_pairs_.insert({std::min(room_after, last_room_walked_), std::max(room_after, last_room_walked_)});
        last_room_walked_ = room_after;
      }
      if (environment_.observation().collision) {
        const env::Vec2 step = env::direction_vector(before.dir);
        const env::Vec2 bumped{before.x + step.x, before.y + step.y};
        if (detour_) detour_->bumped_into(environment_.maze().grid.index(bumped.x, bumped.y));
        met_closed_door_ = met_closed_door_ || (closed_door_ && bumped == *closed_door_);
      }
      ++total_steps_;
      coverage_.update(environment_.ground_truth());
      if (detour_) detour_->observe(environment_.ground_truth().room, environment_.ground_truth().visible_cells);
    }
    record_step(&output, phase);
    return output;
  }

  void explore(int budget) {
    nlohmann::json& r = out_.result;
    const bool scored = spec_.suite == Suite::Exploration;
    std::vector<double> curve{round4(coverage_.fraction_seen())};
    std::optional<int> steps_to_90;
    if (coverage_.fraction_seen() >= kCoverageSuccess) steps_to_90 = 0;
    bool gave_up = false;
    int steps = 0;
    while (steps < budget) {
      // Only the scored exploration runs on after success (for the coverage curves, as in the
      // paper); a preliminary exploration stops there, but for the detour suite's, which runs
      // until the agent says its exploration is over, as Tolman's rats learned every path first.
      if (!scored && steps_to_90 && spec_.suite != Suite::Detour) break;
      const agent::StepOutput output = step("explore");
      if (output.finished) {
        gave_up = !steps_to_90;
        break;
      }
      ++steps;
      if (!steps_to_90 && coverage_.fraction_seen() >= kCoverageSuccess) steps_to_90 = steps;
      if (steps % spec_.curve_stride == 0) curve.push_back(round4(coverage_.fraction_seen()));
    }
    if (steps % spec_.curve_stride != 0) curve.push_back(round4(coverage_.fraction_seen()));
    const std::string prefix = scored ? "" : "exploration_";
    r[prefix + "coverage"] = round4(coverage_.fraction_seen());
    r[prefix + "steps_to_90"] = steps_to_90 ? nlohmann::json(*steps_to_90) : nlohmann::json();
    r[prefix + "all_rooms_entered"] = coverage_.all_rooms_entered();
    r["exploration_steps"] = steps;
    room_tour_->write(r);
    r["coverage_curve"] = curve;
    r["curve_stride"] = spec_.curve_stride;
    if (!scored) return;
    const baselines::ExplorationPlan plan = baselines::plan_exploration(environment_.maze(), environment_.maze().start);
    const int oracle = plan.reached ? static_cast<int>(plan.actions.size()) : -1;
    finish(steps_to_90.has_value(), steps_to_90 ? "" : (gave_up ? "gave_up" : "budget"), steps_to_90 ? *steps_to_90 : steps, oracle);
  }

  // One walk to the goal from where the agent stands; `oracle` is the shortest path's length
  // (-1: the goal is unreachable).
  struct GoalRun {
    bool success = false;
    std::string failure;
    int steps = 0;
    int oracle = -1;
  };
  GoalRun seek_goal(int budget) {
    const env::Pose from = environment_.ground_truth().pose;
    const auto path = baselines::shortest_path_to_goal(environment_.maze(), from);
    GoalRun run;
    run.oracle = path ? static_cast<int>(path->size()) : -1;
    if (on_goal(environment_)) {
      run.success = true;
      return run;
    }
    while (run.steps < budget) {
      const agent::StepOutput output = step("goal");
      if (output.finished) {
        run.failure = "wrong_goal";
        return run;
      }
      ++run.steps;
      if (on_goal(environment_)) {
        run.success = true;
        return run;
      }
    }
    run.failure = "budget";
    return run;
  }

  // `oracle` < 0: no reference (the target is unreachable).
  void finish(bool success, const std::string& failure, int steps, int oracle) {
    nlohmann::json& r = out_.result;
    r["success"] = success;
    r["failure"] = success ? nlohmann::json() : nlohmann::json(failure);
    r["steps"] = steps;
    r["oracle_steps"] = oracle >= 0 ? nlohmann::json(oracle) : nlohmann::json();
    r["steps_over_oracle"] = success && oracle > 0 ? nlohmann::json(round4(static_cast<double>(steps) / oracle)) : nlohmann::json();
    if (has_goal_phase(spec_.suite)) r["coverage"] = round4(coverage_.fraction_seen());
  }

  const EpisodeSpec& spec_;
  env::Environment environment_;
  env::ObservableCells observable_;
  env::CoverageTracker coverage_;
  EpisodeOutcome& out_;
  std::unique_ptr<agent::Agent> agent_;
  std::optional<perturb::PerturbedObservations> perturbed_;
  const env::Observation* seen_ = nullptr;
  int total_steps_ = 0;
  std::vector<double> decision_ms_;
  Localisation localisation_;
  MapQuality map_quality_;
  std::optional<RoomTour> room_tour_;  // the exploration's room entries (the follow-up paper's measure)
  std::optional<RepaintCheck> repaint_check_;
  std::optional<DetourTrials> detour_;
  std::vector<std::pair<int, int>> closed_links_;  // door-closes: the links the agent closed
  std::optional<env::Vec2> closed_door_;             // door-closes: the walled-up door
  bool met_closed_door_ = false;                     // a forward step bumped into it
  std::set<std::pair<int, int>> walked_room_pairs_;  // rooms a walk went between (smaller first)
  int last_room_walked_ = -1;
  std::map<std::string, int> mechanisms_;  // decisions per mechanism the agent named

 public:
  int total_steps() const { return total_steps_; }
  // Decision-time percentiles and, for agents that report their place, localisation and map quality.
  void add_diagnostics(nlohmann::json& r) const {
    if (!decision_ms_.empty()) {
      std::vector<double> ms = decision_ms_;
      std::sort(ms.begin(), ms.end());
      auto at = [&](double q) { return std::round(ms[static_cast<std::size_t>(q * static_cast<double>(ms.size() - 1))] * 1000.0) / 1000.0; };
      r["decision_ms_median"] = at(0.5);
      r["decision_ms_p95"] = at(0.95);
    }
    localisation_.write(r);
    map_quality_.write(r);
    if (repaint_check_) repaint_check_->write(r);
    if (detour_) detour_->write(r);
    write_closed_link(r);
    if (perturbed_ && spec_.perturb.drift.active()) r["odometry_misreports"] = perturbed_->drift().misreports();
    if (!mechanisms_.empty()) r["mechanisms"] = mechanisms_;
  }
};

}  // namespace

EpisodeOutcome run_episode(const EpisodeSpec& spec, const agent::AgentFactory& factory) {
  EpisodeOutcome out;
  nlohmann::json& r = out.result;
  const std::string config = config_label(spec.maze, spec.perturb);
  r["key"] = episode_key(spec.agent, spec.suite, config, spec.seed, spec.variant);
  r["agent"] = spec.variant.empty() ? spec.agent : spec.agent + "@" + spec.variant;
  if (!spec.variant.empty()) r["agent_options"] = spec.agent_options;
  r["suite"] = suite_name(spec.suite);
  r["config"] = config;
  r["seed"] = spec.seed;
  if (spec.perturb.active()) r["perturb"] = spec.perturb.canonical();
  if (spec.maze.map_path.empty()) {
    r["maze"] = spec.maze.config.to_json();
  } else {
    r["map"] = spec.maze.map_path;
  }
  const env::Maze maze = build_maze(spec.maze, spec.seed, spec.suite);
  EpisodeRunner runner(spec, maze, out);
  try {
    runner.run(factory);
  } catch (const Stopped&) {
    throw;
  } catch (const std::exception& e) {
    r["success"] = false;
    r["failure"] = "error";
    r["error"] = e.what();
    if (!r.contains("steps")) r["steps"] = runner.total_steps();
    if (!r.contains("oracle_steps")) r["oracle_steps"] = nullptr;
    r["steps_over_oracle"] = nullptr;
  }
  r["total_steps"] = runner.total_steps();
  runner.add_diagnostics(r);
  return out;
}

}  // namespace haif::eval
