#include "haif/training/place_walk_evaluation.hpp"

#include <algorithm>
#include <map>
#include <tuple>

#include "haif/core/progress.hpp"
#include "haif/core/rng.hpp"
#include "haif/env/environment.hpp"
#include "haif/env/maze.hpp"
#include "haif/models/place_frame.hpp"
#include "haif/training/behaviour.hpp"
#include "haif/training/place_evaluation.hpp"

namespace haif::training {
namespace {

nlohmann::json mean_or_null(double sum, std::int64_t count) { return count > 0 ? nlohmann::json(sum / static_cast<double>(count)) : nlohmann::json(); }

void walk_place(models::PlaceModel& model, const env::Maze& maze, const PlaceEvalConfig& config, Rng& rng, PlaceWalkGains& gains) {
  env::Environment environment(maze);
  environment.reset();
  auto behaviour = make_behaviour(BehaviourKind::PlaceWalk, config.forward_probability);
  const env::Pose origin = environment.ground_truth().pose;
  const models::Place prior = model.new_place();
  models::Place place = model.new_place();
  std::map<std::tuple<int, int, int>, int> fused;
  for (int t = 0; t < config.views; ++t) {
    if (t > 0) environment.step(behaviour->next(environment, rng));
    const env::Pose world = environment.ground_truth().pose;
    const env::Pose local = models::to_place_frame(origin, world);
    const env::Observation& obs = environment.observation();
    if (t > 0) {
      const models::PlaceEvaluation now = model.evaluate(place, {local});
      const models::PlaceEvaluation fresh = model.evaluate(prior, {local});
      GainSums& sums = maze.room_at(world.x, world.y) >= 0 ? gains.room : gains.corridor;
      sums.add(fused[{world.x, world.y, world.dir}], view_error(now.views.data(), obs.rgb.data()), now.info_gain[0], now.precision_gain[0]);
      sums.prior_kl_gain += fresh.info_gain[0];
      sums.prior_precision_gain += fresh.precision_gain[0];
    }
    model.add_view(place, obs.rgb.data(), local);
    ++fused[{world.x, world.y, world.dir}];
  }
  ++gains.walks;
}

}  // namespace

void GainSums::add(int seen, double view_error, double kl, double precision) {
  const auto b = static_cast<std::size_t>(std::min(seen, kSeenBuckets - 1));
  error[b] += view_error;
  kl_gain[b] += kl;
  precision_gain[b] += precision;
  ++samples[b];
}

std::int64_t GainSums::poses() const {
  std::int64_t n = 0;
  for (std::int64_t k : samples) n += k;
  return n;
}

nlohmann::json GainSums::to_json() const {
  nlohmann::json e = nlohmann::json::array(), kl = nlohmann::json::array(), p = nlohmann::json::array(), n = nlohmann::json::array();
  for (std::size_t b = 0; b < kSeenBuckets; ++b) {
    e.push_back(mean_or_null(error[b], samples[b]));
    kl.push_back(mean_or_null(kl_gain[b], samples[b]));
    p.push_back(mean_or_null(precision_gain[b], samples[b]));
    n.push_back(samples[b]);
  }
  return {{"view_error", e}, {"kl_gain", kl}, {"precision_gain", p}, {"samples", n},
          {"prior_kl_gain", mean_or_null(prior_kl_gain, poses())}, {"prior_precision_gain", mean_or_null(prior_precision_gain, poses())}};
}

nlohmann::json PlaceWalkGains::to_json() const {
  return {{"walks", walks}, {"by_times_fused_before", "0, 1, 2, 3 or more"}, {"room", room.to_json()}, {"corridor", corridor.to_json()}};
}

PlaceWalkGains evaluate_place_walks(models::PlaceModel& model, const PlaceEvalConfig& config, ProgressBar& bar) {
  PlaceWalkGains gains;
  for (int w : config.room_widths) {
    for (int m = 0; m < config.mazes; ++m) {
      const env::Maze maze = place_eval_maze(config, w, config.first_maze_seed + static_cast<std::uint64_t>(m));
      for (int run = 0; run < config.runs; ++run) {
        Rng rng(derive_seed(config.seed ^ 0x9a7e, static_cast<std::uint64_t>(w) << 40 | static_cast<std::uint64_t>(m) << 16 | static_cast<std::uint64_t>(run)));
        walk_place(model, maze, config, rng, gains);
        bar.advance();
      }
    }
  }
  return gains;
}

}  // namespace haif::training
