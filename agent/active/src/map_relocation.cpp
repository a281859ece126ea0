#include "map_relocation.hpp"

namespace haif::active {

void MapRelocation::begin(Places& places, const MapMatcher& matcher, const std::array<env::Object, 49>& objects, const std::uint8_t* rgb,
                          const std::vector<env::Vec2>& free_cells, const std::function<int(const env::Pose&)>& place_of) {
  std::vector<std::pair<int, env::Pose>> candidates;
  for (const env::Pose& p : matcher.consistent_poses(objects, rgb, free_cells, config_.relocation_margin, config_.relocation_hypotheses)) {
    candidates.emplace_back(place_of(p), p);
  }
  places.begin_doubt_at(rgb, candidates);
  plan_.clear();
  viewed_.clear();
  bumps_.clear();
}

void MapRelocation::bumped(Places& places, const baselines::LocalMap& map) {
  plan_.clear();
  if (config_.map_evidence <= 0.0 || !places.lost()) return;
  places.add_evidence([&](const Hypothesis& h) {
    if (h.place < 0 && !h.in_map) return 0.0;
    const env::Pose ahead = advance(places.hypothesis_map_pose(h), env::Action::Forward);
    const baselines::Occupancy o = map.at(ahead.x, ahead.y);
    return o == baselines::Occupancy::Free || o == baselines::Occupancy::Goal ? config_.map_evidence : 0.0;
  });
}

std::optional<env::Action> MapRelocation::next_action(const Places& places, const MapMatcher& matcher, const env::Odometry& odometry,
                                                      bool bumped, std::optional<double>* separation) {
  const env::Pose here{odometry.x, odometry.y, odometry.heading};
  viewed_.insert(key(here));
  if (bumped) bumps_.insert(key(here));
  std::vector<env::Pose> poses;
  for (const Hypothesis& h : places.hypotheses()) {
    if (h.place >= 0 || h.in_map) poses.push_back(places.hypothesis_map_pose(h));
  }
  if (poses.size() < 2 || places.doubt_steps() >= config_.max_doubt_steps) return std::nullopt;
  if (plan_.empty() || plan_hypotheses_ != poses.size()) {
    double best = 0.0;
    Policy chosen;
    for (const Policy& p : l_shaped_policies(config_.relocation_lookahead, true)) {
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
    if (chosen.empty()) return std::nullopt;
    plan_ = chosen;
    plan_hypotheses_ = poses.size();
    *separation = best;
  }
  const env::Action next = plan_.front();
  plan_.erase(plan_.begin());
  return next;
}

}  // namespace haif::active
