#include "predicted_floor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <tuple>

#include "haif/env/view.hpp"

namespace haif::active {
namespace {

// Each world cell of the view cells set in `visible` (bit EgoView::index), for a view from `pose`.
template <class OnCell>
void for_each_view_cell(const env::Pose& pose, std::uint64_t visible, OnCell&& on_cell) {
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) {
      if ((visible >> env::EgoView::index(i, j)) & 1U) on_cell(env::view_to_world(pose, i, j));
    }
  }
}

}  // namespace

void PredictedFloor::note(const env::Pose& start, const std::vector<Policy>& policies, const models::Imagination& imagination, float threshold) {
  note_imagined(start, policies, imagination, threshold, false);
}

void PredictedFloor::note_probes(const env::Pose& start, const std::vector<Policy>& probes, const models::Imagination& imagination, float threshold) {
  note_imagined(start, probes, imagination, threshold, true);
}

void PredictedFloor::note_imagined(const env::Pose& start, const std::vector<Policy>& policies, const models::Imagination& imagination,
                                   float threshold, bool keep_probes) {
  for (std::size_t k = 0; k < policies.size(); ++k) {
    env::Pose walker = start;
    const Policy& policy = policies[k];
    for (std::size_t t = 0; t < policy.size() && static_cast<int>(t) < imagination.steps; ++t) {
      const env::Pose next = advance(walker, policy[t]);
      const float collision = imagination.collision(static_cast<int>(k), static_cast<int>(t));
      const bool collides = collision > threshold;
      if (policy[t] == env::Action::Forward) {
        // Turns count: a cell predicted while facing it was in view, one predicted round a turn
        // was not.
        const int distance = static_cast<int>(t) + 1;
        const std::pair<int, int> cell{next.x, next.y};
        Evidence& e = predicted_.try_emplace(cell, Evidence{!collides, distance, collision}).first->second;
        if (distance <= e.distance) e.floor = !collides, e.distance = distance, e.collision = collision;
        if (keep_probes && distance <= kProbeDistance) {
          e.probes[static_cast<std::size_t>(e.next_probe)] = collision;
          e.next_probe = (e.next_probe + 1) % kProbesKept;
          e.probes_kept = std::min(e.probes_kept + 1, kProbesKept);
        }
      }
      if (collides) break;
      walker = next;
    }
  }
}

void PredictedFloor::bumped(const env::Pose& pose) {
  const env::Pose ahead = advance(pose, env::Action::Forward);
  Evidence bump{false, 0, 1.0F};
  bump.probes[0] = 1.0F, bump.probes_kept = 1, bump.next_probe = 1;
  predicted_[{ahead.x, ahead.y}] = bump;
  bumped_.insert({ahead.x, ahead.y});
}

void PredictedFloor::look(const env::Pose& pose) {
  if (!view_reach_) return;
  for_each_view_cell(pose, visible_from(pose, true), [this](env::Vec2 c) { shown_.insert({c.x, c.y}); });
  for_each_view_cell(pose, visible_from(pose, false), [this](env::Vec2 c) { seen_over_floor_.insert({c.x, c.y}); });
}

std::uint64_t PredictedFloor::visible_from(const env::Pose& pose, bool through_unknown) const {
  std::uint64_t transparent = 0;
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) {
      const env::Vec2 cell = env::view_to_world(pose, i, j);
      if (through_unknown ? !known_blocked(cell.x, cell.y) : floor(cell.x, cell.y)) transparent |= std::uint64_t{1} << env::EgoView::index(i, j);
    }
  }
  return env::visible_view_cells(transparent);
}

double PredictedFloor::view_gain(const std::vector<env::Pose>& poses) const {
  std::set<std::pair<int, int>> revealed;
  for (const env::Pose& p : poses) {
    for_each_view_cell(p, visible_from(p, true), [&](env::Vec2 w) {
      if (shown_.count({w.x, w.y}) == 0) revealed.insert({w.x, w.y});
    });
  }
  return static_cast<double>(revealed.size()) / static_cast<double>(std::max<std::size_t>(poses.size(), 1));
}

