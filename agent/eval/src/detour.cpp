#include "detour.hpp"

#include <algorithm>
#include <deque>
#include <set>

#include "haif/core/error.hpp"

namespace haif::eval {
namespace {

// Room moves from `from` to `to` over the doors not in `walled`, never entering `avoid`; -1 when
// there is no way.
int room_moves(const env::Maze& maze, int from, int to, int avoid, const std::vector<env::Vec2>& walled) {
  const int rooms = static_cast<int>(maze.rooms.size());
  std::vector<std::vector<int>> next(static_cast<std::size_t>(rooms));
  for (const env::Door& d : maze.doors) {
    if (d.room_a < 0 || d.room_b < 0 || std::find(walled.begin(), walled.end(), d.position) != walled.end()) continue;
    next[static_cast<std::size_t>(d.room_a)].push_back(d.room_b);
    next[static_cast<std::size_t>(d.room_b)].push_back(d.room_a);
  }
  std::vector<int> distance(static_cast<std::size_t>(rooms), -1);
  std::deque<int> queue{from};
  distance[static_cast<std::size_t>(from)] = 0;
  while (!queue.empty()) {
    const int room = queue.front();
    queue.pop_front();
    if (room == to) return distance[static_cast<std::size_t>(room)];
    for (const int n : next[static_cast<std::size_t>(room)]) {
      if (n == avoid || distance[static_cast<std::size_t>(n)] >= 0) continue;
      distance[static_cast<std::size_t>(n)] = distance[static_cast<std::size_t>(room)] + 1;
      queue.push_back(n);
    }
  }
  return -1;
}

}  // namespace

std::vector<DetourPath> detour_paths(const env::Maze& maze, int start_room) {
  const auto goal = maze.main_goal();
  const int goal_room = goal ? maze.room_at(goal->position.x, goal->position.y) : -1;
  if (start_room < 0 || goal_room < 0) throw Error("detour: the start and the goal must lie in rooms");
  std::set<int> first_rooms;
  for (const env::Door& d : maze.doors) {
    if (d.room_a == start_room && d.room_b >= 0) first_rooms.insert(d.room_b);
    if (d.room_b == start_room && d.room_a >= 0) first_rooms.insert(d.room_a);
  }
  std::vector<DetourPath> paths;
  for (const int room : first_rooms) {
    const int moves = room_moves(maze, room, goal_room, start_room, {});
    if (moves < 0) continue;  // a dead end is no path
    DetourPath p;
    p.first_room = room;
    p.room_moves = 1 + moves;
    p.blocked = room_moves(maze, room, goal_room, start_room, maze.blocks) < 0;
    paths.push_back(p);
  }
  if (paths.empty()) throw Error("detour: no way out of the start room reaches the goal");
  std::stable_sort(paths.begin(), paths.end(), [](const DetourPath& a, const DetourPath& b) { return a.room_moves < b.room_moves; });
  return paths;
}

DetourTrials::DetourTrials(const env::Maze& maze, int start_room) : paths_(detour_paths(maze, start_room)), start_room_(start_room) {
  for (const env::Vec2 b : maze.blocks) block_cells_.push_back(maze.grid.index(b.x, b.y));
}

void DetourTrials::begin_trial() {
  trials_.emplace_back();
  last_room_ = -1;  // put back at the start: no walk leads on from before
}

void DetourTrials::observe(int room, const std::vector<int>& visible_cells) {
  if (trials_.empty()) return;
  if (room >= 0) {
    if (last_room_ == start_room_ && room != start_room_) {
      for (std::size_t k = 0; k < paths_.size(); ++k) {
        if (paths_[k].first_room != room) continue;
        trials_.back().choices.push_back(static_cast<int>(k) + 1);
        trials_.back().after_block_seen.push_back(block_seen_);
        trials_.back().after_block_met.push_back(block_met_);
      }
    }
    last_room_ = room;
  }
  for (const int cell : visible_cells) block_seen_ = block_seen_ || is_block(cell);
}

bool DetourTrials::is_block(int cell) const { return std::find(block_cells_.begin(), block_cells_.end(), cell) != block_cells_.end(); }

void DetourTrials::bumped_into(int cell) {
  if (!trials_.empty()) block_met_ = block_met_ || is_block(cell);
}

void DetourTrials::end_trial(bool success, const std::string& failure, int steps, int oracle_steps) {
  if (trials_.empty()) return;
  trials_.back().oracle_steps = oracle_steps;
  trials_.back().success = success;
  trials_.back().failure = failure;
  trials_.back().steps = steps;
}

void DetourTrials::write(nlohmann::json& r) const {
  nlohmann::json paths = nlohmann::json::array();
  for (const DetourPath& p : paths_) paths.push_back({{"first_room", p.first_room}, {"room_moves", p.room_moves}, {"blocked", p.blocked}});
  r["detour_paths"] = paths;
  nlohmann::json trials = nlohmann::json::array();
  std::vector<int> chosen(paths_.size(), 0), chosen_after(paths_.size(), 0), chosen_after_met(paths_.size(), 0), first_choice(paths_.size(), 0);
  for (const Trial& t : trials_) {
    trials.push_back({{"success", t.success},
                      {"failure", t.success ? nlohmann::json() : nlohmann::json(t.failure)},
                      {"steps", t.steps},
                      {"oracle_steps", t.oracle_steps >= 0 ? nlohmann::json(t.oracle_steps) : nlohmann::json()},
                      {"choices", t.choices},
                      {"choices_after_block_seen", t.after_block_seen},
                      {"choices_after_block_met", t.after_block_met}});
    for (std::size_t i = 0; i < t.choices.size(); ++i) {
      const auto k = static_cast<std::size_t>(t.choices[i] - 1);
      ++chosen[k];
      if (t.after_block_seen[i]) ++chosen_after[k];
      if (t.after_block_met[i]) ++chosen_after_met[k];
      if (i == 0) ++first_choice[k];
    }
  }
  r["detour_trials"] = trials;
  r["detour_block_seen"] = block_seen_;
  r["detour_block_met"] = block_met_;
  r["detour_choices"] = chosen;                     // per path: every walk out of the start room
  r["detour_choices_after_block_seen"] = chosen_after;
  r["detour_choices_after_block_met"] = chosen_after_met;
  r["detour_first_choices"] = first_choice;         // per path: each trial's first walk out
}

}  // namespace haif::eval
