#include "haif/cogmap/experience_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "haif/core/error.hpp"

namespace haif::cogmap {

int ExperienceMap::create(const Pose2& pose, const PoseCellPoint& pose_cell, int view_cell) {
  Experience e;
  e.id = size();
  e.pose = pose;
  e.pose_cell = pose_cell;
  if (view_cell >= 0) e.view_cells.push_back(view_cell);
  experiences_.push_back(std::move(e));
  return experiences_.back().id;
}

std::optional<int> ExperienceMap::link_between(int a, int b) const {
  for (int l : experience(a).links) {
    if (links_[static_cast<std::size_t>(l)].other(a) == b) return l;
  }
  return std::nullopt;
}

int ExperienceMap::traverse(int a, int b, const Pose2& measured_delta, const std::optional<Pose2>& door_in_a,
                            const std::optional<Pose2>& door_in_b, bool& created) {
  if (a == b) throw Error("experience map: a link needs two different places, got " + std::to_string(a) + " twice");
  created = false;
  std::optional<int> existing = link_between(a, b);
  if (!existing) {
    Link link;
    link.id = static_cast<int>(links_.size());
    link.a = a;
    link.b = b;
    link.delta = measured_delta;
    links_.push_back(link);
    experience(a).links.push_back(link.id);
    experience(b).links.push_back(link.id);
    existing = link.id;
    created = true;
  }
  Link& link = links_[static_cast<std::size_t>(*existing)];
  link.closed = false;  // walked: open again
  ++link.traversals;
  link.confidence = 1.0 - std::pow(1.0 - config_.first_link_confidence, link.traversals);
  // The first recorded crossing names the door; later ones through the same door add nothing.
  const bool forward = link.a == a;
  std::optional<Pose2>& mine = forward ? link.door_a : link.door_b;
  std::optional<Pose2>& theirs = forward ? link.door_b : link.door_a;
  if (!mine && door_in_a) mine = door_in_a;
  if (!theirs && door_in_b) theirs = door_in_b;
  return *existing;
}

bool ExperienceMap::close_link(int a, int b) {
  const std::optional<int> l = link_between(a, b);
  if (!l) return false;
  links_[static_cast<std::size_t>(*l)].closed = true;
  return true;
}

void ExperienceMap::add_door(int e, const Pose2& door) {
  auto& doors = experience(e).doors;
  for (const Pose2& d : doors) {
    if (distance_xy(d, door) <= config_.door_match_distance) return;
  }
  doors.push_back(door);
}

int ExperienceMap::relax(int sweeps) {
  if (links_.empty()) return 0;
  const double cf = config_.relax_correction;
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    snapshot_.resize(experiences_.size());
    for (std::size_t i = 0; i < experiences_.size(); ++i) snapshot_[i] = experiences_[i].pose;
    for (const Link& link : links_) {
      Pose2& a = experiences_[static_cast<std::size_t>(link.a)].pose;
      Pose2& b = experiences_[static_cast<std::size_t>(link.b)].pose;
      const Pose2 expected = compose(a, link.delta);
      const double ex = expected.x - b.x, ey = expected.y - b.y;
      const double et = wrap_angle(expected.theta - b.theta);
      b.x += cf * ex;
      b.y += cf * ey;
      b.theta = wrap_angle(b.theta + cf * et);
      a.x -= cf * ex;
      a.y -= cf * ey;
      a.theta = wrap_angle(a.theta - cf * et);
    }
    // Once a sweep moves nothing the graph is at its fixed point (consistent, or its loops'
    // errors spread): the remaining sweeps would change nothing.
    double moved = 0.0;
    for (std::size_t i = 0; i < experiences_.size(); ++i) {
      const Pose2& p = experiences_[i].pose;
      moved = std::max({moved, std::fabs(p.x - snapshot_[i].x), std::fabs(p.y - snapshot_[i].y),
                        std::fabs(wrap_angle(p.theta - snapshot_[i].theta))});
    }
    if (moved < kRelaxTolerance) return sweep + 1;
  }
  return sweeps;
}

int ExperienceMap::nearest(const Pose2& p, const std::vector<int>* among) const {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  auto consider = [&](int id) {
    const double d = distance_xy(p, experiences_[static_cast<std::size_t>(id)].pose);
    if (d < best_d) {
      best_d = d;
      best = id;
    }
  };
  if (among) {
    for (int id : *among) consider(id);
  } else {
    for (int id = 0; id < size(); ++id) consider(id);
  }
  return best;
}

