#pragma once
// The `detour` suite (Tolman's detour maze; tools/detour_maps.py): the ways out of the start room,
// which of them the map's blocks cut, and the paths an agent chose on its trials. A path is named
// by the room it leaves the start room into; path 1 is the one with the fewest room moves to the
// goal's room on the open maze, path 2 the next, and so on. A choice is a walk from the start room
// into a path's first room. Two readings of whether the agent knew of the block when it chose: the
// walled-up door had been in its view (the environment's own occlusion) at an earlier step of the
// trials (seen), or a forward step of it had bumped into the door (met, as a rat meets a block).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/env/maze.hpp"

namespace haif::eval {

struct DetourPath {
  int first_room = -1;   // the room it leaves the start room into
  int room_moves = 0;    // to the goal's room on the open maze, never back through the start room
  bool blocked = false;  // the maze's blocks leave no way on from its first room but back
};

// The paths of the maze, in order (path 1 first). Throws Error when the start or the goal lies
// outside a room, or no way out of the start room reaches the goal.
std::vector<DetourPath> detour_paths(const env::Maze& maze, int start_room);

class DetourTrials {
 public:
  DetourTrials(const env::Maze& maze, int start_room);
  void begin_trial();
  // After each step or teleport: the room the agent stands in (-1 in a corridor) and the grid
  // cells in its view.
  void observe(int room, const std::vector<int>& visible_cells);
  // A forward step that collided with the grid cell `cell` (index, as the visible cells).
  void bumped_into(int cell);
  void end_trial(bool success, const std::string& failure, int steps, int oracle_steps);
  // detour_paths (first room, room moves, blocked), detour_trials (each with its choices) and the
  // counts the summary adds up, by both readings.
  void write(nlohmann::json& r) const;

 private:
  struct Trial {
    int oracle_steps = -1;
    bool success = false;
    std::string failure;
    int steps = 0;
    std::vector<int> choices;  // path numbers, from 1
    std::vector<bool> after_block_seen;
    std::vector<bool> after_block_met;
  };
  bool is_block(int cell) const;

  std::vector<DetourPath> paths_;
  std::vector<int> block_cells_;  // grid indices
  int start_room_;
  int last_room_ = -1;
  bool block_seen_ = false;
  bool block_met_ = false;
  std::vector<Trial> trials_;
};

}  // namespace haif::eval
