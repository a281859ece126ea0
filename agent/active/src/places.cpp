#include "places.hpp"

#include "haif/models/place_frame.hpp"

namespace haif::active {

env::Pose Places::local(int place, const env::Pose& map_pose) const { return models::to_place_frame(this->place(place).origin, map_pose); }
env::Pose Places::map_pose(int place, const env::Pose& local) const { return models::from_place_frame(this->place(place).origin, local); }

int Places::owner(int x, int y) const {
  const auto it = owners_.find({x, y});
  return it == owners_.end() ? -1 : it->second;
}

int Places::room_owner(int x, int y) const {
  const auto it = room_owners_.find({x, y});
  return it == room_owners_.end() ? -1 : it->second;
}

std::vector<std::pair<int, int>> Places::room_cells(int place) const {
  std::vector<std::pair<int, int>> out;
  for (const auto& [cell, owner] : room_owners_) {
    if (owner == place) out.push_back(cell);
  }
  return out;
}

int Places::create(const env::Pose& map_pose) {
  PlaceRecord record;
  record.belief = model_.new_place();
  record.origin = map_pose;
  places_.push_back(std::move(record));
  return static_cast<int>(places_.size()) - 1;
}

void Places::claim(int place, const env::Pose& map_pose) {
  if (owners_.emplace(std::make_pair(map_pose.x, map_pose.y), place).second) ++places_[static_cast<std::size_t>(place)].cells;
}

PlaceUpdate Places::observe(const std::uint8_t* rgb, const env::Pose& map_pose, int region_claimant, bool came_through_door) {
  PlaceUpdate u;
  if (current_ < 0) {
    current_ = create(map_pose);
    u.created = true;
  } else {
    PlaceRecord& here = place(current_);
    u.error = model_.prediction_error(here.belief, rgb, local(current_, map_pose));
    // Hypotheses: the remembered place that claims this region (odometry is trusted here) and a
    // new place. Memory wins where it predicts the view better than the place being left, or well
    // in absolute terms (a room seen through a door is predicted well by both); a new
    // place begins only in a region no place has claimed, so a room is never split in two.
    const int claimant = region_claimant >= 0 ? region_claimant : owner(map_pose.x, map_pose.y);
    // Rooms that look alike (an aliased maze) surprise nobody: a door crossed into a region nobody
    // claims is a boundary too.
    const bool surprised = (u.error > config_.boundary_error || (config_.door_boundary && came_through_door && claimant < 0)) &&
                           here.belief.views() >= config_.min_place_views;
    const auto try_memory = [&] {
      const double e = model_.prediction_error(place(claimant).belief, rgb, local(claimant, map_pose));
      if (e < u.error || e < config_.recognition_error) {
        current_ = claimant;
        u.recognised = true;
      }
    };
    if (surprised) {
      u.boundary = true;
      if (!config_.remembered_places || claimant < 0) {
        current_ = create(map_pose);
        u.created = true;
      } else if (claimant != current_) {
        try_memory();
      }
    } else if (config_.remembered_places && claimant >= 0 && claimant != current_) {
      // A view seen through a door is often predicted well by the room it was seen from: entering
      // a remembered room need not surprise, so its claim is tested on every step spent there.
      try_memory();
    }
  }
  model_.add_view(place(current_).belief, rgb, local(current_, map_pose));
  claim(current_, map_pose);
  u.place = current_;
  return u;
}

PlaceUpdate Places::observe_room(const std::uint8_t* rgb, const env::Pose& map_pose, bool in_room, int room_owner,
                                 std::optional<bool> place_has_room) {
  PlaceUpdate u;
  if (current_ < 0) {
    current_ = room_owner >= 0 ? room_owner : create(map_pose);
    u.created = room_owner < 0;
  } else {
    // Kept for the record: the surprise the prediction rule would have seen.
    u.error = model_.prediction_error(place(current_).belief, rgb, local(current_, map_pose));
    // A place begun in a corridor (the start, a relocation) has no room yet: the first room it
    // enters is its own.
    const bool fresh = !place_has_room.value_or(place(current_).stood_in_room);
    if (in_room && room_owner < 0 && !fresh) {
      current_ = create(map_pose);
      u.boundary = u.created = true;
    } else if (in_room && room_owner >= 0 && room_owner != current_) {
      current_ = room_owner;
      u.boundary = u.recognised = true;
    }
  }
  model_.add_view(place(current_).belief, rgb, local(current_, map_pose));
  claim(current_, map_pose);
  if (in_room) {
    place(current_).stood_in_room = true;
    room_owners_.emplace(std::make_pair(map_pose.x, map_pose.y), current_);
  }
  u.place = current_;
  return u;
}

int Places::begin_place(const env::Pose& map_pose) {
  current_ = create(map_pose);
  return current_;
}

}  // namespace haif::active
