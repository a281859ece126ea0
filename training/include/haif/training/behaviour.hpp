#pragma once
// Behaviour policies that drive data collection. They may read the maze (this is data generation,
// not an agent under evaluation): the shortest-path walker plans on the true grid.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "haif/core/rng.hpp"
#include "haif/env/environment.hpp"

namespace haif::training {

// RoomWalk: the forward-biased random walk that never leaves the room it stands in (place data).
// PlaceWalk: the same over one room and the corridors leaving it, from a corridor start (place
// data that covers doors and openings).
enum class BehaviourKind { Random, ForwardRandom, Bounce, ShortestPath, RoomWalk, PlaceWalk };

const char* behaviour_name(BehaviourKind kind);
std::optional<BehaviourKind> parse_behaviour(const std::string& name);

class Behaviour {
 public:
  virtual ~Behaviour() = default;
  // The next action given the environment's state after the previous one.
  virtual env::Action next(const env::Environment& environment, Rng& rng) = 0;
};

std::unique_ptr<Behaviour> make_behaviour(BehaviourKind kind, double forward_probability);

}  // namespace haif::training
