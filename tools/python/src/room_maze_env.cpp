// haif._haif.RoomMazeEnv: one environment with gymnasium's reset/step. The observation arrays
// are views of the C++ observation (copy=False) or copies of it (copy=True, the default); the
// views are made once, so a step creates no numpy object unless it copies.
#include <cstring>
#include <memory>

#include "bindings.hpp"
#include "haif/core/error.hpp"
#include "haif/env/render.hpp"
#include "haif/perturb/perturbed_observations.hpp"
#include "haif/vector_env/seeded_env.hpp"

namespace haif::python {
namespace {

class RoomMazeEnv {
 public:
  RoomMazeEnv(const EnvSpec& spec, std::uint64_t seed, bool copy, bool ground_truth)
      : core_(std::make_shared<const EnvSpec>(spec), seed, 1), copy_(copy), ground_truth_(ground_truth) {
    // The capsule owns a reference to what the views show (the environment's observation, or the
    // perturbed copy the agent gets), so a view outlives the Python env safely.
    py::capsule base;
    const env::Observation* shown = &core_.environment().observation();
    if (spec.perturb.active()) {
      // The environment starts reset, so its first episode is perturbed from the start as well.
      perturbed_.emplace(spec.perturb, perturb::perturbation_seed(core_.seed()));
      seen_ = std::make_shared<env::Observation>(perturbed_->next(*shown));
      shown = seen_.get();
      auto* owner = new std::shared_ptr<env::Observation>(seen_);
      base = py::capsule(owner, [](void* p) { delete static_cast<std::shared_ptr<env::Observation>*>(p); });
    } else {
      auto* owner = new std::shared_ptr<env::Environment>(core_.shared_environment());
      base = py::capsule(owner, [](void* p) { delete static_cast<std::shared_ptr<env::Environment>*>(p); });
    }
    const env::Observation& obs = *shown;
    rgb_view_ = py::array_t<std::uint8_t>({env::kViewPixels, env::kViewPixels, 3}, obs.rgb.data(), base);
    symbolic_view_ = py::array_t<std::uint8_t>({env::kViewTiles, env::kViewTiles, 3}, obs.symbolic.data(), base);
    // Views handed to Python must not let it write into the environment's observation.
    rgb_view_.attr("setflags")(py::arg("write") = false);
    symbolic_view_.attr("setflags")(py::arg("write") = false);
  }

  py::tuple reset(const std::optional<std::int64_t>& seed, const py::object& options) {
    check_reset_options(options);
    core_.reset(optional_seed(seed));
    if (seen_) {
      // Seeded by the maze, as the harness seeds it: the same episode shows the same pixels here.
      perturbed_.emplace(core_.spec().perturb, perturb::perturbation_seed(core_.seed()));
      *seen_ = perturbed_->next(core_.environment().observation());
    }
    return py::make_tuple(observation(), info());
  }

  py::tuple step(int action) {
    const StepOutcome outcome = core_.step(action);
    if (seen_) *seen_ = perturbed_->next(core_.environment().observation());
    return py::make_tuple(observation(), outcome.reward, outcome.terminated, outcome.truncated, info());
  }

  py::array render() const {
    const env::Environment& e = core_.environment();
    const ImageRGB image = env::render_map(e.current_grid(), e.ground_truth().pose);
    py::array_t<std::uint8_t> out({image.height, image.width, 3});
    std::memcpy(out.mutable_data(), image.pixels.data(), image.pixels.size());
    return out;
  }

  const SeededEnv& core() const { return core_; }

 private:
  py::object one(const py::array_t<std::uint8_t>& view, int side) const {
    if (!copy_) return view;
    // An array made from a pointer without a base owns a copy of the data.
    return py::array_t<std::uint8_t>({side, side, 3}, view.data());
  }

  py::object observation() const {
    switch (core_.spec().observation) {
      case ObservationKind::Rgb:
        return one(rgb_view_, env::kViewPixels);
      case ObservationKind::Symbolic:
        return one(symbolic_view_, env::kViewTiles);
      case ObservationKind::Both: {
        py::dict both;
        both[info_keys().rgb] = one(rgb_view_, env::kViewPixels);
        both[info_keys().symbolic] = one(symbolic_view_, env::kViewTiles);
        return std::move(both);
      }
    }
    return py::none();
  }

