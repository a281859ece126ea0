#include "haif/cogmap/cognitive_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "haif/core/error.hpp"

namespace haif::cogmap {
namespace {

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

// Door poses face out of the place: an entry pose is turned around.
Pose2 entry_to_door(const Pose2& entry) { return {entry.x, entry.y, wrap_angle(entry.theta + kPi)}; }

}  // namespace

CognitiveMap::CognitiveMap(const CognitiveMapConfig& config)
    : config_(config), pose_cells_(config.pose_cells), view_cells_(config.view_cells), map_(config.experiences) {
  config_.view_cells.validate("cognitive_map.view_cells");
  config_.experiences.validate("cognitive_map.experiences");
  config_.planner.validate("cognitive_map.planner");
  peak_ = pose_cells_.decode();
}

Pose2 CognitiveMap::global_pose() const { return current_ >= 0 ? compose(map_.experience(current_).pose, offset_) : offset_; }

StepResult CognitiveMap::on_step(const Pose2& odometry, const PlaceObservation* place) {
  // Bad input is refused before anything changes, so a caught error leaves the map intact.
  auto finite = [](const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); };
  if (!finite(odometry)) throw Error("cognitive map: odometry is not finite");
  if (place != nullptr) {
    view_cells_.check_dimension(place->descriptor);
    if (place->local_pose && !finite(*place->local_pose)) throw Error("cognitive map: local pose is not finite");
  }
  StepResult result;
  ++step_;
  const Pose2 delta = odometry_ ? relative(*odometry_, odometry) : Pose2{};
  odometry_ = odometry;
  offset_ = compose(offset_, delta);

  // Pose cells: last step's view injection, the attractor dynamics, then this step's motion.
  if (active_view_ >= 0) {
    pose_cells_.inject(view_cells_.cell(active_view_).pose_cell,
                       view_cells_.injection(active_view_, config_.pose_cells.inject_energy));
  }
  pose_cells_.update_dynamics();
  pose_cells_.path_integrate(delta.x, delta.y, delta.theta);
  peak_ = pose_cells_.decode();

  view_cells_.decay_all();
  active_view_ = -1;
  if (place != nullptr) {
    active_view_ = digest_place(*place, result);
  } else if (in_place_) {
    leave_place(result);
  }
  map_.relax(config_.experiences.relax_loops);
  result.experience = current_;
  return result;
}

void CognitiveMap::leave_place(StepResult& result) {
  in_place_ = false;
  exit_door_.reset();
  if (current_ >= 0 && last_local_) {
    exit_door_ = *last_local_;
    if (config_.experiences.auto_doors) map_.add_door(current_, *last_local_);
  }
  last_local_.reset();
  result.events |= kLeftPlace;
}

int CognitiveMap::create_view(const std::vector<float>& descriptor, int experience) {
  const int view = view_cells_.create(descriptor, peak_);
  view_cells_.add_experience(view, experience);
  map_.experience(experience).view_cells.push_back(view);
  return view;
}

int CognitiveMap::digest_place(const PlaceObservation& place, StepResult& result) {
  const ExperienceConfig& cfg = config_.experiences;
  const Pose2 estimate = global_pose();
  const Pose2 origin = place.local_pose ? compose(estimate, inverse(*place.local_pose)) : estimate;
  const bool entering = !in_place_;
  in_place_ = true;
  last_local_ = place.local_pose;
  const std::optional<ViewMatch> match = view_cells_.match(place.descriptor);

  if (map_.size() == 0) {
    const int e = map_.create(origin, peak_, -1);
    arrive(e, origin, estimate, place, false, result);
    result.events |= kNewPlace;
    return create_view(place.descriptor, e);
  }

  if (match && current_ >= 0 && contains(map_.experience(current_).view_cells, match->cell) &&
      distance_xy(origin, map_.experience(current_).pose) <= cfg.match_distance) {
    view_cells_.activate(match->cell, place.descriptor);
    if (entering) arrive(current_, origin, estimate, place, false, result);
    return match->cell;
  }

  if (!match) return digest_unknown_look(place, origin, estimate, entering, result);
  return digest_look_of_another_place(place, match->cell, origin, estimate, entering, result);
}

int CognitiveMap::digest_unknown_look(const PlaceObservation& place, const Pose2& origin, const Pose2& estimate, bool entering, StepResult& result) {
  const ExperienceConfig& cfg = config_.experiences;
  // Not moved since the current place was made (pose cells) or close to a known place: it is
  // that place seen differently; else a new place.
  if (current_ >= 0 && !entering && pose_cells_.distance_xy(peak_, map_.experience(current_).pose_cell) <= cfg.pc_gate_distance) {
    return create_view(place.descriptor, current_);
  }
  const int near = map_.nearest(origin);
  if (near >= 0 && distance_xy(origin, map_.experience(near).pose) <= cfg.new_place_distance) {
    const int view = create_view(place.descriptor, near);
    if (near != current_ || entering) arrive(near, origin, estimate, place, true, result);
    return view;
  }
  const int e = map_.create(origin, peak_, -1);
  arrive(e, origin, estimate, place, true, result);
  result.events |= kNewPlace;
  return create_view(place.descriptor, e);
}

