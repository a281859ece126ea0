#include <random>

#include "bindings.hpp"
#include "haif/core/error.hpp"
#include "haif/env/map_file.hpp"

namespace haif::python {

namespace {

std::string first_line(std::string text) {
  const auto newline = text.find('\n');
  if (newline != std::string::npos) text.resize(newline);
  return text;
}

std::optional<std::string> path_argument(const py::object& value) {
  if (value.is_none()) return std::nullopt;
  return py::str(py::module_::import("os").attr("fspath")(value)).cast<std::string>();
}

}  // namespace

EnvArguments env_arguments(std::optional<int> rows, std::optional<int> cols, std::optional<int> room_size,
                           std::optional<int> max_steps, const py::object& config, const py::object& map,
                           const std::string& observation, bool terminate_on_goal, const std::optional<std::string>& perturb) {
  EnvArguments a;
  a.perturb = perturb;
  a.rows = rows;
  a.cols = cols;
  a.room_size = room_size;
  a.max_steps = max_steps;
  a.observation = observation;
  a.terminate_on_goal = terminate_on_goal;
  if (py::isinstance<py::dict>(config)) {
    // Through JSON text: the C++ reader then checks keys and types exactly as for a file.
    const std::string text = py::module_::import("json").attr("dumps")(config).cast<std::string>();
    a.config_object = nlohmann::json::parse(text);
  } else if (!config.is_none()) {
    if (!py::isinstance<py::str>(config) && !py::hasattr(config, "__fspath__")) {
      throw UsageError("config: expected None, a dict of maze keys or the path of a JSON file");
    }
    a.config_path = path_argument(config);
  }
  a.map_path = path_argument(map);
  return a;
}

std::uint64_t seed_argument(const std::optional<std::int64_t>& seed, const char* name) {
  if (!seed) {
    std::random_device entropy;
    return std::uniform_int_distribution<std::uint64_t>(0, 99999)(entropy);
  }
  if (*seed < 0) throw UsageError(std::string(name) + ": expected a non-negative integer, got " + std::to_string(*seed));
  return static_cast<std::uint64_t>(*seed);
}

std::optional<std::uint64_t> optional_seed(const std::optional<std::int64_t>& seed) {
  if (!seed) return std::nullopt;
  return seed_argument(seed);
}

void check_reset_options(const py::object& options) {
  if (options.is_none()) return;
  if (!py::isinstance<py::dict>(options)) throw UsageError("options: expected None or a dict");
  for (const auto& item : options.cast<py::dict>()) {
    throw UsageError("options: unknown key '" + py::str(item.first).cast<std::string>() + "' (reset takes no options yet)");
  }
}

py::dict maze_dict(const env::Maze& maze) {
  const int w = maze.grid.width(), h = maze.grid.height();
  py::array_t<std::uint8_t> grid({h, w, 3});
  auto cells = grid.mutable_unchecked<3>();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const env::Cell c = maze.grid.at(x, y);
      cells(y, x, 0) = static_cast<std::uint8_t>(c.object);
      cells(y, x, 1) = static_cast<std::uint8_t>(c.colour);
      cells(y, x, 2) = c.state;
    }
  py::list goals, rooms, doors;
  for (const auto& g : maze.goals) goals.append(py::make_tuple(env::colour_name(g.room_colour), g.position.x, g.position.y));
  for (const auto& r : maze.rooms) {
    py::dict room;
    room["id"] = r.id;
    room["colour"] = env::colour_name(r.colour);
    room["interior"] = py::make_tuple(r.x0, r.y0, r.x1, r.y1);
    rooms.append(room);
  }
  for (const auto& d : maze.doors) doors.append(py::make_tuple(d.position.x, d.position.y, d.room_a, d.room_b));
  py::dict out;
  out["seed"] = maze.seed;
  out["width"] = w;
  out["height"] = h;
  out["grid"] = grid;
  out["start"] = py::make_tuple(maze.start.x, maze.start.y, maze.start.dir);
  out["goals"] = goals;
  out["rooms"] = rooms;
  out["doors"] = doors;
  out["max_steps"] = maze.config.effective_max_steps();
  return out;
}

const InfoKeys& info_keys() {
  // Never freed: destroying Python objects after the interpreter has finalised would crash.
  static const InfoKeys* keys = new InfoKeys{py::str("odometry"),      py::str("motion"),      py::str("collision"),
                                             py::str("step"),          py::str("seed"),        py::str("pose"),
                                             py::str("room"),          py::str("visible_cells"), py::str("open_doors"),
                                             py::str("rgb"),           py::str("symbolic"),    py::str("final_obs"),
                                             py::str("_final_obs"),   py::str("final_info"),  py::str("_final_info"),
                                             py::str("episode_return"), py::str("episode_length")};
  return *keys;
}

void bind_errors(py::module_& m) {
  // One exception type for every haif failure, a ValueError because each one is a bad argument,
  // a bad file or a bad config; its message is the C++ error's first line.
  static py::exception<haif::Error> error(m, "Error", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const haif::Error& e) {
      PyErr_SetString(error.ptr(), first_line(e.what()).c_str());
    } catch (const nlohmann::json::exception& e) {
      PyErr_SetString(error.ptr(), ("config: " + first_line(e.what())).c_str());
    }
  });
  m.def("load_map", [](const py::object& path) { return maze_dict(env::load_map(path_argument(path).value())); }, py::arg("path"),
        "Reads a text map file (docs/MAP_FORMAT.md) and returns the maze as a dict (grid, start, goals, rooms, doors).");
  m.def(
      "generate_maze",
      [](std::int64_t seed, std::optional<int> rows, std::optional<int> cols, std::optional<int> room_size, const py::object& config) {
        const EnvSpec spec = make_env_spec(env_arguments(rows, cols, room_size, std::nullopt, config, py::none(), "rgb", true));
        return maze_dict(env::generate_maze(spec.config, seed_argument(seed)));
      },
      py::arg("seed"), py::arg("rows") = py::none(), py::arg("cols") = py::none(), py::arg("room_size") = py::none(),
      py::arg("config") = py::none(), "The maze of a seed, as the C++ side and the reference build it, as a dict.");
}

}  // namespace haif::python
