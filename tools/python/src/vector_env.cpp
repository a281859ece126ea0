// haif._haif.VectorEnv: n environments stepped by C++ threads in one call, without the GIL. All
// outputs live in arrays allocated once; step() returns those same arrays every call (as
// gymnasium's vector envs with copy=False), so the hot path creates no per-env Python object.
#include <algorithm>
#include <memory>
#include <string>

#include "bindings.hpp"
#include "haif/core/error.hpp"
#include "haif/vector_env/vector_core.hpp"

namespace haif::python {
namespace {

class VectorEnv {
 public:
  VectorEnv(const EnvSpec& spec, int n, std::uint64_t seed, int threads)
      : core_(std::make_shared<const EnvSpec>(spec), n, seed, threads),
        reward_(n), terminated_(n), truncated_(n), has_final_(n), collision_(n), odometry_({n, 3}), motion_({n, 2}),
        step_(n), seed_(n), final_return_(n), final_length_(n) {
    const ObservationKind kind = spec.observation;
    if (kind != ObservationKind::Symbolic) {
      rgb_ = py::array_t<std::uint8_t>({n, env::kViewPixels, env::kViewPixels, 3});
      final_rgb_ = py::array_t<std::uint8_t>({n, env::kViewPixels, env::kViewPixels, 3});
      buffers_.rgb = rgb_.mutable_data();
      buffers_.final_rgb = final_rgb_.mutable_data();
    }
    if (kind != ObservationKind::Rgb) {
      symbolic_ = py::array_t<std::uint8_t>({n, env::kViewTiles, env::kViewTiles, 3});
      final_symbolic_ = py::array_t<std::uint8_t>({n, env::kViewTiles, env::kViewTiles, 3});
      buffers_.symbolic = symbolic_.mutable_data();
      buffers_.final_symbolic = final_symbolic_.mutable_data();
    }
    buffers_.reward = reward_.mutable_data();
    buffers_.terminated = terminated_.mutable_data();
    buffers_.truncated = truncated_.mutable_data();
    buffers_.has_final = has_final_.mutable_data();
    buffers_.collision = collision_.mutable_data();
    buffers_.odometry = odometry_.mutable_data();
    buffers_.motion = motion_.mutable_data();
    buffers_.step = step_.mutable_data();
    buffers_.seed = seed_.mutable_data();
    buffers_.final_episode_return = final_return_.mutable_data();
    buffers_.final_episode_length = final_length_.mutable_data();
    // Rows of final_* are written only when an episode ends: zero until then, not heap garbage.
    if (buffers_.final_rgb != nullptr) std::fill_n(buffers_.final_rgb, final_rgb_.size(), std::uint8_t{0});
    if (buffers_.final_symbolic != nullptr) std::fill_n(buffers_.final_symbolic, final_symbolic_.size(), std::uint8_t{0});
    std::fill_n(buffers_.final_episode_return, n, 0.0);
    std::fill_n(buffers_.final_episode_length, n, 0);
    // A step rewrites only the tiles of a view that changed (VectorCore), so a view written from
    // Python would stay wrong: the RGB array is read-only (np.array(obs) makes a writable copy).
    if (rgb_) rgb_.attr("setflags")(py::arg("write") = false);
    observation_ = kind == ObservationKind::Rgb ? py::object(rgb_) : kind == ObservationKind::Symbolic ? py::object(symbolic_) : py::object();
    final_observation_ = kind == ObservationKind::Rgb ? py::object(final_rgb_)
                         : kind == ObservationKind::Symbolic ? py::object(final_symbolic_) : py::object();
    actions_ = std::vector<std::int64_t>(n, 0);
  }

  py::tuple reset(const std::optional<std::int64_t>& seed, const py::object& options) {
    check_reset_options(options);
    const auto s = optional_seed(seed);
    {
      py::gil_scoped_release release;
      core_.reset(s, buffers_);
    }
    return py::make_tuple(observation(), info());
  }

  py::tuple step(const py::object& actions) {
    read_actions(actions);
    {
      py::gil_scoped_release release;
      core_.step(actions_.data(), buffers_);
    }
    return py::make_tuple(observation(), reward_, terminated_, truncated_, info());
  }

  const VectorCore& core() const { return core_; }

