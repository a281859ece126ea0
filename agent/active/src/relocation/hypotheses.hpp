#pragma once
// The hypotheses of a doubt: where the agent may stand after an unannounced move, each followed
// through its own motion and weighed by its summed error (the place model's prediction errors
// plus any evidence added from outside, such as the occupancy map's), P ~ exp(-error / T).
#include <cstdint>
#include <functional>
#include <vector>

#include "haif/active/agent_config.hpp"
#include "haif/env/types.hpp"
#include "places.hpp"

namespace haif::active {

enum class HypothesisKind {
  Remembered,     // a remembered place, at a pose of its frame
  NewPlaceInMap,  // a new place standing at a pose of the known map (a cell no place owns)
  NewMap,         // somewhere the map does not reach: memory cannot be joined
};

struct Hypothesis {
  HypothesisKind kind = HypothesisKind::NewMap;
  int place = -1;  // Remembered: the place; else -1
  env::Pose pose;  // Remembered: in the place's frame; NewPlaceInMap: in the map frame; NewMap: unused
  double summed_error = 0.0;
  double map_score = 0.0;  // the part of summed_error that came from add_evidence
  double probability = 0.0;

  bool in_map() const { return kind != HypothesisKind::NewMap; }
  // Where it puts the agent on the map (not for NewMap).
  env::Pose map_pose(const Places& places) const { return kind == HypothesisKind::Remembered ? places.map_pose(place, pose) : pose; }
};

// Remembered-place hypotheses for `place` at the poses the place model matched, best first.
void add_remembered(std::vector<Hypothesis>& out, int place, const std::vector<models::PoseMatch>& matches);

// How the doubt ended: on a pose of the known map (a remembered place or a new place in it), or
// on a new map.
struct Settlement {
  HypothesisKind kind = HypothesisKind::NewMap;
  int place = -1;      // the place now current (Remembered, NewPlaceInMap)
  env::Pose map_pose;  // where the agent stands (Remembered, NewPlaceInMap)
};

class Hypotheses {
 public:
  // How hypotheses are pruned: by probability (below 1e-3), or only by the map evidence
  // (map_score more than RelocationConfig::margin behind the best one).
  enum class Pruning { ByProbability, ByMapEvidence };

  explicit Hypotheses(const RelocationConfig& config) : config_(config) {}

  // Starts a doubt from these hypotheses (a NewMap hypothesis is added last).
  void start(std::vector<Hypothesis> hypotheses, Pruning pruning, double new_place_error);
  // Follows every hypothesis through the executed action (a forward step that collided stays
  // put), then adds the place model's error of the new view at its pose (new places: a constant).
  void follow(env::Action executed, bool collided, const std::uint8_t* rgb, const Places& places, double new_place_error);
  // Adds `extra_error(h)` to every hypothesis' summed error and map score, then renormalises.
  void add_evidence(const std::function<double(const Hypothesis&)>& extra_error);
  // Ends the doubt on the most probable hypothesis; the places enter or begin the settled place.
  Settlement settle(Places& places);
  void clear();

  bool active() const { return active_; }
  int steps() const { return steps_; }
  // Best first.
  const std::vector<Hypothesis>& all() const { return hypotheses_; }
  bool empty() const { return hypotheses_.empty(); }
  const Hypothesis& best() const { return hypotheses_.front(); }

 private:
  void normalise();

  const RelocationConfig& config_;
  std::vector<Hypothesis> hypotheses_;
  Pruning pruning_ = Pruning::ByProbability;
  bool active_ = false;
  int steps_ = 0;
};

}  // namespace haif::active
