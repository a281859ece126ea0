#pragma once
// The cognitive map façade: fed once per step with odometry and, when the agent knows where it
// is, a place descriptor; keeps pose cells, view cells and the experience graph in step, and
// answers the planner's queries. Free of the environment and of LibTorch: callers convert
// their odometry to a Pose2 (grid cells, radians) and their place belief to a PlaceObservation.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "haif/cogmap/config.hpp"
#include "haif/cogmap/experience_map.hpp"
#include "haif/cogmap/geometry.hpp"
#include "haif/cogmap/pose_cells.hpp"
#include "haif/cogmap/view_cells.hpp"

namespace haif::cogmap {

struct PlaceObservation {
  std::vector<float> descriptor;    // place template (the allocentric posterior, or a one-hot id)
  std::optional<Pose2> local_pose;  // the agent's pose in the place's own frame, when known
};

enum Event : unsigned {
  kEnteredPlace = 1u << 0,  // the current experience changed (or the agent re-entered it)
  kNewPlace = 1u << 1,      // a new experience was created
  kNewLink = 1u << 2,       // a new link was created
  kLoopClosed = 1u << 3,    // a known place was reached through a link not walked before
  kRelocalised = 1u << 4,   // odometry disagreed with a known place: the map jumped there
  kLeftPlace = 1u << 5,     // the descriptor stopped (the agent walked into a corridor)
};

struct StepResult {
  int experience = -1;  // the current experience, -1 before the first place
  unsigned events = 0;
  bool has(Event e) const { return (events & e) != 0; }
};

// A linked place reached through a door of the current place.
struct DoorNeighbour {
  int place = -1;
  std::optional<Pose2> entry_door;  // the door of `place` the crossing arrives at (its frame)
  bool recorded = true;             // false: guessed from geometry (no crossing recorded there)
};

class CognitiveMap {
 public:
  explicit CognitiveMap(const CognitiveMapConfig& config = {});

  // `odometry` is cumulative, in any fixed frame (only its increments are used).
  StepResult on_step(const Pose2& odometry, const PlaceObservation* place = nullptr);
  StepResult on_step(const Pose2& odometry, const PlaceObservation& place) { return on_step(odometry, &place); }

  // The caller's own evidence that odometry is broken (e.g. the allocentric layer is lost): the
  // next known view re-localises instead of starting a look-alike place.
  void set_lost(bool lost) { lost_ = lost; }
  // Tags an observation seen in the current place (no-op before the first place).
  void remember_observation(const std::string& tag);
  // Records a door pose (place frame) of the current place.
  void add_door(const Pose2& local_door);

  // --- queries for the planner ---
  int current() const { return current_; }
  Pose2 global_pose() const;  // the agent's estimated pose in the map frame
  // Linked places behind a door of the current place (door pose in the current place's frame).
  std::vector<DoorNeighbour> places_through_door(const Pose2& local_door) const;
  // The linked neighbour of the current place visited longest ago (-1 without neighbours).
  int least_recently_visited_neighbour() const;
  std::vector<int> places_with_observation(const std::string& tag) const;
  // A route from the current place, as door sub-goals; empty places when unreachable.
  Route route_to(int place) const;
  // The way between experiences a and b is shut (Link::closed): true when a link was closed.
  bool close_link(int a, int b);

  const CognitiveMapConfig& config() const { return config_; }
  const ExperienceMap& experiences() const { return map_; }
  const ViewCells& view_cells() const { return view_cells_; }
  const PoseCells& pose_cells() const { return pose_cells_; }
  PoseCellPoint pose_cell_peak() const { return peak_; }
  long long step() const { return step_; }
  // Bytes held by places: experiences, links and templates (the pose cells are fixed-size).
  std::size_t place_storage_bytes() const { return map_.storage_bytes() + view_cells_.storage_bytes(); }

  // Save format "haif-cognitive-map" version 1 (docs/COGNITIVE_MAP.md), in map_file.cpp.
  nlohmann::json to_json() const;
  std::string to_text() const;  // to_json() as text, indented, with a final newline
  // Throws FormatError naming `source` and the bad field.
  static CognitiveMap from_json(const nlohmann::json& document, const std::string& source);
  void save(const std::string& path) const;
  static CognitiveMap load(const std::string& path);

 private:
  int digest_place(const PlaceObservation& place, StepResult& result);
  // digest_place for a look no view cell knows, and for a known look of another place than the
  // current one; `origin` is the place's origin by the estimate, `entering` true on the first
  // step in a place.
  int digest_unknown_look(const PlaceObservation& place, const Pose2& origin, const Pose2& estimate, bool entering, StepResult& result);
  int digest_look_of_another_place(const PlaceObservation& place, int cell, const Pose2& origin, const Pose2& estimate, bool entering,
                                   StepResult& result);
  int create_view(const std::vector<float>& descriptor, int experience);
  void arrive(int e, const Pose2& estimated_origin, const Pose2& estimate, const PlaceObservation& place, bool link,
              StepResult& result);
  void relocalise(int e, const Pose2& estimate, const PlaceObservation& place, StepResult& result);
  void leave_place(StepResult& result);
  // The "state" section of the save format (map_file.cpp).
  nlohmann::json state_json() const;
  void read_state(ConfigReader state);

  CognitiveMapConfig config_;
  PoseCells pose_cells_;
  ViewCells view_cells_;
  ExperienceMap map_;

  int current_ = -1;
  Pose2 offset_;                   // the agent in the current place's frame (in the map frame before the first place)
  std::optional<Pose2> odometry_;  // last odometry received
  long long step_ = 0;
  bool in_place_ = false;            // the previous step had a descriptor
  std::optional<Pose2> last_local_;  // last local pose while in the place
  std::optional<Pose2> exit_door_;   // where the current place was left (its frame)
  bool lost_ = false;
  int active_view_ = -1;  // view cell injecting into the pose cells next step
  PoseCellPoint peak_;
};

}  // namespace haif::cogmap
