#pragma once
// The doubt after an unannounced move, run on the occupancy map (AgentConfig::map_relocation):
// it proposes the hypotheses, weighs a bump, and chooses the actions that tell the hypotheses
// apart, remembering what the agent's own motion has shown since the move (the map does not learn
// while the agent is lost). The hypotheses themselves live in Places.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <tuple>
#include <vector>

#include "haif/active/agent_config.hpp"
#include "haif/env/observation.hpp"
#include "map_matcher.hpp"
#include "places.hpp"
#include "policies.hpp"

namespace haif::active {

class MapRelocation {
 public:
  explicit MapRelocation(const AgentConfig& config) : config_(config) {}

  // Starts the doubt from the first view after the move: every known free cell's pose that the
  // view does not contradict, each handed to `place_of(pose)` (-1: a new place in the old map).
  void begin(Places& places, const MapMatcher& matcher, const std::array<env::Object, 49>& objects, const std::uint8_t* rgb,
             const std::vector<env::Vec2>& free_cells, const std::function<int(const env::Pose&)>& place_of);

  // A forward step bumped: a hypothesis whose map knows the cell ahead as floor is contradicted
  // as strongly as by a whole view, and the plan, which assumed the step would move, is dropped.
  void bumped(Places& places, const baselines::LocalMap& map);

  // The next action of the policy that best separates the hypotheses, re-chosen whenever they
  // change; nullopt when the doubt should end (one pose left, none separable, or max_doubt_steps
  // spent). `separation` is set when a policy was chosen this step.
  std::optional<env::Action> next_action(const Places& places, const MapMatcher& matcher, const env::Odometry& odometry, bool bumped,
                                         std::optional<double>* separation);

  // The actions of the current plan still to come after the one next_action returned.
  const Policy& plan() const { return plan_; }

 private:
  using Key = std::tuple<int, int, int>;
  static Key key(const env::Pose& p) { return {p.x, p.y, p.dir}; }

  const AgentConfig& config_;
  Policy plan_;
  std::size_t plan_hypotheses_ = 0;  // how many hypotheses the plan was chosen for
  std::set<Key> viewed_, bumps_;     // odometry poses viewed from, and those a forward step bumped at
};

}  // namespace haif::active
