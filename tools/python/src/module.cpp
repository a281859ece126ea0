// The compiled part of the `haif` Python package (tools/python/haif/ holds the Python part).
#include "bindings.hpp"

PYBIND11_MODULE(_haif, m) {
  m.doc() = "haif's room-maze environment, compiled (use the `haif` package, not this module)";
  m.attr("__version__") = HAIF_VERSION;
  haif::python::bind_errors(m);
  haif::python::bind_room_maze_env(m);
  haif::python::bind_vector_env(m);
  haif::python::bind_cpp_bench(m);
}