 private:
  // Accepts any integer array-like of shape (n,): a list, a numpy array of any integer type, a
  // CPU torch tensor. A float array is refused rather than truncated.
  void read_actions(const py::object& actions) {
    py::array array = py::array::ensure(actions);
    if (!array) throw UsageError("actions: expected an integer array of shape (" + std::to_string(core_.size()) + ",)");
    const char kind = array.dtype().kind();
    if (kind != 'i' && kind != 'u') {
      throw UsageError("actions: expected integers, got an array of dtype " + py::str(array.dtype()).cast<std::string>());
    }
    if (array.ndim() != 1 || array.shape(0) != core_.size()) {
      std::string shape;
      for (py::ssize_t d = 0; d < array.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(array.shape(d));
      if (array.ndim() == 1) shape += ",";  // Python's spelling of a 1-tuple
      throw UsageError("actions: expected shape (" + std::to_string(core_.size()) + ",), got (" + shape + ")");
    }
    const auto values = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(array);
    const std::int64_t* data = values.data();
    for (int i = 0; i < core_.size(); ++i) {
      if (data[i] < 0 || data[i] >= env::kActionCount) {
        throw UsageError("actions[" + std::to_string(i) + "]: expected 0 (left), 1 (right), 2 (forward) or 3 (no-op), got " +
                         std::to_string(data[i]));
      }
      actions_[i] = data[i];
    }
  }

  py::object observation() const {
    if (observation_) return observation_;
    py::dict both;
    both[info_keys().rgb] = rgb_;
    both[info_keys().symbolic] = symbolic_;
    return std::move(both);
  }

  py::dict info() const {
    const InfoKeys& k = info_keys();
    py::dict info;
    info[k.odometry] = odometry_;
    info[k.motion] = motion_;
    info[k.collision] = collision_;
    info[k.step] = step_;
    info[k.seed] = seed_;
    info[k.final_obs_mask] = has_final_;
    if (final_observation_) {
      info[k.final_obs] = final_observation_;
    } else {
      py::dict both;
      both[k.rgb] = final_rgb_;
      both[k.symbolic] = final_symbolic_;
      info[k.final_obs] = both;
    }
    py::dict final_info;
    final_info[k.episode_return] = final_return_;
    final_info[k.episode_length] = final_length_;
    info[k.final_info] = final_info;
    info[k.final_info_mask] = has_final_;
    return info;
  }

  VectorCore core_;
  VectorBuffers buffers_;
  std::vector<std::int64_t> actions_;
  py::array_t<std::uint8_t> rgb_, final_rgb_, symbolic_, final_symbolic_;
  py::array_t<double> reward_;
  py::array_t<bool> terminated_, truncated_, has_final_, collision_;
  py::array_t<std::int32_t> odometry_, motion_, step_;
  py::array_t<std::uint64_t> seed_;
  py::array_t<double> final_return_;
  py::array_t<std::int32_t> final_length_;
  py::object observation_, final_observation_;  // null for "both" (a dict is built per call)
};

}  // namespace

void bind_vector_env(py::module_& m) {
  py::class_<VectorEnv>(m, "VectorEnv", py::dynamic_attr(), R"doc(
n room-maze environments stepped together in C++ threads (docs/PYTHON.md). Env i plays the mazes
of seeds seed+i, seed+i+n, seed+i+2n, ...; an env whose episode ended is reset in the same step
(its last observation in info['final_obs'] and its return and length in info['final_info'], where
info['_final_obs'] is true: gymnasium 1.x's AutoresetMode.SAME_STEP).
step() and reset() return the same preallocated arrays every call: copy what you keep.)doc")
      .def(py::init([](int n, std::optional<int> rows, std::optional<int> cols, std::optional<int> room_size,
                       const std::optional<std::int64_t>& seed, const std::string& observation, std::optional<int> max_steps,
                       const py::object& config, const py::object& map, bool terminate_on_goal, int num_threads,
                       const std::optional<std::string>& perturb) {
             const EnvSpec spec =
                 make_env_spec(env_arguments(rows, cols, room_size, max_steps, config, map, observation, terminate_on_goal, perturb));
             return std::make_unique<VectorEnv>(spec, n, seed_argument(seed), num_threads);
           }),
           py::arg("n"), py::arg("rows") = py::none(), py::arg("cols") = py::none(), py::arg("room_size") = py::none(),
           py::arg("seed") = py::none(), py::arg("observation") = "rgb", py::arg("max_steps") = py::none(),
           py::arg("config") = py::none(), py::arg("map") = py::none(), py::arg("terminate_on_goal") = true,
           py::arg("num_threads") = 1, py::arg("perturb") = py::none())
      .def("reset", &VectorEnv::reset, py::arg("seed") = py::none(), py::arg("options") = py::none(),
           "Resets every env (env i on seed+i when a seed is given) -> (obs, info).")
      .def("step", &VectorEnv::step, py::arg("actions"), "-> (obs, rewards, terminated, truncated, info), all (n, ...) arrays")
      .def_property_readonly("num_envs", [](const VectorEnv& v) { return v.core().size(); })
      .def_property_readonly("num_threads", [](const VectorEnv& v) { return v.core().threads(); })
      .def_property_readonly("observation_kind",
                             [](const VectorEnv& v) {
                               const ObservationKind k = v.core().observation_kind();
                               return k == ObservationKind::Rgb ? "rgb" : k == ObservationKind::Symbolic ? "symbolic" : "both";
                             })
      .def("close", [](VectorEnv&) {}, "Nothing to release before the object goes (gymnasium API).");
}

}  // namespace haif::python
