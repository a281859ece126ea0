#pragma once
// The frame of a place: its origin is the pose at which the place began, +x that pose's heading,
// +y its right (REFERENCE.md §4.3). Torch-free, for collectors, evaluators and the agent.
#include "haif/env/types.hpp"

namespace haif::models {

// `pose` (world) seen from `origin` (world).
inline env::Pose to_place_frame(const env::Pose& origin, const env::Pose& pose) {
  const env::Vec2 f = env::direction_vector(origin.dir);
  const env::Vec2 r{-f.y, f.x};
  const int dx = pose.x - origin.x, dy = pose.y - origin.y;
  return {dx * f.x + dy * f.y, dx * r.x + dy * r.y, (pose.dir - origin.dir + 4) & 3};
}

// The inverse: a place-frame pose back in world coordinates.
inline env::Pose from_place_frame(const env::Pose& origin, const env::Pose& local) {
  const env::Vec2 f = env::direction_vector(origin.dir);
  const env::Vec2 r{-f.y, f.x};
  return {origin.x + local.x * f.x + local.y * r.x, origin.y + local.x * f.y + local.y * r.y, (local.dir + origin.dir) & 3};
}

}  // namespace haif::models
