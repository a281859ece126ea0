#pragma once
// What every environment of a Python RoomMazeEnv or VectorEnv (and of the RL learner's rollouts) shares: the maze config (or one
// fixed maze from a map file), the observation kind and the episode-end rule.
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "haif/env/environment.hpp"
#include "haif/env/maze.hpp"
#include "haif/perturb/perturb_spec.hpp"

namespace haif::vector_env {

enum class ObservationKind { Rgb, Symbolic, Both };

// "rgb", "symbolic" or "both"; throws UsageError naming the value.
ObservationKind parse_observation_kind(const std::string& name);

struct EnvSpec {
  env::MazeConfig config;
  std::optional<env::Maze> map;  // a hand-made maze: every episode starts on it, whatever the seed
  ObservationKind observation = ObservationKind::Rgb;
  // gymnasium's `terminated` on reaching the white tile; with false only the step budget ends an
  // episode (the reference's behaviour: the agent may walk on after reaching the goal).
  bool terminate_on_goal = true;
  // With seed_count > 0, the seeds of episodes reset without a seed wrap into
  // [seed_first, seed_first + seed_count): a fixed training set of mazes (the RL learner's).
  // The Python envs leave it 0: their seeds run on without end.
  std::uint64_t seed_first = 0;
  std::uint64_t seed_count = 0;
  // What the agent gets, perturbed (docs/ROBUSTNESS.md): the RGB view, odometry and motion
  // returned by the Python envs, seeded per episode by perturbation_seed(maze seed), as in the
  // harness. The symbolic view and ground truth stay exact. The RL learner leaves it off.
  perturb::PerturbSpec perturb;

  env::RenderMode render_mode() const {
    return observation == ObservationKind::Symbolic ? env::RenderMode::SymbolicOnly : env::RenderMode::Rgb;
  }
};

// The arguments of the Python constructors, before validation.
struct EnvArguments {
  std::optional<int> rows, cols, room_size, max_steps;
  // A maze config: a JSON object with the MazeConfig keys (docs/ENVIRONMENT.md), or the path of a
  // JSON file whose "maze" section holds them (the command line's --config) or that holds them bare.
  std::optional<nlohmann::json> config_object;
  std::optional<std::string> config_path;
  std::optional<std::string> map_path;  // text map file (docs/MAP_FORMAT.md)
  std::string observation = "rgb";
  bool terminate_on_goal = true;
  std::optional<std::string> perturb;  // spec text: "moderate", "noise=16,drop=0.05", ...
};

// Validates and merges: the config first, then rows/cols/room_size/max_steps over it. Throws
// ConfigError, FormatError or UsageError with a one-line message.
EnvSpec make_env_spec(const EnvArguments& arguments);

}  // namespace haif::vector_env
