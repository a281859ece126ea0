#include "places.hpp"

#include <algorithm>
#include <cmath>

#include "haif/models/place_frame.hpp"
#include "policies.hpp"

namespace haif::active {
namespace {

constexpr int kDoubtHypotheses = 6;    // hypotheses whose predictions G_doubt compares
constexpr double kNegligible = 1e-3;   // hypotheses below this probability are pruned

double mse(const float* a, const float* b, std::size_t n) {
  double s = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double d = static_cast<double>(a[k]) - b[k];
    s += d * d;
  }
  return s / static_cast<double>(n);
}

}  // namespace

env::Pose Places::local(int place, const env::Pose& map_pose) const { return models::to_place_frame(this->place(place).origin, map_pose); }
env::Pose Places::map_pose(int place, const env::Pose& local) const { return models::from_place_frame(this->place(place).origin, local); }

int Places::owner(int x, int y) const {
  const auto it = owners_.find({x, y});
  return it == owners_.end() ? -1 : it->second;
}

int Places::create(const env::Pose& map_pose, int step) {
  PlaceRecord record;
  record.belief = model_.new_place();
  record.origin = map_pose;
  record.created_step = step;
  places_.push_back(std::move(record));
  return static_cast<int>(places_.size()) - 1;
}

void Places::claim(int place, const env::Pose& map_pose) {
  if (owners_.emplace(std::make_pair(map_pose.x, map_pose.y), place).second) ++places_[static_cast<std::size_t>(place)].cells;
}

PlaceUpdate Places::observe(const std::uint8_t* rgb, const env::Pose& map_pose, int step, int region_claimant, bool came_through_door) {
  PlaceUpdate u;
  if (current_ < 0) {
    current_ = create(map_pose, step);
    u.created = true;
  } else {
    PlaceRecord& here = place(current_);
    u.error = model_.prediction_error(here.belief, rgb, local(current_, map_pose));
    // Hypotheses: the remembered place that claims this region (odometry is trusted here) and a
    // new place. Memory wins where it predicts the view better than the place being left, or well
    // in absolute terms (a room seen through a door is predicted well by both); a new
    // place begins only in a region no place has claimed, so a room is never split in two.
    const int claimant = region_claimant >= 0 ? region_claimant : owner(map_pose.x, map_pose.y);
    // Rooms that look alike (an aliased maze) surprise nobody: a door crossed into a region nobody
    // claims is a boundary too.
    const bool surprised = (u.error > config_.boundary_error || (config_.door_boundary && came_through_door && claimant < 0)) &&
                           here.belief.views() >= config_.min_place_views;
    const auto try_memory = [&] {
      const double e = model_.prediction_error(place(claimant).belief, rgb, local(claimant, map_pose));
      if (e < u.error || e < config_.recognition_error) {
        current_ = claimant;
        u.recognised = true;
      }
    };
    if (surprised) {
      u.boundary = true;
      if (!config_.remembered_places || claimant < 0) {
        current_ = create(map_pose, step);
        u.created = true;
      } else if (claimant != current_) {
        try_memory();
      }
    } else if (config_.remembered_places && claimant >= 0 && claimant != current_) {
      // A view seen through a door is often predicted well by the room it was seen from: entering
      // a remembered room need not surprise, so its claim is tested on every step spent there.
      try_memory();
    }
  }
  model_.add_view(place(current_).belief, rgb, local(current_, map_pose));
  claim(current_, map_pose);
  u.place = current_;
  return u;
}

void Places::begin_doubt(const std::uint8_t* rgb, const std::vector<env::Vec2>& candidate_cells) {
  lost_ = true;
  prune_by_map_ = false;
  doubt_steps_ = 0;
  hypotheses_.clear();
  for (int p = 0; p < size(); ++p) {
    std::vector<env::Pose> candidates;
    for (const env::Vec2& c : candidate_cells) {
      // A place is asked only about the cells near those it was lived in.
      bool near = false;
      for (int dx = -2; dx <= 2 && !near; ++dx)
        for (int dy = -2; dy <= 2 && !near; ++dy) near = owner(c.x + dx, c.y + dy) == p;
      if (!near) continue;
      for (int dir = 0; dir < 4; ++dir) candidates.push_back(local(p, env::Pose{c.x, c.y, dir}));
    }
    if (candidates.empty()) continue;
    for (const models::PoseMatch& m : model_.best_matching_poses(place(p).belief, rgb, candidates, config_.doubt_poses_per_place)) {
      hypotheses_.push_back({p, m.pose, false, m.error, 0.0, 0.0});
    }
  }
  hypotheses_.push_back({-1, env::Pose{}, false, config_.boundary_error, 0.0, 0.0});
  normalise();
}

