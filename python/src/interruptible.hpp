#pragma once
// Runs work on a worker thread with the GIL released; the calling thread
// waits in short slices and checks Python's signals, so that Ctrl-C (in a
// notebook: interrupt the kernel) stops a long command within a second:
// on KeyboardInterrupt it sets the commands' interrupt flag (cli_run.hpp),
// waits for the worker to stop, and re-raises.
//
// The workers are kept (worker_pool.hpp): a thread made per call got a
// fresh malloc arena each time, which glibc trims back to the OS after the
// call, so every call paid its page faults again (2x the C++ time of a
// ring sweep, docs/PYTHON.md).
#include <pybind11/pybind11.h>

#include <chrono>
#include <future>

#include "cli_run.hpp"
#include "worker_pool.hpp"

namespace kneering::python {

template <class F>
auto run_interruptible(F work) {
  namespace py = pybind11;
  auto done = worker_pool().submit(std::move(work));
  bool interrupted = false;
  for (;;) {
    {
      const py::gil_scoped_release nogil;
      if (done.wait_for(std::chrono::milliseconds(50)) == std::future_status::ready) break;
    }
    if (!interrupted && PyErr_CheckSignals() != 0) interrupted = true;  // the error stays set
    if (interrupted) cli::interrupt_requested() = true;
  }
  if (interrupted) {
    try {
      done.get();  // what the worker threw is dropped: the interrupt wins
    } catch (...) {
    }
    throw py::error_already_set();
  }
  return done.get();
}

}  // namespace kneering::python
