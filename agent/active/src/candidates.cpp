#include "candidates.hpp"

#include <cstdlib>
#include <set>

#include "frontier.hpp"

namespace haif::active {

const char* kind_name(CandidateKind kind) { return kind == CandidateKind::Local ? "local" : "route"; }

Truncation truncate_policy(const Policy& policy, int keep, const baselines::LocalMap& map, const env::Pose& start, bool collided) {
  // A wall the views have already shown is not a prediction: no policy walks into it.
  env::Pose walker = start;
  for (int t = 0; t < keep; ++t) {
    const env::Action a = policy[static_cast<std::size_t>(t)];
    const env::Pose next = advance(walker, a);
    if (a == env::Action::Forward && map.at(next.x, next.y) == baselines::Occupancy::Blocked) {
      keep = t;
      break;
    }
    walker = next;
  }
  Truncation out{Policy(policy.begin(), policy.begin() + keep), keep};
  // A real collision always invalidates the plan: the wall is in front now.
  if (collided && !out.actions.empty() && out.actions.front() == env::Action::Forward) out.actions.clear();
  while (!out.actions.empty() && out.actions.back() != env::Action::Forward) out.actions.pop_back();
  return out;
}

std::vector<Candidate> local_candidates(const LocalPolicyScene& scene, const env::Pose& pose, int lookahead, bool collided) {
  const AgentConfig& config = scene.config;
  const std::vector<Policy> policies = l_shaped_policies(lookahead, config.backward_quadrants);
  const bool want_views = config.w_ego_preference > 0.0 && scene.seek_goal;
  const bool imagine = config.collision_check || config.w_ego_gain > 0.0 || want_views;
  models::Imagination im;
  if (imagine) im = scene.ego.imagine(policies, want_views);
  if (imagine && scene.floor != nullptr) scene.floor->note(pose, policies, im, static_cast<float>(config.collision_threshold));
  std::vector<Candidate> out;
  std::set<Policy> seen;
  for (std::size_t k = 0; k < policies.size(); ++k) {
    const int length = static_cast<int>(policies[k].size());
    const int keep = config.collision_check ? im.first_collision(static_cast<int>(k), length, static_cast<float>(config.collision_threshold)) : length;
    Truncation t = truncate_policy(policies[k], keep, scene.map, pose, collided);
    if (t.actions.empty() || !seen.insert(t.actions).second) continue;
    Candidate c;
    c.actions = std::move(t.actions);
    if (imagine) {
      const EgoTerms ego = egocentric_terms(im, static_cast<int>(k), t.imagined, scene.preference);
      c.terms.ego_gain = ego.gain;
      c.terms.ego_preference = ego.preference;
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<Candidate> route_candidates(const baselines::LocalMap& map, const env::Pose& pose, int count) {
  std::vector<Candidate> out;
  std::vector<env::Vec2> targets;
  for (int k = 0; k < count; ++k) {
    const auto path = map.plan(pose, [&](const env::Pose& p) {
      if (p == pose) return false;
      for (const env::Vec2& t : targets) {
        if (std::abs(t.x - p.x) + std::abs(t.y - p.y) <= 2) return false;
      }
      return cells_revealed_from(map, p) > 0;
    });
    if (!path) break;
    const env::Pose end = policy_poses(pose, *path).back();
    targets.push_back({end.x, end.y});
    Candidate c;
    c.actions = *path;
    c.kind = CandidateKind::Route;
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<Candidate> route_candidates(const PredictedFloor& floor, const env::Pose& pose, int count) {
  std::vector<Candidate> out;
  for (Policy& route : floor.routes_to_unvisited(pose, count)) {
    Candidate c;
    c.actions = std::move(route);
    c.kind = CandidateKind::Route;
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace haif::active
