#pragma once
// The world read off the view's tiles (presets haif and authors): the tile reader decodes every
// cell exactly, an occupancy map in the map frame holds them, and each floor cell keeps the
// colour it showed. Plans run over known free cells, routes go to poses whose view would
// certainly show unknown cells (the environment's own occlusion on the map, frontier.hpp), rooms
// are regions of coloured floor (rooms.hpp). Views the exact reader cannot read (a perturbed
// picture) stop the episode with an error, rather than a map of nothing quietly steering the
// agent. With a learned reader (cell_reader "learned") the view reader names the cells and their
// floor colours instead, a cell it is unsure of read as unseen, and no tile is decoded.
#include <array>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "haif/active/tile_reader.hpp"
#include "haif/env/observation.hpp"
#include "haif/models/view_reader.hpp"
#include "world/world.hpp"

namespace haif::active {

class TileWorld final : public World {
 public:
  TileWorld() = default;
  // `learned` (which outlives the world) names the cells; `confidence` is the least it must be sure.
  TileWorld(const models::ViewReader& learned, double confidence) : learned_(&learned), confidence_(confidence) {}

  ViewCells read(const std::uint8_t* rgb) const override;
  // Tile centres; under the learned reader, its colour head (perturbed pixels are not the colours
  // the map keeps).
  ViewColours colours(const std::uint8_t* rgb) const override;
  void observe(const ViewCells& cells, const std::uint8_t* rgb, const env::Pose& pose) override;
  void imagined(const env::Pose&, const std::vector<Policy>&, const models::Imagination&) override {}
  void bumped(const env::Pose&) override {}  // the next view shows the wall

  bool wall_shown(int x, int y) const override { return map_.at(x, y) == baselines::Occupancy::Blocked; }
  bool enterable(int x, int y) const override { return map_.passable(x, y) || map_.at(x, y) == baselines::Occupancy::Unknown; }
  bool door(int x, int y) const override { return map_.at(x, y) == baselines::Occupancy::Door; }
  bool unreached(int, int) const override { return false; }  // a door says where a place ends
  const std::set<std::pair<int, int>>& free_cells() const override { return free_cells_; }

  std::optional<Policy> route_to(const env::Pose& from, const env::Vec2& cell) const override;
  std::optional<Policy> route_to_goal(const env::Pose& from) const override;
  std::vector<Policy> exploration_routes(const env::Pose& from, int count) const override;
  bool exploration_left(const env::Pose& from) const override;
  std::optional<double> map_gain(const std::vector<env::Pose>& poses) const override;

  RoomCue room(const Places& places, const env::Pose& pose) const override { return room_cue(map_, floor_colours_, places, pose); }
  std::optional<bool> place_has_room(const Places&, int) const override { return std::nullopt; }
  int region_claimant(const Places& places, const env::Pose& pose) const override { return active::region_claimant(map_, places, pose); }
  std::optional<SeenGoal> goal() const override;
  std::size_t goal_cells_decoded() const override { return map_.goals().size(); }
  void forget_goal() override {}  // a decoded goal stays where the map holds it

  const baselines::LocalMap& occupancy() const override { return map_; }
  const FloorColours& floor_colours() const override { return floor_colours_; }

 private:
  // The learned reading of one view: read() and observe() of a step see the same picture.
  const models::ViewReading& learned_reading(const std::uint8_t* rgb) const;
  // The cell's floor colour after this reading, or nullopt while too few readings were made.
  std::optional<Colour> median_colour(const std::pair<int, int>& cell, const Colour& read);

  TileReader reader_;
  const models::ViewReader* learned_ = nullptr;
  double confidence_ = 0.0;
  mutable std::array<std::uint8_t, env::kViewBytes> last_view_{};
  mutable std::optional<models::ViewReading> last_reading_;
  // Learned only: the last kColourReadings colours read at each floor cell, whose median per
  // channel is its floor colour once kColourQuorum readings agree on it. A perturbed view now and
  // then reads a corridor's black as a room's colour (1.7 % of corridor readings at `moderate`),
  // and one such reading taken as the cell's colour begins a place in the corridor, or joins two
  // rooms through it.
  static constexpr std::size_t kColourReadings = 5;
  static constexpr std::size_t kColourQuorum = 3;
  std::map<std::pair<int, int>, std::vector<Colour>> colour_readings_;
  baselines::LocalMap map_;
  std::set<std::pair<int, int>> free_cells_;  // cells the views showed as floor, door or goal
  FloorColours floor_colours_;
  int undecodable_views_ = 0;  // views running whose tiles the reader could not read
};

}  // namespace haif::active
