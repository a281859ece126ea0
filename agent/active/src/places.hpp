#pragma once
// Places: one allocentric belief per room-sized region, each in its own frame (origin = the map
// pose where the place began). A view whose prediction error, before it is fused, exceeds the
// boundary threshold marks a transition; the hypotheses are the remembered places that claim the
// region the agent stands in and a new place, and the one that predicts the view best wins. A
// remembered place is also tested, without a surprise, when the agent walks into its region
// (REFERENCE.md §4.3, §6.5). After an unannounced move the hypotheses over (place, pose) pairs
// are the relocation's (relocation/relocation.hpp).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "haif/active/agent_config.hpp"
#include "haif/env/types.hpp"
#include "haif/models/place_model.hpp"

namespace haif::active {

struct PlaceRecord {
  models::Place belief;
  env::Pose origin;  // map frame
  int cells = 0;     // map cells first stood on inside this place
  bool stood_in_room = false;  // under "room_floor": the place has stood on a room's floor
};

struct PlaceUpdate {
  int place = -1;
  double error = 0.0;  // prediction error of the view before fusing
  bool boundary = false;
  bool created = false;
  bool recognised = false;  // switched to a remembered place
};

class Places {
 public:
  Places(models::PlaceModel& model, const AgentConfig& config) : model_(model), config_(config) {}

  // One step with a trusted map pose. `region_claimant` is the place that has stood on most cells
  // of the room-like region around the agent (free cells joined without crossing a door), or -1:
  // it proposes the remembered-place hypothesis, which the prediction error then accepts or not.
  // `came_through_door`: the last step left a door cell (a boundary when door_boundary is set).
  PlaceUpdate observe(const std::uint8_t* rgb, const env::Pose& map_pose, int region_claimant, bool came_through_door);
  // One step under place_boundary "room_floor": entering a room no place has stood in begins a
  // place, entering a remembered room returns to its place, and corridors keep the place they
  // were entered from. `in_room` and `room_owner` come from room_cue (rooms.hpp).
  // `place_has_room`: the current place has stood in a room (nullopt: stood_in_room says so).
  PlaceUpdate observe_room(const std::uint8_t* rgb, const env::Pose& map_pose, bool in_room, int room_owner,
                           std::optional<bool> place_has_room = std::nullopt);

  int current() const { return current_; }
  int size() const { return static_cast<int>(places_.size()); }
  const PlaceRecord& place(int i) const { return places_.at(static_cast<std::size_t>(i)); }
  PlaceRecord& place(int i) { return places_.at(static_cast<std::size_t>(i)); }
  env::Pose local(int place, const env::Pose& map_pose) const;
  env::Pose map_pose(int place, const env::Pose& local) const;
  int owner(int x, int y) const;  // the place a cell was first stood on in; -1 if none
  // The place a cell was first stood on in while the room cue said "in a room"; -1 if none. A
  // corridor cell the cue later takes for room floor (a side wall mistaken for floor) so never
  // lends the place it was crossed under to the room beside it.
  int room_owner(int x, int y) const;
  // The cells `place` was first stood on in while the cue said "in a room".
  std::vector<std::pair<int, int>> room_cells(int place) const;

  // Makes `place` the current one (a relocation settled on it).
  void enter(int place) { current_ = place; }
  // A new place beginning at `map_pose`, now the current one.
  int begin_place(const env::Pose& map_pose);

  models::PlaceModel& model() const { return model_; }

 private:
  int create(const env::Pose& map_pose);
  void claim(int place, const env::Pose& map_pose);

  models::PlaceModel& model_;
  const AgentConfig& config_;
  std::vector<PlaceRecord> places_;
  std::map<std::pair<int, int>, int> owners_;
  std::map<std::pair<int, int>, int> room_owners_;
  int current_ = -1;
};

}  // namespace haif::active