void Places::begin_doubt_at(const std::uint8_t* rgb, const std::vector<std::pair<int, env::Pose>>& candidates) {
  lost_ = true;
  prune_by_map_ = true;
  doubt_steps_ = 0;
  hypotheses_.clear();
  std::map<int, std::vector<env::Pose>> asked;  // place -> local poses, asked in one batch
  for (const auto& [p, pose] : candidates) {
    if (p < 0) {
      hypotheses_.push_back({-1, pose, true, config_.boundary_error, 0.0, 0.0});
    } else {
      asked[p].push_back(local(p, pose));
    }
  }
  for (const auto& [p, poses] : asked) {
    for (const models::PoseMatch& m : model_.best_matching_poses(place(p).belief, rgb, poses, static_cast<int>(poses.size()))) {
      hypotheses_.push_back({p, m.pose, false, m.error, 0.0, 0.0});
    }
  }
  hypotheses_.push_back({-1, env::Pose{}, false, config_.boundary_error, 0.0, 0.0});
  normalise();
}

void Places::follow(env::Action executed, bool collided, const std::uint8_t* rgb) {
  ++doubt_steps_;
  for (Hypothesis& h : hypotheses_) {
    const bool moved = !(executed == env::Action::Forward && collided);
    if (h.place < 0) {
      if (h.in_map && moved) h.local = advance(h.local, executed);
      h.summed_error += config_.boundary_error;
      continue;
    }
    if (moved) h.local = advance(h.local, executed);
    h.summed_error += model_.prediction_error(place(h.place).belief, rgb, h.local);
  }
  normalise();
}

void Places::add_evidence(const std::function<double(const Hypothesis&)>& extra_error) {
  for (Hypothesis& h : hypotheses_) {
    const double e = extra_error(h);
    h.summed_error += e;
    h.map_score += e;
  }
  normalise();
}

void Places::normalise() {
  double best = 1e300;
  for (const Hypothesis& h : hypotheses_) best = std::min(best, h.summed_error);
  double total = 0.0;
  for (Hypothesis& h : hypotheses_) total += h.probability = std::exp(-(h.summed_error - best) / config_.doubt_temperature);
  for (Hypothesis& h : hypotheses_) h.probability /= total;
  // Pruning (REFERENCE.md §9): hypotheses that no longer matter cost predictions every step.
  // With candidates from the map, only the map's evidence prunes: the place model's errors make
  // it confident between look-alike rooms, and a pose dropped can never come back.
  if (prune_by_map_) {
    double least = 1e300;
    for (const Hypothesis& h : hypotheses_) least = std::min(least, h.map_score);
    hypotheses_.erase(std::remove_if(hypotheses_.begin(), hypotheses_.end(),
                                     [&](const Hypothesis& h) { return h.map_score > least + config_.relocation_margin; }),
                      hypotheses_.end());
    total = 0.0;
    for (const Hypothesis& h : hypotheses_) total += h.probability;
    for (Hypothesis& h : hypotheses_) h.probability /= total;
  } else {
    hypotheses_.erase(std::remove_if(hypotheses_.begin(), hypotheses_.end(), [](const Hypothesis& h) { return h.probability < kNegligible; }),
                      hypotheses_.end());
  }
  std::stable_sort(hypotheses_.begin(), hypotheses_.end(), [](const Hypothesis& a, const Hypothesis& b) { return a.probability > b.probability; });
}

std::optional<Places::Resolution> Places::try_resolve() {
  if (!lost_ || hypotheses_.empty()) return std::nullopt;
  const Hypothesis& best = hypotheses_.front();
  if (best.probability < config_.doubt_confidence && doubt_steps_ < config_.max_doubt_steps) return std::nullopt;
  return settle();
}

Places::Resolution Places::settle() {
  lost_ = false;
  Resolution r;
  if (hypotheses_.empty()) return r;  // nothing left to join: a new map
  const Hypothesis best = hypotheses_.front();
  r.place = best.place;
  r.in_map = best.in_map;
  if (best.place >= 0) {
    r.map_pose = map_pose(best.place, best.local);
    current_ = best.place;
  } else if (best.in_map) {
    r.map_pose = best.local;
    current_ = create(best.local, -1);  // begun while lost: no step of its own
  }
  hypotheses_.clear();
  return r;
}

double Places::doubt_free_energy(env::Action action) {
  // G_doubt: the action whose outcome the hypotheses disagree on most resolves the doubt fastest,
  // so G is minus the probability-weighted spread of their predicted views.
  std::vector<std::vector<float>> views;
  std::vector<double> weights;
  for (const Hypothesis& h : hypotheses_) {
    if (h.place < 0) continue;
    if (static_cast<int>(views.size()) == kDoubtHypotheses) break;
    views.push_back(model_.predict(place(h.place).belief, {advance(h.local, action)}));
    weights.push_back(h.probability);
  }
  if (views.size() < 2) return 0.0;
  const std::size_t n = views.front().size();
  double total = 0.0;
  for (double w : weights) total += w;
  std::vector<float> mean(n, 0.0f);
  for (std::size_t h = 0; h < views.size(); ++h)
    for (std::size_t k = 0; k < n; ++k) mean[k] += static_cast<float>(weights[h] / total) * views[h][k];
  double spread = 0.0;
  for (std::size_t h = 0; h < views.size(); ++h) spread += weights[h] / total * mse(views[h].data(), mean.data(), n);
  return -spread;
}

}  // namespace haif::active
