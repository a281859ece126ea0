#pragma once
// What a decision asks of the world the agent has built from its views: is this cell floor or a
// wall, plan a path, routes to unseen ground, which room am I in, where is a seen goal, is
// exploration over. Two implementations, one picked when the agent is built (make_world):
//   TileWorld      (tile_world.hpp): cells read off the view (decoded from its tiles, or named by
//                  the learned view reader), an occupancy map, the floor colour of every floor
//                  cell (presets haif and authors; cell_reader "learned");
//   PredictedWorld (predicted_world.hpp): the floor the egocentric model predicts, the cells
//                  stood on and the cell where a goal was seen (preset paper: no decoded tile
//                  reaches a decision).
// The step never asks which world it runs in: a third world (a perturbed view, a changed maze)
// is a third implementation.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "haif/active/agent_config.hpp"
#include "haif/baselines/local_map.hpp"
#include "haif/env/types.hpp"
#include "policies.hpp"
#include "rooms.hpp"
#include "world/floor_colours.hpp"

namespace haif::models {
class EgoImaginer;
class ViewReader;
struct Imagination;
}  // namespace haif::models

namespace haif::active {

class GoalPreference;
class Places;

// A view's cells, index i * 7 + j (i = view column, j = view row), as Observation::symbolic
// orders them; Unseen where the world reads nothing.
using ViewCells = std::array<env::Object, 49>;

// A goal the views showed.
struct SeenGoal {
  env::Vec2 cell;
  // A sight remembered in the map frame, not a cell read off the map: a wall where the route to
  // it leads, or standing on it while the episode goes on, proves the frame wrong.
  bool remembered = false;
};

class World {
 public:
  virtual ~World() = default;

  // --- what the views and the models showed ---
  // The cells of this view as the world reads them (the relocation and observe take them).
  virtual ViewCells read(const std::uint8_t* rgb) const = 0;
  // The floor colour of each cell of a view, read as this world reads the colours it keeps
  // (floor_colours()): what a view is compared with the map by must be what the map was made of.
  virtual ViewColours colours(const std::uint8_t* rgb) const = 0;
  // Folds the view seen from `pose` (map frame) in: what it showed, where the agent stands.
  virtual void observe(const ViewCells& cells, const std::uint8_t* rgb, const env::Pose& pose) = 0;
  // The egocentric model imagined `policies` from `start` for this decision.
  virtual void imagined(const env::Pose& start, const std::vector<Policy>& policies, const models::Imagination& imagination) = 0;
  // A real bump at `pose` where the world said floor: the cell ahead is not floor.
  virtual void bumped(const env::Pose& pose) = 0;

  // --- cells ---
  // A wall the views showed: no policy walks into it, whatever the model predicts.
  virtual bool wall_shown(int x, int y) const = 0;
  // A committed policy's forward step may go on into this cell.
  virtual bool enterable(int x, int y) const = 0;
  virtual bool door(int x, int y) const = 0;
  // Exploration has reached the cell (a pose there is asked of the place model's prior when no
  // place owns it).
  virtual bool unreached(int x, int y) const = 0;
  // Cells a relocation may put the agent on: the views' floor, or the cells stood on.
  virtual const std::set<std::pair<int, int>>& free_cells() const = 0;

  // --- plans ---
  // Shortest actions into `cell`; empty when standing on it, nullopt when nothing known leads there.
  virtual std::optional<Policy> route_to(const env::Pose& from, const env::Vec2& cell) const = 0;
  // Shortest actions onto the seen goal (the nearest, where the views showed more than one);
  // nullopt when none is seen or nothing known leads there.
  virtual std::optional<Policy> route_to_goal(const env::Pose& from) const = 0;
  // Routes to the `count` nearest poses with something left to see, each a different choice.
  virtual std::vector<Policy> exploration_routes(const env::Pose& from, int count) const = 0;
  virtual bool exploration_left(const env::Pose& from) const = 0;
  // W1: unknown cells the policy's views might show, per action; nullopt where the world keeps no
  // occupancy map (its gain would mean nothing).
  virtual std::optional<double> map_gain(const std::vector<env::Pose>& poses) const = 0;
  bool keeps_occupancy_map() const { return map_gain({}).has_value(); }

  // --- rooms and the goal ---
  // The room the agent stands in (place_boundary "room_floor" or "predicted_room").
  virtual RoomCue room(const Places& places, const env::Pose& pose) const = 0;
  // Whether `place` has stood in a room this world still believes in; nullopt: as the place recorded.
  virtual std::optional<bool> place_has_room(const Places& places, int place) const = 0;
  // The place that has stood on most cells of the region around `pose` (place_boundary
  // "prediction", the relocation's owner of a cell); -1 if none.
  virtual int region_claimant(const Places& places, const env::Pose& pose) const = 0;
  virtual std::optional<SeenGoal> goal() const = 0;
  // Goal cells decoded from the views: a new one surprises a committed policy. A remembered
  // sight does not (the policy chosen while seeing it goes on).
  virtual std::size_t goal_cells_decoded() const = 0;
  virtual void forget_goal() = 0;

  // --- what the map relocation reads (empty where the world keeps no occupancy map) ---
  virtual const baselines::LocalMap& occupancy() const = 0;
  virtual const FloorColours& floor_colours() const = 0;
};

// The world `config` names (control_reads_tiles, cell_reader), empty. `ego`, `preference` and
// `view_reader` (set where cell_reader is "learned") outlive it.
std::unique_ptr<World> make_world(const AgentConfig& config, const models::EgoImaginer& ego, const GoalPreference& preference,
                                  const models::ViewReader* view_reader);

}  // namespace haif::active
