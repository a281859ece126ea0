#pragma once
// The world the learned models predict (preset paper): no tile is decoded. The floor is where the
// egocentric model's imagined forward steps do not collide, plus the cells stood on
// (predicted_floor.hpp); plans and routes run over it, exploration is over when no floor cell no
// one reached is left, a room is floor in 2x2 blocks (predicted_rooms.hpp) and a goal is the
// cell where a view last showed a preferred tile. So a model that predicts collisions badly maps,
// plans and explores badly (the untrained-weights ablation, docs/RESULTS.md).
#include "predicted_floor.hpp"
#include "world/goal_sighting.hpp"
#include "world/world.hpp"

namespace haif::active {

class PredictedWorld final : public World {
 public:
  // `probe_rooms`: the room cue is read (place_boundary "predicted_room"), so each view first
  // asks the model about the agent's neighbours, the cue's 2x2 blocks needing them now.
  PredictedWorld(const AgentConfig& config, const models::EgoImaginer& ego, const GoalPreference& preference, bool probe_rooms);

  ViewCells read(const std::uint8_t*) const override { return ViewCells{}; }
  // It keeps no floor colours (floor_colours() is empty), so nothing compares these.
  ViewColours colours(const std::uint8_t* rgb) const override { return tile_colours(rgb); }
  void observe(const ViewCells& cells, const std::uint8_t* rgb, const env::Pose& pose) override;
  void imagined(const env::Pose& start, const std::vector<Policy>& policies, const models::Imagination& imagination) override;
  void bumped(const env::Pose& pose) override { floor_.bumped(pose); }

  bool wall_shown(int, int) const override { return false; }  // imagined walls are predictions: the model truncates
  bool enterable(int x, int y) const override { return floor_.floor(x, y); }
  bool door(int, int) const override { return false; }
  bool unreached(int x, int y) const override { return !floor_.reached(x, y); }
  const std::set<std::pair<int, int>>& free_cells() const override { return stood_; }

  std::optional<Policy> route_to(const env::Pose& from, const env::Vec2& cell) const override { return floor_.route_to(from, cell.x, cell.y); }
  std::optional<Policy> route_to_goal(const env::Pose& from) const override;
  std::vector<Policy> exploration_routes(const env::Pose& from, int count) const override { return floor_.routes_to_unvisited(from, count); }
  bool exploration_left(const env::Pose& from) const override { return floor_.unvisited_reachable(from); }
  // With predicted.view_reach, the cells the views might show that none has (PredictedFloor::view_gain).
  std::optional<double> map_gain(const std::vector<env::Pose>& poses) const override {
    if (!floor_.view_reach()) return std::nullopt;
    return floor_.view_gain(poses);
  }

  RoomCue room(const Places& places, const env::Pose& pose) const override;
  std::optional<bool> place_has_room(const Places& places, int place) const override;
  // No door bounds a region here: the place that stood on the cell itself.
  int region_claimant(const Places& places, const env::Pose& pose) const override;
  std::optional<SeenGoal> goal() const override;
  std::size_t goal_cells_decoded() const override { return 0; }
  void forget_goal() override { goal_.forget(); }

  const baselines::LocalMap& occupancy() const override { return empty_map_; }
  const FloorColours& floor_colours() const override { return no_colours_; }

 private:
  const models::EgoImaginer& ego_;
  float collision_threshold_;
  int room_extent_;
  bool probe_rooms_;
  PredictedFloor floor_;
  std::set<std::pair<int, int>> stood_;
  GoalSighting goal_;
  baselines::LocalMap empty_map_;
  FloorColours no_colours_;
};

}  // namespace haif::active
