#include "haif/training/behaviour.hpp"

#include <algorithm>
#include <deque>
#include <vector>

#include "haif/env/grid_search.hpp"

namespace haif::training {
namespace {

using env::Action;

constexpr const char* kNames[] = {"random", "forward_random", "bounce", "shortest_path", "room_walk", "place_walk"};
constexpr int kBehaviours = sizeof kNames / sizeof kNames[0];

env::Action random_turn(Rng& rng) { return rng.uniform_int(0, 1) == 0 ? Action::TurnLeft : Action::TurnRight; }

class RandomWalk final : public Behaviour {
 public:
  explicit RandomWalk(double forward_probability) : forward_probability_(forward_probability) {}
  Action next(const env::Environment&, Rng& rng) override {
    return rng.uniform() < forward_probability_ ? Action::Forward : random_turn(rng);
  }

 private:
  double forward_probability_;
};

// Forward until blocked, then one to three random turns in the same sense.
class BounceWalk final : public Behaviour {
 public:
  Action next(const env::Environment& environment, Rng& rng) override {
    if (turns_left_ > 0) {
      --turns_left_;
      return turn_;
    }
    if (environment.observation().collision) {
      turn_ = random_turn(rng);
      turns_left_ = static_cast<int>(rng.uniform_int(0, 2));
      return turn_;
    }
    return Action::Forward;
  }

 private:
  Action turn_ = Action::TurnLeft;
  int turns_left_ = 0;
};

// Walks the shortest cell path to a random reachable target, then draws another target.
class ShortestPathWalk final : public Behaviour {
 public:
  Action next(const env::Environment& environment, Rng& rng) override {
    const env::Pose pose = environment.ground_truth().pose;
    if (path_.empty() || path_.front() == env::Vec2{pose.x, pose.y}) {
      if (!path_.empty()) path_.pop_front();
      if (path_.empty()) plan(environment.maze(), pose, rng);
      if (path_.empty()) return random_turn(rng);  // nowhere else to go
    }
    const env::Vec2 target = path_.front();
    const env::Vec2 f = env::direction_vector(pose.dir);
    const env::Vec2 delta{target.x - pose.x, target.y - pose.y};
    if (delta == f) return Action::Forward;
    const env::Vec2 right = env::direction_vector(pose.dir + 1);
    return delta == right ? Action::TurnRight : Action::TurnLeft;
  }

 private:
  void plan(const env::Maze& maze, const env::Pose& pose, Rng& rng) {
    const env::Grid& grid = maze.grid;
    const env::GridSearch reached = env::search_standable(grid, {pose.x, pose.y});
    if (reached.order.size() < 2) return;
    const int cell = reached.order[static_cast<std::size_t>(rng.uniform_int(1, static_cast<std::int64_t>(reached.order.size()) - 1))];
    for (const env::Vec2& step : env::path_to(grid, reached, cell)) path_.push_back(step);
  }

  std::deque<env::Vec2> path_;
};

// Forward-biased random walk confined to the room interior the walk stands in: a forward step
// that would leave it becomes a turn, so a place sequence never crosses a room boundary.
class RoomWalk final : public Behaviour {
 public:
  explicit RoomWalk(double forward_probability) : forward_probability_(forward_probability) {}
  Action next(const env::Environment& environment, Rng& rng) override {
    const env::Pose pose = environment.ground_truth().pose;
    const env::Maze& maze = environment.maze();
    const env::Vec2 f = env::direction_vector(pose.dir);
    const int room = maze.room_at(pose.x, pose.y);
    const bool stays = room >= 0 && maze.room_at(pose.x + f.x, pose.y + f.y) == room;
    if (stays && rng.uniform() < forward_probability_) return Action::Forward;
    return random_turn(rng);
  }

