#pragma once
// An oracle tour of a real maze for the cognitive map, without any neural model: shortest paths
// on the true grid take the agent through every corridor (each door from its room_a side to its
// room_b side), and the place descriptor is the ground-truth room as a one-hot vector, with the
// pose in the room's frame; nothing in corridors. Used by the integration test and by
// `haif map build` (tools/cmd_map_build.cpp). It lives with the baselines because it, too, is
// privileged: it reads the true maze.
#include <functional>
#include <optional>
#include <vector>

#include "haif/cogmap/cognitive_map.hpp"
#include "haif/env/environment.hpp"

namespace haif::baselines {

cogmap::Pose2 odometry_pose(const env::Odometry& o);

// The ground-truth place of the agent: its room as a one-hot descriptor and its pose relative
// to the room's interior corner, or nothing outside rooms.
std::optional<cogmap::PlaceObservation> true_place(const env::Maze& maze, const env::GroundTruth& truth);

// Shortest 4-connected path over cells the agent can stand on (doors count, open or closed),
// from `from` to the first cell where `goal` holds; `from` excluded. Throws when none exists.
std::vector<env::Vec2> shortest_path(const env::Maze& maze, env::Vec2 from, const std::function<bool(env::Vec2)>& goal);

// Drives the environment along `path`, turning on the spot towards each next cell; `on_step`
// sees every observation. Throws if a move is blocked (the oracle must never collide).
void walk(env::Environment& environment, const std::vector<env::Vec2>& path, const std::function<void(const env::Observation&)>& on_step);

// Every corridor once, room_a side to room_b side, in door order.
void tour_corridors(env::Environment& environment, const std::function<void(const env::Observation&)>& on_step);

// How the map matches the maze after a tour.
struct TourScore {
  int rooms = 0;
  int corridors = 0;  // doors joining two different rooms
  int experiences = 0;
  int links = 0;
  bool one_experience_per_room = false;  // a bijection room <-> experience
  bool one_link_per_corridor = false;    // the links are exactly the corridors' room pairs
  bool exact() const { return one_experience_per_room && one_link_per_corridor; }
};

// `room_of_experience[e]` is the room the agent was in when experience e was current.
TourScore score_tour(const env::Maze& maze, const cogmap::CognitiveMap& map, const std::vector<int>& room_of_experience);

// Feeds one observation to the map with the ground-truth place; keeps room_of_experience.
cogmap::StepResult feed(cogmap::CognitiveMap& map, const env::Environment& environment, const env::Observation& obs,
                        std::vector<int>& room_of_experience);

}  // namespace haif::baselines
