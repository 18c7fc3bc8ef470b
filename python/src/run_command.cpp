// _kneering.run: one kneering-cli command in-process (cli_run.hpp), and the
// timing of the same in C++ for bench/bench_python.py.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "interruptible.hpp"

namespace py = pybind11;

namespace kneering::python {

void bind_run_command(py::module_& m) {
  m.def(
      "run",
      [](const std::vector<std::string>& args) {
        const cli::CapturedRun r = run_interruptible([args] { return cli::run_cli_captured(args); });
        return py::make_tuple(r.exit_code, py::bytes(r.out), py::bytes(r.err), r.needs_draw_executable);
      },
      py::arg("args"),
      "Runs `kneering-cli ARGS...` in this process (same parser and code as the CLI) with the GIL\n"
      "released; returns (exit_code, stdout bytes, stderr bytes, needs_draw_executable).\n"
      "KeyboardInterrupt stops explore and gait within a second.");
  m.def(
      "time_run",
      [](const std::vector<std::string>& args, int repeats) {
        const py::gil_scoped_release nogil;
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < repeats; ++i) (void)cli::run_cli_captured(args);
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeats;
      },
      py::arg("args"), py::arg("repeats") = 1,
      "Seconds per run of `kneering-cli ARGS...` in-process, timed in C++ (no Python), for the benchmark.");
}

}  // namespace kneering::python
