#pragma once
// Pieces shared by the binding files: argument conversion, the one-line error rule and the
// interned info-dict keys.
#include <cstdint>
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "haif/env/maze.hpp"
#include "haif/vector_env/env_spec.hpp"
#include "haif/vector_env/vector_core.hpp"

namespace haif::python {

namespace py = pybind11;

// The environment core lives in env/vector (haif_vector_env), shared with the RL learner.
using vector_env::EnvArguments;
using vector_env::EnvSpec;
using vector_env::make_env_spec;
using vector_env::ObservationKind;
using vector_env::SeededEnv;
using vector_env::StepOutcome;
using vector_env::VectorBuffers;
using vector_env::VectorCore;

// The constructor keywords common to RoomMazeEnv and VectorEnv.
EnvArguments env_arguments(std::optional<int> rows, std::optional<int> cols, std::optional<int> room_size,
                           std::optional<int> max_steps, const py::object& config, const py::object& map,
                           const std::string& observation, bool terminate_on_goal,
                           const std::optional<std::string>& perturb = std::nullopt);
// None draws a training seed (below 100000, the held-out boundary); otherwise it must be >= 0.
std::uint64_t seed_argument(const std::optional<std::int64_t>& seed, const char* name = "seed");
std::optional<std::uint64_t> optional_seed(const std::optional<std::int64_t>& seed);
// gymnasium's reset options: none are defined yet, so any key is an error rather than ignored.
void check_reset_options(const py::object& options);

// The maze as plain Python data: grid (H, W, 3) uint8 cell triples, start, goals, rooms, doors.
py::dict maze_dict(const env::Maze& maze);

// gymnasium 1.x's names for the same-step auto-reset: final_obs / _final_obs, final_info / _final_info.
struct InfoKeys {
  py::str odometry, motion, collision, step, seed, pose, room, visible_cells, open_doors, rgb, symbolic,
      final_obs, final_obs_mask, final_info, final_info_mask, episode_return, episode_length;
};
const InfoKeys& info_keys();

void bind_errors(py::module_& m);
void bind_room_maze_env(py::module_& m);
void bind_vector_env(py::module_& m);
void bind_cpp_bench(py::module_& m);

}  // namespace haif::python
