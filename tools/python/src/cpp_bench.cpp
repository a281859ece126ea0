// haif._haif._cpp_steps_per_second: the same walk as tools/python/bench.py run in C++ alone, so
// that the bench prints, in the same run and under the same load, the ceiling the Python figures
// are measured against.
#include <chrono>

#include "bindings.hpp"
#include "haif/core/rng.hpp"
#include "haif/vector_env/seeded_env.hpp"

namespace haif::python {

void bind_cpp_bench(py::module_& m) {
  m.def(
      "_cpp_steps_per_second",
      [](int rows, int cols, double seconds) {
        EnvArguments arguments;
        arguments.rows = rows;
        arguments.cols = cols;
        const auto spec = std::make_shared<const EnvSpec>(make_env_spec(arguments));
        py::gil_scoped_release release;
        SeededEnv env(spec, 0, 1);
        env.reset(std::nullopt);
        Rng rng(0);
        std::uint64_t steps = 0;
        const auto start = std::chrono::steady_clock::now();
        double elapsed = 0;
        while (elapsed < seconds) {
          for (int k = 0; k < 4096; ++k) {
            const auto r = rng.next_u64() % 10;  // 60 % forward, as the Python walks
            const StepOutcome outcome = env.step(r < 6 ? 2 : (r < 8 ? 0 : 1));
            if (outcome.terminated || outcome.truncated) env.reset(std::nullopt);
          }
          steps += 4096;
          elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
        return static_cast<double>(steps) / elapsed;
      },
      py::arg("rows"), py::arg("cols"), py::arg("seconds"), "RGB steps/s of one env stepped from C++ (bench.py's baseline).");
}

}  // namespace haif::python
