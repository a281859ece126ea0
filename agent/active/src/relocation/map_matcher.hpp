#pragma once
// Relocation against the occupancy map. After an unannounced move the map itself says where the
// agent may stand (poses at which no known cell, floor colour included, contradicts the view) and
// which actions would tell those poses apart (views in which their maps predict different
// content, or a step that is blocked under one pose and free under another). The tile reader
// decodes views exactly and odometry is exact between moves, so the true pose never contradicts
// the map; look-alike rooms are told apart only by looking where they differ.
#include <array>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "haif/baselines/local_map.hpp"
#include "haif/env/types.hpp"
#include "policies.hpp"
#include "world/floor_colours.hpp"

namespace haif::active {

struct MapAgreement {
  int compared = 0;      // view cells the map knows
  int contradicted = 0;  // of those, cells whose content (or floor colour) the map contradicts
};

// A view seen from a pose, with the map's prediction at that pose: per view cell, what the map
// says (0: nothing known or not visible).
using PredictedView = std::array<std::uint32_t, 49>;

class MapMatcher {
 public:
  // `colours` is consulted only when `use_colour`; both must outlive the matcher.
  MapMatcher(const baselines::LocalMap& map, const FloorColours& colours, bool use_colour)
      : map_(map), colours_(colours), use_colour_(use_colour) {}

  // How the view's cells and floor colours (both indexed i * 7 + j, as the world read them) agree
  // with the map when the agent stands at `pose`.
  MapAgreement compare(const std::array<env::Object, 49>& objects, const ViewColours& colours, const env::Pose& pose) const;

  // The poses (each cell in each direction) whose contradicted share is at most the best one's
  // plus `slack`, best first, at most `limit` of them.
  std::vector<env::Pose> consistent_poses(const std::array<env::Object, 49>& objects, const ViewColours& colours,
                                          const std::vector<env::Vec2>& cells, double slack, int limit) const;

  // How well `policy` tells the poses apart: the share of pose pairs whose maps predict different
  // views or bumps at some step, each pair counted 1 / (1 + the step at which they first differ).
  // Poses are followed through the policy as the map predicts (a step into a known wall stays put).
  // `known` (one entry per action, or empty) says what the agent already knows of a step from its
  // own motion since it got lost: a step it has bumped at before bumps again whatever the pose,
  // and a view from a pose it has stood at before shows nothing new.
  struct KnownStep {
    bool bumps = false;
    bool seen = false;
  };
  double separation(const std::vector<env::Pose>& poses, const Policy& policy, const std::vector<KnownStep>& known = {}) const;

 private:
  std::uint32_t predicted_cell(const env::Vec2& world) const;
  PredictedView predict(const env::Pose& pose) const;

  const baselines::LocalMap& map_;
  const FloorColours& colours_;
  bool use_colour_;
};

}  // namespace haif::active
