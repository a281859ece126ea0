#pragma once
// The floor as the egocentric model predicts it: where its imagined forward steps do not collide,
// and the cells the agent stood on. Without decoded tiles (preset paper) this is the only map
// control has: the exploration routes, the end of exploration and the place gain's "no place has
// stood here" all read it, so a model that predicts collisions badly maps badly and explores
// badly (the untrained-weights ablation, docs/RESULTS.md).
#include <array>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "haif/env/types.hpp"
#include "haif/models/ego_imagination.hpp"
#include "policies.hpp"

namespace haif::active {

class PredictedFloor {
 public:
  // A cell within `reach` cells (Chebyshev) of one stood on counts as reached: from there the view
  // has most likely shown it, and exploration need not stand on every cell.
  // A cell counts as room floor (room_floor) where the mean collision of its last few near
  // probes is below `room_threshold`: the model calls a door's side wall floor now and then
  // (about 1 probe in 15), seldom twice running; a room's first cells read near 0 (docs/AGENT.md).
  // With `view_reach`, a floor cell a view from a pose stood on showed is reached too (look).
  explicit PredictedFloor(int reach = 0, float room_threshold = 0.5F, bool view_reach = false)
      : reach_(reach), room_threshold_(room_threshold), view_reach_(view_reach) {}

  void stand(const env::Pose& pose) {
    visited_.insert({pose.x, pose.y});
    bumped_.erase({pose.x, pose.y});
  }
  // One batched imagination of `policies` from `start`: each forward step before the first
  // predicted collision says its cell is floor, the colliding step says its cell is not. Each
  // cell keeps the evidence imagined from the fewest steps away (the model is surest there), the
  // latest among equals.
  void note(const env::Pose& start, const std::vector<Policy>& policies, const models::Imagination& imagination, float threshold);
  // The same for the short probes of the agent's neighbours, whose collisions within
  // kProbeDistance actions are also kept (the last kProbesKept per cell) for room_floor.
  void note_probes(const env::Pose& start, const std::vector<Policy>& probes, const models::Imagination& imagination, float threshold);

  // With view_reach: the view from `pose` (stood on) showed what the sensor's field (7x7 ahead)
  // holds, occluded as the environment occludes. Two readings of it. For the view gain, a cell
  // blocks the line of sight only where it is known as no floor (predicted to collide, or bumped
  // into): walls are known where the imagination met them, and a cell nothing was imagined about
  // is taken as seen through (a gain that stopped at such cells left the agent turning in place:
  // 3.18x the oracle on validation 90000..90009 against 1.84x). For reaching, only known floor
  // lets the line through, so a room behind a wall nobody imagined is never taken as explored
  // (2x2 seed 13 ended at 77 % coverage that way; validation 1.88x against 1.84x). Called after
  // each imagination from the pose stood on; a cell stays shown.
  void look(const env::Pose& pose);

  // W1 over this floor (view_reach): the cells the views from `poses` would show (the same
  // occlusion) that no view has shown, each once, per pose.
  double view_gain(const std::vector<env::Pose>& poses) const;

  // A real collision at `pose`: the cell ahead is not floor, whatever was predicted (the bump
  // is a sensation, nearer than any imagination), and even where the agent once stood: then the
  // maze has changed (a door walled up, the door-closes suite), until it stands there again.
  void bumped(const env::Pose& pose);

  bool view_reach() const { return view_reach_; }
  bool visited(int x, int y) const { return visited_.count({x, y}) > 0; }
  bool floor(int x, int y) const;  // stood on, or last predicted floor
  // Stood on, or its recent probes' mean collision below room_threshold (without probes, the
  // nearest prediction's).
  bool room_floor(int x, int y) const;
  // Floor not reached: what exploration still has to reach. With view_reach, also floor not stood
  // on beside a cell nothing was imagined about (the edge of what the imagination covered): a
  // view may have shown that cell, but not whether the way goes on (without it 14 of 20
  // validation episodes ended before 90 %).
  bool unvisited_floor(int x, int y) const { return floor(x, y) && (!reached(x, y) || (view_reach_ && !visited(x, y) && borders_unknown(x, y))); }
  // Known: stood on, bumped into, predicted floor, or predicted no floor from nearer than
  // kTrustedWallDistance actions (a corridor's end guessed from afar is looked at from near).
  bool known(int x, int y) const {
    if (visited(x, y) || bumped_.count({x, y}) > 0) return true;
    const auto it = predicted_.find({x, y});
    return it != predicted_.end() && (it->second.floor || it->second.distance < kTrustedWallDistance);
  }
  bool borders_unknown(int x, int y) const { return !known(x + 1, y) || !known(x - 1, y) || !known(x, y + 1) || !known(x, y - 1); }
  bool reached(int x, int y) const;  // stood on, within reach of a cell stood on, or (view_reach) shown

  // Shortest action sequences over floor cells to the `count` nearest unvisited floor cells, each
  // more than 2 cells (Manhattan) from the targets before it.
  std::vector<Policy> routes_to_unvisited(const env::Pose& from, int count) const;
  bool unvisited_reachable(const env::Pose& from) const { return !routes_to_unvisited(from, 1).empty(); }
  // Shortest action sequence over floor cells (and the target, floor or not) into cell (x, y);
  // empty when standing on it, nullopt when no known floor leads there.
  std::optional<Policy> route_to(const env::Pose& from, int x, int y) const;

 private:
  static constexpr int kProbeDistance = 3;
  // Walls predicted from this many actions away or more leave floor beside them to explore: on
  // validation T-mazes (env/maps/follow_up_t_maze.map, 90000..90009) 5 of 10 episodes ended
  // short of 90 % when every predicted wall was trusted, none with 3 (3x3 + 4x4 steps over the
  // oracle 1.84 against 1.88).
  static constexpr int kTrustedWallDistance = 3;
  static constexpr int kProbesKept = 4;
  struct Evidence {
    bool floor = false;
    int distance = 0;  // imagined actions from where it was predicted
    float collision = 0.0F;  // the predicted collision probability
    std::array<float, kProbesKept> probes{};  // a ring of the latest near probes' collisions
    int probes_kept = 0, next_probe = 0;
  };
  void note_imagined(const env::Pose& start, const std::vector<Policy>& policies, const models::Imagination& imagination, float threshold,
                     bool keep_probes);
  // Breadth-first over (x, y, heading) from `from` to the first pose `is_target` accepts, stepping
  // forward onto floor cells, or onto a cell `enterable` accepts.
  template <class Target, class Enterable>
  std::optional<Policy> plan(const env::Pose& from, Target&& is_target, Enterable&& enterable) const;

  // The view cells (bit EgoView::index) a view from `pose` shows (look): through cells not known
  // as walls, or only through known floor.
  std::uint64_t visible_from(const env::Pose& pose, bool through_unknown) const;
  bool known_blocked(int x, int y) const;  // bumped, or last predicted no floor

  int reach_ = 0;
  float room_threshold_;
  bool view_reach_ = false;
  std::set<std::pair<int, int>> shown_;           // by the gain's reading (view_reach)
  std::set<std::pair<int, int>> seen_over_floor_;  // by the reaching one
  std::set<std::pair<int, int>> visited_;
  std::set<std::pair<int, int>> bumped_;  // cells a real collision said are not floor
  std::map<std::pair<int, int>, Evidence> predicted_;
};

}  // namespace haif::active
