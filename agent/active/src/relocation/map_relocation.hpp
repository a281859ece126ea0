#pragma once
// Relocation by the occupancy map (relocation.method "map"): the hypotheses are the known poses
// whose view the map contradicts least, pruned by map evidence only; the agent follows the
// L-shaped policy that tells most pairs of them apart soonest, remembering what its own motion
// has shown since the move (the map does not learn while the agent is lost), and settles when one
// pose is left, none can be told apart, or relocation.max_steps are spent.
#include <set>
#include <tuple>

#include "relocation/relocation.hpp"

namespace haif::active {

class MapRelocation : public Relocation {
 public:
  explicit MapRelocation(const AgentConfig& config) : Relocation(config) {}

 protected:
  // Every known free cell's pose that the view does not contradict, each handed to
  // scene.place_of (a cell no place owns: a new place in the old map).
  void begin(const RelocationScene& scene, const LostView& view) override;
  // A hypothesis whose map knows the cell ahead as floor is contradicted as strongly as by a
  // whole view, and the plan, which assumed the step would move, is dropped.
  void bumped(const RelocationScene& scene) override;
  // The next action of the policy that best separates the hypotheses, re-chosen whenever they
  // change.
  std::optional<DoubtAction> next_action(const RelocationScene& scene, const LostView& view) override;

 private:
  using Key = std::tuple<int, int, int>;
  static Key key(const env::Pose& p) { return {p.x, p.y, p.dir}; }
  // The separating policy for these poses and how well it separates them (empty: none does).
  std::pair<Policy, double> separating_policy(const MapMatcher& matcher, const std::vector<env::Pose>& poses, const env::Pose& here) const;

  Policy plan_;
  std::size_t plan_hypotheses_ = 0;  // how many hypotheses the plan was chosen for
  std::set<Key> viewed_, bumps_;     // odometry poses viewed from, and those a forward step bumped at
};

}  // namespace haif::active