  py::dict info() const {
    const InfoKeys& k = info_keys();
    const env::Environment& e = core_.environment();
    const env::Observation& obs = seen_ ? *seen_ : e.observation();
    py::dict info;
    info[k.odometry] = py::make_tuple(obs.odometry.x, obs.odometry.y, obs.odometry.heading);
    info[k.motion] = py::make_tuple(obs.motion.forward, obs.motion.turn);
    info[k.collision] = obs.collision;
    info[k.step] = obs.step;
    info[k.seed] = core_.seed();
    if (ground_truth_) {
      // Evaluation only: an agent that reads these is no longer navigating from its own signals.
      const env::GroundTruth& truth = e.ground_truth();
      info[k.pose] = py::make_tuple(truth.pose.x, truth.pose.y, truth.pose.dir);
      info[k.room] = truth.room;
      py::array_t<std::int32_t> visible(static_cast<py::ssize_t>(truth.visible_cells.size()));
      std::copy(truth.visible_cells.begin(), truth.visible_cells.end(), visible.mutable_data());
      info[k.visible_cells] = visible;
      py::list doors;
      for (const auto& d : truth.open_doors) doors.append(py::make_tuple(d.x, d.y));
      info[k.open_doors] = doors;
    }
    return info;
  }

  SeededEnv core_;
  bool copy_;
  bool ground_truth_;
  std::shared_ptr<env::Observation> seen_;  // with a perturbation: what the agent gets
  std::optional<perturb::PerturbedObservations> perturbed_;
  py::array_t<std::uint8_t> rgb_view_;
  py::array_t<std::uint8_t> symbolic_view_;
};

}  // namespace

void bind_room_maze_env(py::module_& m) {
  py::class_<RoomMazeEnv>(m, "RoomMazeEnv", py::dynamic_attr(), R"doc(
One room-maze environment (docs/PYTHON.md). Observations: 'rgb' a (56, 56, 3) uint8 array, byte
for byte the C++ (and reference) view; 'symbolic' the (7, 7, 3) uint8 (object, colour, state)
view indexed [column, row] as MiniGrid's obs['image']; 'both' a dict of the two. Actions: 0 turn
left, 1 turn right, 2 forward, 3 no-op. seed=None draws a training seed below 100000.)doc")
      .def(py::init([](std::optional<int> rows, std::optional<int> cols, std::optional<int> room_size,
                       const std::optional<std::int64_t>& seed, const std::string& observation, std::optional<int> max_steps,
                       const py::object& config, const py::object& map, bool terminate_on_goal, bool copy, bool ground_truth,
                       const std::optional<std::string>& perturb) {
             const EnvSpec spec =
                 make_env_spec(env_arguments(rows, cols, room_size, max_steps, config, map, observation, terminate_on_goal, perturb));
             return std::make_unique<RoomMazeEnv>(spec, seed_argument(seed), copy, ground_truth);
           }),
           py::arg("rows") = py::none(), py::arg("cols") = py::none(), py::arg("room_size") = py::none(), py::arg("seed") = py::none(),
           py::arg("observation") = "rgb", py::arg("max_steps") = py::none(), py::arg("config") = py::none(),
           py::arg("map") = py::none(), py::arg("terminate_on_goal") = true, py::arg("copy") = true, py::arg("ground_truth") = false,
           py::arg("perturb") = py::none())
      .def("reset", &RoomMazeEnv::reset, py::arg("seed") = py::none(), py::arg("options") = py::none(),
           "Starts an episode on the maze of `seed` (or the next seed) -> (obs, info).")
      .def("step", &RoomMazeEnv::step, py::arg("action"), "-> (obs, reward, terminated, truncated, info)")
      .def("render", &RoomMazeEnv::render, "The whole maze seen from above at 8 px per tile, with the agent (uint8 H x W x 3).")
      .def_property_readonly("seed", [](const RoomMazeEnv& e) { return e.core().seed(); }, "maze seed of the current episode")
      .def_property_readonly("max_steps", [](const RoomMazeEnv& e) { return e.core().environment().maze().config.effective_max_steps(); })
      .def_property_readonly("observation_kind",
                             [](const RoomMazeEnv& e) {
                               const ObservationKind k = e.core().spec().observation;
                               return k == ObservationKind::Rgb ? "rgb" : k == ObservationKind::Symbolic ? "symbolic" : "both";
                             })
      .def_property_readonly("maze", [](const RoomMazeEnv& e) { return maze_dict(e.core().environment().maze()); },
                             "the maze of the current episode as a dict (grid, start, goals, rooms, doors)")
      .def("close", [](RoomMazeEnv&) {}, "Nothing to release (gymnasium API).");
}

}  // namespace haif::python