int CognitiveMap::digest_look_of_another_place(const PlaceObservation& place, int cell, const Pose2& origin, const Pose2& estimate, bool entering,
                                               StepResult& result) {
  const ExperienceConfig& cfg = config_.experiences;
  view_cells_.activate(cell, place.descriptor);
  const std::vector<int>& candidates = view_cells_.cell(cell).experiences;
  const int near = map_.nearest(origin, &candidates);
  if (distance_xy(origin, map_.experience(near).pose) <= cfg.match_distance && !lost_) {
    arrive(near, origin, estimate, place, true, result);
    return cell;
  }
  // Too far from every place with this look: either a look-alike place (aliasing) or broken
  // odometry. Broken odometry shows as a look that changed without the agent leaving the place
  // (places are walked apart, never adjacent), as odometry that puts the agent on top of a
  // place that looks different, or as the caller's word.
  const int other = map_.nearest(origin);
  const bool conflict =
      lost_ || current_ < 0 || !entering ||
      (!contains(candidates, other) && distance_xy(origin, map_.experience(other).pose) <= cfg.conflict_distance);
  if (conflict) {
    relocalise(near, estimate, place, result);
    return cell;
  }
  const int e = map_.create(origin, peak_, cell);
  view_cells_.add_experience(cell, e);
  arrive(e, origin, estimate, place, true, result);
  result.events |= kNewPlace;
  return cell;
}

void CognitiveMap::arrive(int e, const Pose2& estimated_origin, const Pose2& estimate, const PlaceObservation& place, bool link,
                          StepResult& result) {
  const ExperienceConfig& cfg = config_.experiences;
  const int previous = current_;
  if (link && previous >= 0 && previous != e) {
    const bool existed = map_.experience(e).visits > 0;
    const Pose2 measured = relative(map_.experience(previous).pose, estimated_origin);
    std::optional<Pose2> entry;
    if (cfg.auto_doors && place.local_pose) entry = entry_to_door(*place.local_pose);
    bool created = false;
    map_.traverse(previous, e, measured, cfg.auto_doors ? exit_door_ : std::nullopt, entry, created);
    if (created) result.events |= kNewLink;
    if (created && existed) result.events |= kLoopClosed;
  }
  if (cfg.auto_doors && place.local_pose) map_.add_door(e, entry_to_door(*place.local_pose));
  Experience& exp = map_.experience(e);
  current_ = e;
  ++exp.visits;
  exp.last_visit = step_;
  // The place's own frame is trusted over odometry on arrival: drift goes into the link, where
  // relaxation spreads it, not into the agent's pose.
  offset_ = place.local_pose ? *place.local_pose : Pose2{0.0, 0.0, wrap_angle(estimate.theta - exp.pose.theta)};
  exit_door_.reset();
  result.events |= kEnteredPlace;
}

void CognitiveMap::relocalise(int e, const Pose2& estimate, const PlaceObservation& place, StepResult& result) {
  // No link: the odometry between the old place and this one is what went wrong.
  exit_door_.reset();
  arrive(e, map_.experience(e).pose, estimate, place, false, result);
  pose_cells_.reset(map_.experience(e).pose_cell);
  peak_ = pose_cells_.decode();
  lost_ = false;
  result.events |= kRelocalised;
}

void CognitiveMap::remember_observation(const std::string& tag) {
  if (current_ < 0) return;
  auto& tags = map_.experience(current_).observations;
  if (std::find(tags.begin(), tags.end(), tag) == tags.end()) tags.push_back(tag);
}

void CognitiveMap::add_door(const Pose2& local_door) {
  if (current_ >= 0) map_.add_door(current_, local_door);
}

std::vector<DoorNeighbour> CognitiveMap::places_through_door(const Pose2& local_door) const {
  std::vector<DoorNeighbour> out;
  if (current_ < 0) return out;
  const double tolerance = config_.experiences.door_match_distance;
  for (int l : map_.experience(current_).links) {
    const Link& link = map_.link(l);
    const std::optional<Pose2>& mine = link.a == current_ ? link.door_a : link.door_b;
    const std::optional<Pose2>& theirs = link.a == current_ ? link.door_b : link.door_a;
    if (mine && distance_xy(*mine, local_door) <= tolerance) out.push_back({link.other(current_), theirs, true});
  }
  if (!out.empty()) return out;
  // No crossing recorded at this door: the reference's guess (§5.7), linked places in the
  // half-plane the door faces, farthest first.
  const Pose2 door = compose(map_.experience(current_).pose, local_door);
  std::vector<std::pair<double, int>> guesses;
  for (int n : map_.neighbours(current_)) {
    const Pose2& p = map_.experience(n).pose;
    const double bearing = std::atan2(p.y - door.y, p.x - door.x);
    if (std::fabs(wrap_angle(door.theta - bearing)) < kPi / 2)
      guesses.push_back({-distance_xy(map_.experience(current_).pose, p), n});
  }
  std::sort(guesses.begin(), guesses.end());
  for (const auto& g : guesses) out.push_back({g.second, std::nullopt, false});
  return out;
}

int CognitiveMap::least_recently_visited_neighbour() const {
  if (current_ < 0) return -1;
  int best = -1;
  long long oldest = std::numeric_limits<long long>::max();
  for (int n : map_.neighbours(current_)) {
    if (map_.experience(n).last_visit < oldest) {
      oldest = map_.experience(n).last_visit;
      best = n;
    }
  }
  return best;
}

std::vector<int> CognitiveMap::places_with_observation(const std::string& tag) const {
  std::vector<int> out;
  for (const Experience& e : map_.experiences()) {
    if (std::find(e.observations.begin(), e.observations.end(), tag) != e.observations.end()) out.push_back(e.id);
  }
  return out;
}

Route CognitiveMap::route_to(int place) const {
  if (current_ < 0) return {};
  return map_.dijkstra(current_, place, config_.planner);
}

bool CognitiveMap::close_link(int a, int b) {
  if (a < 0 || b < 0 || a >= map_.size() || b >= map_.size() || a == b) return false;
  return map_.close_link(a, b);
}

}  // namespace haif::cogmap
