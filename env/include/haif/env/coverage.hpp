#pragma once
// Coverage bookkeeping (REFERENCE.md §9, "Metrics"): the observable cells of a maze are those
// visible from some reachable pose, with the doors open or closed as they would be at that pose;
// exploration success is seeing >= 90 % of them.
#include <vector>

#include "haif/env/ground_truth_fwd.hpp"
#include "haif/env/maze.hpp"

namespace haif::env {

class ObservableCells {
 public:
  explicit ObservableCells(const Maze& maze);
  const std::vector<std::uint8_t>& mask() const { return mask_; }  // per grid cell
  int count() const { return count_; }
  // Every pose (x, y, dir) the agent can reach from the start.
  const std::vector<Pose>& reachable_poses() const { return reachable_; }

 private:
  std::vector<std::uint8_t> mask_;
  std::vector<Pose> reachable_;
  int count_ = 0;
};

class CoverageTracker {
 public:
  CoverageTracker(const Maze& maze, const ObservableCells& observable);
  void update(const GroundTruth& truth);
  double fraction_seen() const;  // of the observable cells
  int cells_seen() const { return seen_count_; }
  bool all_rooms_entered() const { return rooms_entered_ == static_cast<int>(room_entered_.size()); }
  int rooms_entered() const { return rooms_entered_; }
  const std::vector<std::uint8_t>& seen_mask() const { return seen_; }

 private:
  const std::vector<std::uint8_t>* observable_;
  int observable_count_;
  std::vector<std::uint8_t> seen_;
  int seen_count_ = 0;
  std::vector<std::uint8_t> room_entered_;
  int rooms_entered_ = 0;
};

}  // namespace haif::env
