#pragma once
// The one interface every navigating agent implements: the baselines now, the haif agent later.
// An agent receives only what a robot has (env::Observation: RGB and symbolic views, commanded
// action, collision, odometry, step) plus a description of its task, and answers with an action
// and optional per-step diagnostics. It never sees env::GroundTruth or the maze; the oracle, the
// one privileged exception, gets them through AgentContext (factory.hpp), by name.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "haif/env/observation.hpp"
#include "haif/env/types.hpp"

namespace haif::agent {

enum class Task {
  Explore,    // see as much of the maze as possible
  ReachGoal,  // stand on the goal tile
};

const char* task_name(Task task);  // "explore", "reach_goal"

// What the agent is looking for in a goal task: the paper's preferred observation. The default
// is the white tile; the haif agent matches it in its (imagined) views, the baselines in the
// symbolic view.
struct GoalDescription {
  env::Cell cell = env::kGoalCell;
  std::string text = "white tile";
};

// What an agent is told when an episode starts and again whenever its task changes.
struct TaskInfo {
  Task task = Task::Explore;
  int step_budget = 0;     // actions allowed in this phase
  std::uint64_t seed = 0;  // for the agent's own RNG; the harness derives it per (maze, agent)
  GoalDescription goal;
  // Set on a phase change that moved the agent (the odometry is NOT reset by a move):
  // - returned_to_start: it stands at its episode start pose again (goal-with-prior);
  // - relocated: it was put somewhere it is not told (re-localisation experiments).
  bool returned_to_start = false;
  bool relocated = false;
};

struct StepOutput {
  env::Action action = env::Action::NoOp;
  // The agent considers its task done (exploration over, goal believed reached); the harness ends
  // the phase. Declaring a goal reached while off the goal is a "wrong goal" failure.
  bool finished = false;
  // Optional per-step record for steps.jsonl (null: nothing). The haif agent is expected to put
  // "info_gain" (number), "place" (id) and "place_probabilities" ({id: p}) here; the report plots them.
  nlohmann::json diagnostics;
};

class Agent {
 public:
  virtual ~Agent() = default;
  virtual std::string name() const = 0;
  // A new episode; `first` is the observation after env.reset().
  virtual void begin_episode(const TaskInfo& task, const env::Observation& first) = 0;
  // The task changes mid-episode; memory is kept. `current` is the observation at the pose the
  // agent is in now (after a move when task.returned_to_start or task.relocated is set).
  virtual void change_task(const TaskInfo& task, const env::Observation& current) = 0;
  // The action to take given the latest observation.
  virtual StepOutput act(const env::Observation& observation) = 0;
};

}  // namespace haif::agent
