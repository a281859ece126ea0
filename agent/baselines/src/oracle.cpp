#include "haif/baselines/oracle.hpp"

#include "haif/baselines/oracle_planner.hpp"
#include "haif/baselines/pose_graph.hpp"
#include "haif/core/error.hpp"

namespace haif::baselines {

OracleAgent::OracleAgent(const env::Environment* environment) : environment_(environment) {
  if (environment_ == nullptr) throw Error("the oracle agent needs the privileged environment (it plans on the true maze)");
}

void OracleAgent::plan() {
  const env::Pose pose = environment_->ground_truth().pose;
  plan_.clear();
  next_ = 0;
  expected_ = pose;
  if (task_.task == agent::Task::ReachGoal) {
    const auto path = shortest_path_to_goal(environment_->maze(), pose);
    reachable_ = path.has_value();
    if (path) plan_ = *path;
  } else {
    const ExplorationPlan tour = plan_exploration(environment_->maze(), pose);
    reachable_ = tour.reached;
    plan_ = tour.actions;
  }
}

void OracleAgent::begin_episode(const agent::TaskInfo& task, const env::Observation&) {
  task_ = task;
  plan();
}

void OracleAgent::change_task(const agent::TaskInfo& task, const env::Observation&) {
  task_ = task;
  plan();
}

agent::StepOutput OracleAgent::act(const env::Observation&) {
  // The plan assumes the modelled dynamics; should the true pose ever differ, plan again from it.
  if (environment_->ground_truth().pose != expected_) plan();
  if (next_ >= plan_.size()) return agent::StepOutput{env::Action::NoOp, reachable_, nullptr};
  const env::Action action = plan_[next_++];
  expected_ = PoseGraph(environment_->maze()).next(expected_, action);
  const bool last = next_ == plan_.size() && task_.task == agent::Task::Explore;
  return agent::StepOutput{action, false, last ? nlohmann::json{{"plan_complete", true}} : nlohmann::json()};
}

}  // namespace haif::baselines
