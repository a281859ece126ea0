#include "candidates.hpp"

#include <set>

namespace haif::active {

const char* kind_name(CandidateKind kind) { return kind == CandidateKind::Local ? "local" : "route"; }

Candidate make_candidate(const env::Pose& start, Policy actions, CandidateKind kind) {
  Candidate c;
  c.poses = policy_poses(start, actions);
  c.actions = std::move(actions);
  c.kind = kind;
  return c;
}

Truncation truncate_policy(const Policy& policy, int keep, const std::function<bool(int, int)>& wall_shown, const env::Pose& start, bool collided) {
  // A wall the views have already shown is not a prediction: no policy walks into it.
  env::Pose walker = start;
  for (int t = 0; t < keep; ++t) {
    const env::Action a = policy[static_cast<std::size_t>(t)];
    const env::Pose next = advance(walker, a);
    if (a == env::Action::Forward && wall_shown(next.x, next.y)) {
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
  if (imagine) {
    im = scene.ego.imagine(policies, want_views);
    scene.world.imagined(pose, policies, im);
  }
  const World& world = scene.world;
  const auto wall_shown = [&world](int x, int y) { return world.wall_shown(x, y); };
  std::vector<Candidate> out;
  std::set<Policy> seen;
  for (std::size_t k = 0; k < policies.size(); ++k) {
    const int length = static_cast<int>(policies[k].size());
    const int keep = config.collision_check ? im.first_collision(static_cast<int>(k), length, static_cast<float>(config.collision_threshold)) : length;
    Truncation t = truncate_policy(policies[k], keep, wall_shown, pose, collided);
    if (t.actions.empty() || !seen.insert(t.actions).second) continue;
    Candidate c = make_candidate(pose, std::move(t.actions), CandidateKind::Local);
    if (imagine) {
      const EgoTerms ego = egocentric_terms(im, static_cast<int>(k), t.imagined, scene.preference);
      c.terms.ego_gain = ego.gain;
      c.terms.ego_preference = ego.preference;
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<Candidate> route_candidates(const World& world, const env::Pose& pose, int count) {
  std::vector<Candidate> out;
  for (Policy& route : world.exploration_routes(pose, count)) out.push_back(make_candidate(pose, std::move(route), CandidateKind::Route));
  return out;
}

}  // namespace haif::active
