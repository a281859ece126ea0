#include "relocation/map_relocation.hpp"

#include <map>

namespace haif::active {

void MapRelocation::begin(const RelocationScene& scene, const LostView& view) {
  std::vector<env::Vec2> cells;
  for (const auto& [x, y] : scene.free_cells) cells.push_back({x, y});
  std::vector<Hypothesis> hypotheses;
  std::map<int, std::vector<env::Pose>> asked;  // place -> local poses, asked in one batch
  const MapMatcher m = matcher(scene, relocation_);
  for (const env::Pose& p : m.consistent_poses(view.objects, view.colours, cells, relocation_.margin, relocation_.max_candidates)) {
    const int place = scene.place_of(p);
    if (place < 0) {
      Hypothesis h;
      h.kind = HypothesisKind::NewPlaceInMap;
      h.pose = p;
      h.summed_error = config_.boundary_error;
      hypotheses.push_back(h);
    } else {
      asked[place].push_back(scene.places.local(place, p));
    }
  }
  // The place model only orders each place's poses; the map evidence alone prunes them.
  for (const auto& [place, poses] : asked) {
    const models::Place& belief = scene.places.place(place).belief;
    add_remembered(hypotheses, place, scene.places.model().best_matching_poses(belief, view.rgb, poses, static_cast<int>(poses.size())));
  }
  hypotheses_.start(std::move(hypotheses), Hypotheses::Pruning::ByMapEvidence, config_.boundary_error);
  plan_.clear();
  viewed_.clear();
  bumps_.clear();
}

void MapRelocation::bumped(const RelocationScene& scene) {
  plan_.clear();
  if (relocation_.map_evidence <= 0.0 || !hypotheses_.active()) return;
  hypotheses_.add_evidence([&](const Hypothesis& h) {
    if (!h.in_map()) return 0.0;
    const env::Pose ahead = advance(h.map_pose(scene.places), env::Action::Forward);
    const baselines::Occupancy o = scene.map.at(ahead.x, ahead.y);
    return o == baselines::Occupancy::Free || o == baselines::Occupancy::Goal ? relocation_.map_evidence : 0.0;
  });
}

std::pair<Policy, double> MapRelocation::separating_policy(const MapMatcher& matcher, const std::vector<env::Pose>& poses,
                                                          const env::Pose& here) const {
  double best = 0.0;
  Policy chosen;
  for (const Policy& p : l_shaped_policies(relocation_.lookahead, true)) {
    // What the agent's own motion has shown since the move is the same under every pose.
    std::vector<MapMatcher::KnownStep> known(p.size());
    env::Pose walked = here;
    for (std::size_t t = 0; t < p.size(); ++t) {
      known[t].bumps = p[t] == env::Action::Forward && bumps_.count(key(walked)) > 0;
      if (!known[t].bumps) walked = advance(walked, p[t]);
      known[t].seen = viewed_.count(key(walked)) > 0;
    }
    const double s = matcher.separation(poses, p, known);
    if (s > best + 1e-12) best = s, chosen = p;
  }
  return {chosen, best};
}

std::optional<DoubtAction> MapRelocation::next_action(const RelocationScene& scene, const LostView& view) {
  const env::Pose here{view.odometry.x, view.odometry.y, view.odometry.heading};
  viewed_.insert(key(here));
  if (view.collided) bumps_.insert(key(here));
  std::vector<env::Pose> poses;
  for (const Hypothesis& h : hypotheses_.all()) {
    if (h.in_map()) poses.push_back(h.map_pose(scene.places));
  }
  if (poses.size() < 2 || hypotheses_.steps() >= relocation_.max_steps) return std::nullopt;
  DoubtAction out;
  if (plan_.empty() || plan_hypotheses_ != poses.size()) {
    auto [policy, separation] = separating_policy(matcher(scene, relocation_), poses, here);
    if (policy.empty()) return std::nullopt;
    plan_ = std::move(policy);
    plan_hypotheses_ = poses.size();
    out.separation = separation;
  }
  out.action = plan_.front();
  plan_.erase(plan_.begin());
  out.plan = plan_;
  return out;
}

}  // namespace haif::active
