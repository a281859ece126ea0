#pragma once
// The evaluation suites (docs/EVALUATION.md defines each from the paper) and how one episode of
// a suite is identified, built and budgeted.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "haif/env/maze.hpp"
#include "haif/perturb/perturb_spec.hpp"

namespace haif::eval {

enum class Suite {
  Exploration,    // see >= 90 % of the observable cells within the budget
  Goal,           // reach the white tile in an unknown maze
  GoalWithPrior,  // explore, be put back at the start, then reach the white tile
  Aliasing,       // the aliased 2x2 map: explore, be moved to an unknown pose, reach the white tile
  ExploreThenGoal,  // explore until 90 % is seen, then reach the white tile from there
  Repaint,          // goal-with-prior, but the goal's room changes its floor colour while the agent is away
  DoorCloses,       // goal-with-prior, but a door on the shortest way to the goal is walled up while the agent is away
  Detour,           // Tolman's detour maze: explore, then trials from the start with the map's block walled up
};

const char* suite_name(Suite suite);  // "exploration", "goal", "goal-with-prior", "aliasing", "explore-then-goal", "repaint", "door-closes", "detour"
// Throws UsageError listing the suites.
Suite parse_suite(const std::string& name);
bool has_exploration_phase(Suite suite);
bool has_goal_phase(Suite suite);
// Walks to the goal an episode makes: none for exploration, 3 for the detour suite's trials (the
// first may meet the block, the others show whether the agent remembers it), else 1.
int goal_walks(Suite suite);

// The step budget of each phase: rows * cols * room_tiles * 18 (REFERENCE.md §9); for a hand-made
// map, rooms * room side * 18.
int step_budget(const env::Maze& maze);

// One maze of a run: a generated configuration, or a map file (aliasing).
struct MazeSource {
  std::string label;  // "4x5", or the map's file stem
  env::MazeConfig config;
  std::string map_path;  // set for a map file
};

// The aliasing suite's default map, env/maps/aliased_2x2.map of the source tree.
std::string default_aliasing_map();
// The detour suite's default maps: env/maps/tolman_detour.map (no block), _a.map and _b.map.
std::vector<std::string> default_detour_maps();
// The maps a suite runs on when none is given (aliasing, detour); none for the others.
std::vector<std::string> default_maps(Suite suite);

// The maze of an episode. For a map file the seed draws the start pose among the reachable poses
// inside rooms (the map's own start for seed 0), so that seeds give different episodes; for the
// detour suite, whose trials start in the map's start room, among the poses of that room only.
env::Maze build_maze(const MazeSource& source, std::uint64_t seed, Suite suite);

// A reachable pose inside a room, drawn from `seed` (the aliasing suite's relocation target).
env::Pose random_room_pose(const env::Maze& maze, std::uint64_t seed);
// The same, among the poses inside one room (-1: any room).
env::Pose random_pose_in_room(const env::Maze& maze, int room, std::uint64_t seed);

// The configuration an episode's key and summary name: the maze's label, and for a perturbed
// episode "LABEL~TAG" (PerturbSpec::tag, e.g. "3x3~moderate-1a2b3c4d"), so that results with
// and without a perturbation, or with two different ones, never share a key or a summary row.
std::string config_label(const MazeSource& maze, const perturb::PerturbSpec& perturb);

// Unique key of an episode: "agent/suite/config/seed", or "agent@variant/suite/config/seed" when
// the agent runs with options (a hash of them), so that two configurations of one agent never
// share a key.
std::string episode_key(const std::string& agent, Suite suite, const std::string& config, std::uint64_t seed,
                        const std::string& variant = "");
// The variant of a set of agent options: "" for none, else 10 hex digits of their SHA-256.
std::string options_variant(const nlohmann::json& options);

// Seeds "100000:100050" (half-open) or "7"; throws UsageError otherwise.
std::vector<std::uint64_t> parse_seed_range(const std::string& text);

// A stable 64-bit hash of a name (FNV-1a), for per-agent seed streams.
std::uint64_t name_hash(const std::string& name);

}  // namespace haif::eval
