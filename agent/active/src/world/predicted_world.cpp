#include "world/predicted_world.hpp"

#include "haif/models/ego_imagination.hpp"
#include "places.hpp"
#include "predicted_rooms.hpp"

namespace haif::active {

PredictedWorld::PredictedWorld(const AgentConfig& config, const models::EgoImaginer& ego, const GoalPreference& preference, bool probe_rooms)
    : ego_(ego),
      collision_threshold_(static_cast<float>(config.collision_threshold)),
      room_extent_(config.predicted.room_extent),
      probe_rooms_(probe_rooms),
      floor_(config.predicted.visit_reach, static_cast<float>(config.predicted.room_floor_threshold), config.predicted.view_reach),
      goal_(preference) {}

void PredictedWorld::observe(const ViewCells&, const std::uint8_t* rgb, const env::Pose& pose) {
  stood_.insert({pose.x, pose.y});
  floor_.stand(pose);
  goal_.look(rgb, pose);
  if (!probe_rooms_) return;
  // The cells beside, ahead and diagonally ahead, asked before the room cue reads them: a route
  // followed to its end (a goal route, a committed exploration route) imagines nothing on the way.
  using env::Action;
  static const std::vector<Policy> kProbes{{Action::Forward},
                                           {Action::TurnLeft, Action::Forward},
                                           {Action::TurnRight, Action::Forward},
                                           {Action::Forward, Action::TurnLeft, Action::Forward},
                                           {Action::Forward, Action::TurnRight, Action::Forward}};
  floor_.note_probes(pose, kProbes, ego_.imagine(kProbes, false), collision_threshold_);
  floor_.look(pose);
}

void PredictedWorld::imagined(const env::Pose& start, const std::vector<Policy>& policies, const models::Imagination& imagination) {
  floor_.note(start, policies, imagination, collision_threshold_);
  if (stood_.count({start.x, start.y}) > 0) floor_.look(start);
}

RoomCue PredictedWorld::room(const Places& places, const env::Pose& pose) const { return predicted_room_cue(floor_, places, pose, room_extent_); }

std::optional<bool> PredictedWorld::place_has_room(const Places& places, int place) const {
  return place >= 0 && place_has_predicted_room(floor_, places, place);
}

int PredictedWorld::region_claimant(const Places& places, const env::Pose& pose) const { return places.owner(pose.x, pose.y); }

std::optional<Policy> PredictedWorld::route_to_goal(const env::Pose& from) const {
  if (!goal_.cell()) return std::nullopt;
  return route_to(from, *goal_.cell());
}

std::optional<SeenGoal> PredictedWorld::goal() const {
  if (!goal_.cell()) return std::nullopt;
  return SeenGoal{*goal_.cell(), true};
}

}  // namespace haif::active