std::vector<int> ExperienceMap::neighbours(int e) const {
  std::vector<int> out;
  for (int l : experience(e).links) {
    if (!links_[static_cast<std::size_t>(l)].closed) out.push_back(links_[static_cast<std::size_t>(l)].other(e));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Route ExperienceMap::dijkstra(int from, int to, const PlannerConfig& planner) const {
  if (from < 0 || from >= size() || to < 0 || to >= size()) {
    throw Error("route: place " + std::to_string(from < 0 || from >= size() ? from : to) + " is not in the map (" +
                std::to_string(size()) + " places)");
  }
  const auto n = static_cast<std::size_t>(size());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(n, inf);
  std::vector<int> previous(n, -1);
  std::vector<int> via_link(n, -1);  // -1: a hypothetical edge
  std::vector<bool> done(n, false);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  cost[static_cast<std::size_t>(from)] = 0.0;
  open.push({0.0, from});
  auto edge_cost = [&](double d, double c) { return d * (1.0 + planner.confidence_weight * (1.0 - c)) + planner.place_cost; };
  auto relax_edge = [&](int cur, int next, double c, int link) {
    if (done[static_cast<std::size_t>(next)]) return;
    const double w = cost[static_cast<std::size_t>(cur)] + c;
    if (w < cost[static_cast<std::size_t>(next)]) {
      cost[static_cast<std::size_t>(next)] = w;
      previous[static_cast<std::size_t>(next)] = cur;
      via_link[static_cast<std::size_t>(next)] = link;
      open.push({w, next});
    }
  };
  while (!open.empty()) {
    const auto [w, cur] = open.top();
    open.pop();
    if (done[static_cast<std::size_t>(cur)]) continue;
    done[static_cast<std::size_t>(cur)] = true;
    if (cur == to) break;
    for (int l : experience(cur).links) {
      const Link& link = links_[static_cast<std::size_t>(l)];
      if (link.closed) continue;
      const double d = std::hypot(link.delta.x, link.delta.y);
      relax_edge(cur, link.other(cur), edge_cost(d, link.confidence), l);
    }
    if (planner.unlinked_max_distance > 0.0) {
      for (int next = 0; next < size(); ++next) {
        if (next == cur || link_between(cur, next)) continue;
        const double d = distance_xy(experience(cur).pose, experience(next).pose);
        if (d <= planner.unlinked_max_distance) relax_edge(cur, next, edge_cost(d, planner.unlinked_confidence), -1);
      }
    }
  }
  if (!done[static_cast<std::size_t>(to)]) return Route{};
  return route_along(to, cost[static_cast<std::size_t>(to)], previous, via_link);
}

Route ExperienceMap::route_along(int to, double cost, const std::vector<int>& previous, const std::vector<int>& via_link) const {
  Route route;
  route.cost = cost;
  for (int p = to; p != -1; p = previous[static_cast<std::size_t>(p)]) route.places.push_back(p);
  std::reverse(route.places.begin(), route.places.end());
  for (std::size_t i = 0; i + 1 < route.places.size(); ++i) {
    RouteStep step;
    step.place = route.places[i];
    step.next = route.places[i + 1];
    const int l = via_link[static_cast<std::size_t>(step.next)];
    step.linked = l >= 0;
    if (step.linked) {
      const Link& link = links_[static_cast<std::size_t>(l)];
      step.exit_door = link.a == step.place ? link.door_a : link.door_b;
      step.entry_door = link.a == step.place ? link.door_b : link.door_a;
    }
    route.steps.push_back(step);
  }
  return route;
}

std::size_t ExperienceMap::storage_bytes() const {
  std::size_t bytes = sizeof(Experience) * experiences_.capacity() + sizeof(Link) * links_.capacity();
  for (const Experience& e : experiences_) {
    bytes += sizeof(int) * (e.view_cells.capacity() + e.links.capacity()) + sizeof(Pose2) * e.doors.capacity() +
             sizeof(std::string) * e.observations.capacity();
    for (const std::string& s : e.observations) bytes += s.capacity() > 15 ? s.capacity() : 0;
  }
  return bytes;
}

}  // namespace haif::cogmap
