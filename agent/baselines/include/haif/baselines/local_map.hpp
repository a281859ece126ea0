#pragma once
// An occupancy grid in a frame of the agent's odometry, built only from what a robot has: the
// symbolic 7x7 view and odometry. Shared by the map-building baselines, which also plan on it.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "haif/env/observation.hpp"
#include "haif/env/types.hpp"

namespace haif::baselines {

enum class Occupancy : std::uint8_t { Unknown = 0, Free, Blocked, Door, Goal };

// What a view cell showing `object` says of its map cell (never Unknown; Unseen cells are skipped).
Occupancy classify(env::Object object);

class LocalMap {
 public:
  // Large enough for the biggest maze the config allows, wherever in it the agent starts.
  static constexpr int kHalfExtent = 256;

  LocalMap();
  // Marks every visible view cell, the agent standing at `pose` of this map's frame.
  void integrate(const env::Observation& observation, const env::Pose& pose);
  // The same from view cells already decoded (index i * 7 + j, as Observation::symbolic), for
  // agents that read their view from pixels; Object::Unseen cells are skipped.
  void integrate(const std::array<env::Object, 49>& view_objects, const env::Pose& pose);

  Occupancy at(int x, int y) const;
  bool passable(int x, int y) const;  // free, door (doors open when faced) or goal
  const std::vector<env::Vec2>& goals() const { return goals_; }

  // The view cells (bit EgoView::index(i, j)) that a view from `pose` would show, by the
  // environment's own occlusion on this map: known walls block sight, doors too unless stood on
  // or faced (they open then), and unknown cells are taken as transparent, so no cell the real
  // view would show is missed.
  std::uint64_t visible_from(const env::Pose& pose) const;

  // Shortest action sequence over (x, y, direction) through passable known cells to the nearest
  // pose satisfying `target` (checked in breadth-first order); nullopt when none is reachable.
  std::optional<std::vector<env::Action>> plan(const env::Pose& from, const std::function<bool(const env::Pose&)>& target) const;

 private:
  bool inside(int x, int y) const { return x >= -kHalfExtent && y >= -kHalfExtent && x < kHalfExtent && y < kHalfExtent; }
  int index(int x, int y) const { return (y + kHalfExtent) * (2 * kHalfExtent) + (x + kHalfExtent); }

  std::vector<Occupancy> cells_;
  std::vector<env::Vec2> goals_;
};

}  // namespace haif::baselines