 private:
  double forward_probability_;
};

// The forward-biased walk of a place as the agent keeps one: its room and the corridors leaving
// it, up to the next room's first cell, which belongs to the next place. Started in a corridor
// (facing a room, as the reference's starts are), the room is the one faced, walked into first.
class PlaceWalk final : public Behaviour {
 public:
  explicit PlaceWalk(double forward_probability) : forward_probability_(forward_probability) {}
  Action next(const env::Environment& environment, Rng& rng) override {
    const env::Pose pose = environment.ground_truth().pose;
    const env::Maze& maze = environment.maze();
    if (allowed_.empty()) room_ = bound(maze, pose);
    const env::Vec2 f = env::direction_vector(pose.dir);
    const env::Vec2 ahead{pose.x + f.x, pose.y + f.y};
    const bool stays = maze.grid.in_bounds(ahead.x, ahead.y) && allowed_[static_cast<std::size_t>(maze.grid.index(ahead.x, ahead.y))];
    // Straight in first, as the agent enters a room: a walk that turned in the corridor would
    // spend its views facing the corridor's walls.
    if (!entered_ && maze.room_at(pose.x, pose.y) == room_) entered_ = true;
    if (!entered_ && stays) return Action::Forward;
    if (stays && rng.uniform() < forward_probability_) return Action::Forward;
    return random_turn(rng);
  }

 private:
  // A corridor is 5 cells between two rooms' interiors (REFERENCE.md §1.3).
  static constexpr int kCorridorCells = 5;

  // Marks the cells the walk may stand on; returns the room, -1 when it faces none.
  int bound(const env::Maze& maze, const env::Pose& pose) {
    const env::Grid& grid = maze.grid;
    allowed_.assign(static_cast<std::size_t>(grid.width() * grid.height()), false);
    int room = maze.room_at(pose.x, pose.y);
    const env::Vec2 f = env::direction_vector(pose.dir);
    for (int k = 1; room < 0 && k <= kCorridorCells; ++k) room = maze.room_at(pose.x + k * f.x, pose.y + k * f.y);
    if (room < 0) return room;  // faces no room: the walk only turns
    // Breadth-first from the room's interior over the standable cells of no room, as deep as a
    // corridor is long.
    std::vector<env::Vec2> layer;
    const auto interior = std::find_if(maze.rooms.begin(), maze.rooms.end(), [room](const env::Room& r) { return r.id == room; });
    if (interior == maze.rooms.end()) return -1;
    // The interior's bounding box; a hand-made map's room need not fill it.
    for (int y = interior->y0; y <= interior->y1; ++y)
      for (int x = interior->x0; x <= interior->x1; ++x)
        if (maze.room_at(x, y) == room) {
          allowed_[static_cast<std::size_t>(grid.index(x, y))] = true;
          layer.push_back({x, y});
        }
    for (int depth = 0; depth < kCorridorCells; ++depth) {
      std::vector<env::Vec2> next;
      for (const env::Vec2& c : layer)
        for (const env::Vec2 d : env::kDirectionVectors) {
          const env::Vec2 q{c.x + d.x, c.y + d.y};
          if (!grid.in_bounds(q.x, q.y) || maze.room_at(q.x, q.y) >= 0 || !env::is_standable(grid.at(q.x, q.y))) continue;
          const auto k = static_cast<std::size_t>(grid.index(q.x, q.y));
          if (allowed_[k]) continue;
          allowed_[k] = true;
          next.push_back(q);
        }
      layer = std::move(next);
    }
    return room;
  }

  double forward_probability_;
  std::vector<bool> allowed_;
  int room_ = -1;
  bool entered_ = false;
};

}  // namespace

const char* behaviour_name(BehaviourKind kind) { return kNames[static_cast<int>(kind)]; }

std::optional<BehaviourKind> parse_behaviour(const std::string& name) {
  for (int i = 0; i < kBehaviours; ++i)
    if (name == kNames[i]) return static_cast<BehaviourKind>(i);
  return std::nullopt;
}

std::unique_ptr<Behaviour> make_behaviour(BehaviourKind kind, double forward_probability) {
  switch (kind) {
    case BehaviourKind::Random:
      return std::make_unique<RandomWalk>(1.0 / 3.0);  // uniform over forward, left, right
    case BehaviourKind::ForwardRandom:
      return std::make_unique<RandomWalk>(forward_probability);
    case BehaviourKind::Bounce:
      return std::make_unique<BounceWalk>();
    case BehaviourKind::ShortestPath:
      return std::make_unique<ShortestPathWalk>();
    case BehaviourKind::RoomWalk:
      return std::make_unique<RoomWalk>(forward_probability);
    case BehaviourKind::PlaceWalk:
      return std::make_unique<PlaceWalk>(forward_probability);
  }
  return nullptr;
}

}  // namespace haif::training
