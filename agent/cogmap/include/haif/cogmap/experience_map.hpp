#pragma once
// The experience graph (REFERENCE.md §5.6): one experience per place, links carrying the
// odometric delta between place origins, RatSLAM relaxation, and Dijkstra over places. A small
// structure over std::vector: experience and link ids are their indices and never change.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/cogmap/config.hpp"
#include "haif/cogmap/geometry.hpp"
#include "haif/cogmap/pose_cells.hpp"

namespace haif::cogmap {

struct Experience {
  int id = 0;
  Pose2 pose;                             // global pose of the origin of the place's local frame
  PoseCellPoint pose_cell;                // pose-cell peak when the place was created
  std::vector<int> view_cells;            // templates recognised as this place
  std::vector<Pose2> doors;               // door poses in the place's local frame
  std::vector<int> links;                 // ids of links touching this experience
  std::vector<std::string> observations;  // tags of remembered observations ("goal", ...)
  long long last_visit = 0;               // step when it was last the current place
  int visits = 0;                         // times it became the current place
};

struct Link {
  int id = 0;
  int a = 0;  // the place it was first taken from
  int b = 0;
  Pose2 delta;         // origin of b in the frame of a's origin, as odometry measured it
  int traversals = 0;  // 0 = inferred, never walked
  double confidence = 0.0;
  std::optional<Pose2> door_a;  // the door crossed in a's frame (towards b)
  std::optional<Pose2> door_b;  // the door crossed in b's frame (towards a)
  // A real bump where the way once led (the door-closes suite): no route takes it, and it is no
  // neighbour, until it is walked again.
  bool closed = false;

  int other(int e) const { return e == a ? b : a; }
};

// One hop of a route: leave `place` through `exit_door` (its frame), arrive in `next` through
// `entry_door` (next's frame). Doors are absent where no crossing was recorded.
struct RouteStep {
  int place = -1;
  int next = -1;
  std::optional<Pose2> exit_door;
  std::optional<Pose2> entry_door;
  bool linked = true;  // false for a hypothetical edge between unlinked places
};

struct Route {
  std::vector<int> places;       // from the start place to the goal place, both included
  std::vector<RouteStep> steps;  // places.size() - 1 hops
  double cost = 0.0;
};

class ExperienceMap {
 public:
  explicit ExperienceMap(const ExperienceConfig& config) : config_(config) {}

  int create(const Pose2& pose, const PoseCellPoint& pose_cell, int view_cell);
  // Adds a traversal of a <-> b: creates the link (delta = b's origin in a's frame as measured
  // now) or reinforces the existing one. Returns the link id; `created` tells which.
  int traverse(int a, int b, const Pose2& measured_delta, const std::optional<Pose2>& door_in_a,
               const std::optional<Pose2>& door_in_b, bool& created);
  // Records a door pose in the frame of experience `e` unless one is already this close.
  void add_door(int e, const Pose2& door);
  // The link between a and b is closed (Link::closed); false when they are not linked.
  bool close_link(int a, int b);

  // Gauss-Seidel RatSLAM correction; stops early once a sweep moves no experience by more than
  // kRelaxTolerance (cells or radians). Returns the sweeps run.
  static constexpr double kRelaxTolerance = 1e-7;
  int relax(int sweeps);

  // Nearest experience to `p` in (x, y), optionally restricted to `among`; -1 when empty.
  int nearest(const Pose2& p, const std::vector<int>* among = nullptr) const;
  std::optional<int> link_between(int a, int b) const;
  std::vector<int> neighbours(int e) const;

  Route dijkstra(int from, int to, const PlannerConfig& planner) const;

  int size() const { return static_cast<int>(experiences_.size()); }
  const Experience& experience(int id) const { return experiences_.at(static_cast<std::size_t>(id)); }
  Experience& experience(int id) { return experiences_.at(static_cast<std::size_t>(id)); }
  const std::vector<Experience>& experiences() const { return experiences_; }
  const std::vector<Link>& links() const { return links_; }
  const Link& link(int id) const { return links_.at(static_cast<std::size_t>(id)); }
  std::size_t storage_bytes() const;

  // The save format's "experiences" and "links" sections (docs/COGNITIVE_MAP.md), as the two
  // keys of one object.
  nlohmann::json to_json() const;
  // Reads both sections from the file's top level `document`, and checks that each link and the
  // experiences at its ends list each other; view-cell ids must be below `view_cells`.
  static ExperienceMap from_json(ConfigReader& document, int view_cells, const ExperienceConfig& config);

 private:
  // The route Dijkstra found to `to`, read back through `previous` and the link each hop took (-1: hypothetical).
  Route route_along(int to, double cost, const std::vector<int>& previous, const std::vector<int>& via_link) const;
  ExperienceConfig config_;
  std::vector<Experience> experiences_;
  std::vector<Link> links_;
  std::vector<Pose2> snapshot_;  // poses before a relaxation sweep
};

}  // namespace haif::cogmap
