#pragma once
// Part 3 of `haif eval place`: a place as the agent keeps it, its room and the corridors leaving
// it. Walks start at each maze's start (a corridor, facing a room) and follow place_walk; before
// each view is fused, the belief predicts it and scores the expected gain of its pose. Poses are
// grouped by where they stand (room or corridor) and by how often that very pose was fused
// before, so a reader sees whether the gain falls as a pose becomes known, in rooms and in
// corridors, and whether corridor views are predicted as well as the room's.
#include <array>
#include <cstdint>

#include <nlohmann/json.hpp>

#include "haif/models/place_model.hpp"

namespace haif {
class ProgressBar;
}

namespace haif::training {

struct PlaceEvalConfig;

// Times the same pose was fused before: 0, 1, 2, 3 or more.
constexpr int kSeenBuckets = 4;

struct GainSums {
  std::array<double, kSeenBuckets> error{}, kl_gain{}, precision_gain{};
  std::array<std::int64_t, kSeenBuckets> samples{};
  double prior_kl_gain = 0.0, prior_precision_gain = 0.0;  // the same poses asked of a new place
  void add(int seen, double error, double kl, double precision);
  std::int64_t poses() const;  // over every bucket: the prior is asked at each
  nlohmann::json to_json() const;  // means per bucket, null where no pose fell in it
};

struct PlaceWalkGains {
  int walks = 0;
  GainSums room, corridor;
  nlohmann::json to_json() const;
};

// The place walks of every width in `config` (mazes x runs each), advancing `bar` once per walk.
PlaceWalkGains evaluate_place_walks(models::PlaceModel& model, const PlaceEvalConfig& config, ProgressBar& bar);

}  // namespace haif::training
