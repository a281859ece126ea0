#include "haif/baselines/factory.hpp"

#include "haif/baselines/count.hpp"
#include "haif/baselines/frontier.hpp"
#include "haif/baselines/oracle.hpp"
#include "haif/baselines/walkers.hpp"

namespace haif::baselines {

void add_baseline_agents(agent::AgentFactory& factory) {
  factory.add("oracle", "privileged: plans on the true maze (shortest path to the goal, shortest 90 % tour it finds)", true,
              [](const agent::AgentContext& c) { return std::make_unique<OracleAgent>(c.privileged_environment); });
  factory.add("frontier", "frontier exploration (Yamauchi 1997) on an occupancy grid from the symbolic view and odometry", false,
              [](const agent::AgentContext&) { return std::make_unique<FrontierAgent>(); });
  factory.add("bounce", "forward until blocked, then a random turn", false,
              [](const agent::AgentContext&) { return std::make_unique<BounceAgent>(); });
  factory.add(
      "random", "uniformly random turn-left, turn-right or forward (option forward_probability)", false,
      [](const agent::AgentContext& c) { return std::make_unique<RandomWalkAgent>(RandomWalkAgent::forward_probability_option(c.options)); },
      [](const nlohmann::json& options) { RandomWalkAgent::forward_probability_option(options); });
  factory.add("count", "moves to the least-visited neighbouring cell", false,
              [](const agent::AgentContext&) { return std::make_unique<CountAgent>(); });
}

}  // namespace haif::baselines
