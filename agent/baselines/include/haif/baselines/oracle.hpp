#pragma once
// The oracle: the one privileged baseline. It reads the true maze and its true pose from the live
// environment (AgentContext::privileged_environment) and follows the oracle planner's plans:
// the exact shortest path to the goal, or the shortest tour it can find that sees 90 % of the
// observable cells, after which it declares the exploration finished (as the paper's oracle stops).
#include <vector>

#include "haif/agent/agent.hpp"
#include "haif/env/environment.hpp"

namespace haif::baselines {

class OracleAgent : public agent::Agent {
 public:
  // Throws Error when `environment` is null.
  explicit OracleAgent(const env::Environment* environment);
  std::string name() const override { return "oracle"; }
  void begin_episode(const agent::TaskInfo& task, const env::Observation& first) override;
  void change_task(const agent::TaskInfo& task, const env::Observation& current) override;
  agent::StepOutput act(const env::Observation& observation) override;

 private:
  void plan();

  const env::Environment* environment_;
  agent::TaskInfo task_;
  std::vector<env::Action> plan_;
  std::size_t next_ = 0;
  env::Pose expected_;
  bool reachable_ = true;
};

}  // namespace haif::baselines