bool PredictedFloor::reached(int x, int y) const {
  if (seen_over_floor_.count({x, y}) > 0) return true;
  for (int dx = -reach_; dx <= reach_; ++dx) {
    for (int dy = -reach_; dy <= reach_; ++dy) {
      if (visited(x + dx, y + dy)) return true;
    }
  }
  return false;
}

bool PredictedFloor::known_blocked(int x, int y) const {
  if (bumped_.count({x, y}) > 0) return true;
  if (visited(x, y)) return false;
  const auto it = predicted_.find({x, y});
  return it != predicted_.end() && !it->second.floor;
}

bool PredictedFloor::floor(int x, int y) const {
  if (bumped_.count({x, y}) > 0) return false;
  if (visited(x, y)) return true;
  const auto it = predicted_.find({x, y});
  return it != predicted_.end() && it->second.floor;
}

bool PredictedFloor::room_floor(int x, int y) const {
  if (visited(x, y)) return true;
  const auto it = predicted_.find({x, y});
  if (it == predicted_.end()) return false;
  const Evidence& e = it->second;
  if (e.probes_kept == 0) return e.collision < room_threshold_;
  float sum = 0.0F;
  for (int k = 0; k < e.probes_kept; ++k) sum += e.probes[static_cast<std::size_t>(k)];
  return sum / static_cast<float>(e.probes_kept) < room_threshold_;
}

template <class Target, class Enterable>
std::optional<Policy> PredictedFloor::plan(const env::Pose& from, Target&& is_target, Enterable&& enterable) const {
  // Every action costs one step, as in the environment.
  const auto key = [](const env::Pose& p) { return std::make_tuple(p.x, p.y, p.dir); };
  std::map<std::tuple<int, int, int>, std::pair<std::tuple<int, int, int>, env::Action>> parent;
  std::deque<env::Pose> queue{from};
  parent[key(from)] = {key(from), env::Action::NoOp};
  while (!queue.empty()) {
    const env::Pose p = queue.front();
    queue.pop_front();
    if (is_target(p)) {
      Policy actions;
      for (auto k = key(p); k != key(from); k = parent.at(k).first) actions.push_back(parent.at(k).second);
      return Policy(actions.rbegin(), actions.rend());
    }
    for (const env::Action a : {env::Action::Forward, env::Action::TurnLeft, env::Action::TurnRight}) {
      const env::Pose q = advance(p, a);
      if (a == env::Action::Forward && !floor(q.x, q.y) && !enterable(q.x, q.y)) continue;
      if (!parent.emplace(key(q), std::make_pair(key(p), a)).second) continue;
      queue.push_back(q);
    }
  }
  return std::nullopt;
}

std::vector<Policy> PredictedFloor::routes_to_unvisited(const env::Pose& from, int count) const {
  std::vector<Policy> out;
  std::vector<std::pair<int, int>> targets;
  for (int k = 0; k < count; ++k) {
    const auto is_target = [&](const env::Pose& p) {
      if (!unvisited_floor(p.x, p.y)) return false;
      for (const auto& [tx, ty] : targets) {
        if (std::abs(tx - p.x) + std::abs(ty - p.y) <= 2) return false;
      }
      return true;
    };
    std::optional<Policy> route = plan(from, is_target, [](int, int) { return false; });
    if (!route || route->empty()) break;
    const env::Pose end = policy_poses(from, *route).back();
    targets.push_back({end.x, end.y});
    out.push_back(std::move(*route));
  }
  return out;
}

std::optional<Policy> PredictedFloor::route_to(const env::Pose& from, int x, int y) const {
  const auto is_target = [x, y](const env::Pose& p) { return p.x == x && p.y == y; };
  return plan(from, is_target, [x, y](int cx, int cy) { return cx == x && cy == y; });
}

}  // namespace haif::active
