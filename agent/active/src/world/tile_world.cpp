#include "world/tile_world.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "haif/core/error.hpp"

#include "free_energy.hpp"
#include "frontier.hpp"
#include "haif/env/view.hpp"

namespace haif::active {

namespace {

// A few undecodable tiles are a glitch (an occluding patch); a fifth of the view, three views
// running, is a picture this world cannot read.
constexpr int kUndecodableTiles = 10;
constexpr int kUndecodableViews = 3;

}  // namespace

const models::ViewReading& TileWorld::learned_reading(const std::uint8_t* rgb) const {
  if (!last_reading_ || std::memcmp(last_view_.data(), rgb, env::kViewBytes) != 0) {
    std::memcpy(last_view_.data(), rgb, env::kViewBytes);
    last_reading_ = learned_->read(rgb);
  }
  return *last_reading_;
}

std::optional<Colour> TileWorld::median_colour(const std::pair<int, int>& cell, const Colour& read) {
  std::vector<Colour>& readings = colour_readings_[cell];
  if (readings.size() == kColourReadings) readings.erase(readings.begin());
  readings.push_back(read);
  if (readings.size() < kColourQuorum) return std::nullopt;
  Colour median{};
  std::vector<std::uint8_t> channel(readings.size());
  for (std::size_t c = 0; c < 3; ++c) {
    for (std::size_t k = 0; k < readings.size(); ++k) channel[k] = readings[k][c];
    std::nth_element(channel.begin(), channel.begin() + static_cast<std::ptrdiff_t>(channel.size() / 2), channel.end());
    median[c] = channel[channel.size() / 2];
  }
  return median;
}

ViewCells TileWorld::read(const std::uint8_t* rgb) const {
  if (learned_ == nullptr) return reader_.read(rgb);
  const models::ViewReading& reading = learned_reading(rgb);
  ViewCells cells = reading.objects;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (reading.confidence[k] < confidence_) cells[k] = env::Object::Unseen;
  }
  cells[static_cast<std::size_t>(3 * env::kViewTiles + env::kViewTiles - 1)] = env::Object::Empty;  // the agent's own cell
  return cells;
}

ViewColours TileWorld::colours(const std::uint8_t* rgb) const {
  if (learned_ == nullptr) return tile_colours(rgb);
  return learned_reading(rgb).colours;
}

void TileWorld::observe(const ViewCells& cells, const std::uint8_t* rgb, const env::Pose& pose) {
  const int undecodable = learned_ != nullptr ? 0 : reader_.undecodable(rgb);
  undecodable_views_ = undecodable >= kUndecodableTiles ? undecodable_views_ + 1 : 0;
  if (undecodable_views_ >= kUndecodableViews) {
    throw Error("the views do not decode: " + std::to_string(undecodable) + " of 48 tiles are no tile of the renderer, " +
                std::to_string(kUndecodableViews) + " views running (a perturbed picture?); this preset reads exact renders only, "
                "--set preset=learned reads its cells with the learned view reader");
  }
  map_.integrate(cells, pose);
  for (int i = 0; i < env::kViewTiles; ++i) {
    for (int j = 0; j < env::kViewTiles; ++j) {
      const env::Object o = cells[static_cast<std::size_t>(i * env::kViewTiles + j)];
      if (o != env::Object::Floor && o != env::Object::Door && o != env::Object::Goal) continue;
      const env::Vec2 w = env::view_to_world(pose, i, j);
      free_cells_.insert({w.x, w.y});
      // The agent's own cell reads as Empty, so its arrow is never taken for a floor colour.
      if (o != env::Object::Floor) continue;
      if (learned_ == nullptr) {
        floor_colours_[{w.x, w.y}] = tile_colour(rgb, i, j);
      } else if (const std::optional<Colour> median = median_colour({w.x, w.y}, learned_reading(rgb).colours[static_cast<std::size_t>(i * env::kViewTiles + j)])) {
        floor_colours_[{w.x, w.y}] = *median;
      }
    }
  }
}

std::optional<Policy> TileWorld::route_to(const env::Pose& from, const env::Vec2& cell) const {
  return map_.plan(from, [&cell](const env::Pose& p) { return p.x == cell.x && p.y == cell.y; });
}

std::optional<Policy> TileWorld::route_to_goal(const env::Pose& from) const {
  // Any cell the map holds as the goal now: a view after a wrong relocation may have overwritten
  // the one first seen.
  return map_.plan(from, [this](const env::Pose& p) { return map_.at(p.x, p.y) == baselines::Occupancy::Goal; });
}

std::vector<Policy> TileWorld::exploration_routes(const env::Pose& from, int count) const { return active::exploration_routes(map_, from, count); }

bool TileWorld::exploration_left(const env::Pose& from) const { return frontier_left(map_, from); }

std::optional<double> TileWorld::map_gain(const std::vector<env::Pose>& poses) const { return active::map_gain(map_, poses); }

std::optional<SeenGoal> TileWorld::goal() const {
  if (map_.goals().empty()) return std::nullopt;
  return SeenGoal{map_.goals().front(), false};
}

}  // namespace haif::active
