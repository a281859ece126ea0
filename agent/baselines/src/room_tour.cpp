#include "haif/baselines/room_tour.hpp"

#include <algorithm>
#include <cmath>

#include "haif/core/error.hpp"
#include "haif/env/grid_search.hpp"

namespace haif::baselines {

cogmap::Pose2 odometry_pose(const env::Odometry& o) {
  return cogmap::grid_pose(o.x, o.y, o.heading);
}

std::optional<cogmap::PlaceObservation> true_place(const env::Maze& maze, const env::GroundTruth& truth) {
  if (truth.room < 0) return std::nullopt;
  const env::Room& room = maze.rooms[static_cast<std::size_t>(truth.room)];
  cogmap::PlaceObservation place;
  place.descriptor.assign(maze.rooms.size(), 0.0f);
  place.descriptor[static_cast<std::size_t>(truth.room)] = 1.0f;
  place.local_pose = cogmap::grid_pose(truth.pose.x - room.x0, truth.pose.y - room.y0, truth.pose.dir);
  return place;
}

std::vector<env::Vec2> shortest_path(const env::Maze& maze, env::Vec2 from, const std::function<bool(env::Vec2)>& goal) {
  const env::Grid& grid = maze.grid;
  const env::GridSearch reached = env::search_standable(grid, from);
  for (const int cell : reached.order) {
    const env::Vec2 c{cell % grid.width(), cell / grid.width()};
    if (goal(c) && c != from) return env::path_to(grid, reached, cell);
  }
  throw Error("oracle tour: no path from (" + std::to_string(from.x) + ", " + std::to_string(from.y) + ")");
}

void walk(env::Environment& environment, const std::vector<env::Vec2>& path, const std::function<void(const env::Observation&)>& on_step) {
  for (const env::Vec2& next : path) {
    const env::Pose here = environment.ground_truth().pose;
    int want = -1;
    for (int d = 0; d < 4; ++d) {
      if (here.x + env::direction_vector(d).x == next.x && here.y + env::direction_vector(d).y == next.y) want = d;
    }
    if (want < 0) throw Error("oracle tour: path is not 4-connected");
    const int diff = (want - here.dir + 4) & 3;
    if (diff == 1) on_step(environment.step(env::Action::TurnRight));
    if (diff == 2 || diff == 3) on_step(environment.step(env::Action::TurnLeft));
    if (diff == 2) on_step(environment.step(env::Action::TurnLeft));
    on_step(environment.step(env::Action::Forward));
    const env::Pose now = environment.ground_truth().pose;
    if (now.x != next.x || now.y != next.y)
      throw Error("oracle tour: blocked moving to (" + std::to_string(next.x) + ", " + std::to_string(next.y) + ")");
  }
}

void tour_corridors(env::Environment& environment, const std::function<void(const env::Observation&)>& on_step) {
  const env::Maze& maze = environment.maze();
  for (const env::Door& door : maze.doors) {
    if (door.room_a < 0 || door.room_b < 0) continue;
    auto here = [&] {
      const env::Pose p = environment.ground_truth().pose;
      return env::Vec2{p.x, p.y};
    };
    // The room_a cell nearest to the door, then the door, then the nearest room_b cell.
    const std::vector<env::Vec2> from_door =
        shortest_path(maze, door.position, [&](env::Vec2 c) { return maze.room_at(c.x, c.y) == door.room_a; });
    const env::Vec2 a_side = from_door.back();
    if (here() != a_side) walk(environment, shortest_path(maze, here(), [&](env::Vec2 c) { return c == a_side; }), on_step);
    walk(environment, shortest_path(maze, here(), [&](env::Vec2 c) { return c == door.position; }), on_step);
    walk(environment, shortest_path(maze, here(), [&](env::Vec2 c) { return maze.room_at(c.x, c.y) == door.room_b; }), on_step);
  }
}


TourScore score_tour(const env::Maze& maze, const cogmap::CognitiveMap& map, const std::vector<int>& room_of_experience) {
  TourScore s;
  s.rooms = static_cast<int>(maze.rooms.size());
  s.experiences = map.experiences().size();
  s.links = static_cast<int>(map.experiences().links().size());
  std::vector<int> seen(maze.rooms.size(), 0);
  bool bijection = s.experiences == s.rooms && static_cast<int>(room_of_experience.size()) == s.experiences;
  for (int r : room_of_experience) {
    if (r < 0 || ++seen[static_cast<std::size_t>(r)] > 1) bijection = false;
  }
  s.one_experience_per_room = bijection;
  std::vector<std::pair<int, int>> corridors, links;
  for (const env::Door& d : maze.doors) {
    if (d.room_a >= 0 && d.room_b >= 0 && d.room_a != d.room_b) corridors.push_back(std::minmax(d.room_a, d.room_b));
  }
  std::sort(corridors.begin(), corridors.end());
  corridors.erase(std::unique(corridors.begin(), corridors.end()), corridors.end());
  s.corridors = static_cast<int>(corridors.size());
  if (bijection) {
    for (const cogmap::Link& l : map.experiences().links()) {
      links.push_back(
          std::minmax(room_of_experience[static_cast<std::size_t>(l.a)], room_of_experience[static_cast<std::size_t>(l.b)]));
    }
    std::sort(links.begin(), links.end());
    s.one_link_per_corridor = links == corridors;
  }
  return s;
}

cogmap::StepResult feed(cogmap::CognitiveMap& map, const env::Environment& environment, const env::Observation& obs,
                        std::vector<int>& room_of_experience) {
  const auto place = true_place(environment.maze(), environment.ground_truth());
  const cogmap::StepResult r = map.on_step(odometry_pose(obs.odometry), place ? &*place : nullptr);
  if (r.experience >= 0 && place) {
    if (static_cast<int>(room_of_experience.size()) <= r.experience)
      room_of_experience.resize(static_cast<std::size_t>(r.experience) + 1, -1);
    int& r_room = room_of_experience[static_cast<std::size_t>(r.experience)];
    const int room = environment.ground_truth().room;
    if (r_room == -1)
      r_room = room;
    else if (r_room != room)
      r_room = -2;  // one experience standing for two rooms
  }
  return r;
}

}  // namespace haif::baselines
