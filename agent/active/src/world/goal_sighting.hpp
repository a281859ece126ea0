#pragma once
// Where a goal was last seen, without decoding a tile: the last view cell whose tile has the
// preferred colour, in the map frame of the pose it was seen from. A memory, not a map: a wrong
// relocation moves the frame under it, so it can be forgotten and is set anew by the next sight.
#include <cstdint>
#include <optional>

#include "free_energy.hpp"
#include "haif/env/types.hpp"

namespace haif::active {

class GoalSighting {
 public:
  explicit GoalSighting(const GoalPreference& preference) : preference_(preference) {}

  // The view seen from `pose` (map frame): a preferred tile in it is where the goal is.
  void look(const std::uint8_t* rgb, const env::Pose& pose);
  const std::optional<env::Vec2>& cell() const { return cell_; }
  void forget() { cell_.reset(); }

 private:
  const GoalPreference& preference_;
  std::optional<env::Vec2> cell_;
};

}  // namespace haif::active
