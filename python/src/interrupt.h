#pragma once
// Ctrl-C for long C++ calls made from Python with the GIL released. The C++ loops poll a
// solver::CancelHook; this one answers from an atomic flag, and on the thread that made the
// call (the only one where Python runs signal handlers) it takes the GIL at most every
// kSignalCheckInterval to run PyErr_CheckSignals(). When a handler raises (KeyboardInterrupt),
// the flag is set, every thread of the call sees it, and the loop throws
// solver::WalkCancelled; the call then re-raises the handler's exception in Python.

#include <atomic>
#include <chrono>
#include <optional>
#include <thread>

#include <pybind11/pybind11.h>

#include "gaitscope/solver/walk.h"

namespace gaitscope::python {

class Interrupt {
public:
  static constexpr auto kSignalCheckInterval = std::chrono::milliseconds(50);

  /// Call with the GIL held, on the thread that makes the call.
  Interrupt()
      : caller_(std::this_thread::get_id()),
        // Python runs signal handlers in its main thread only: elsewhere nothing to check.
        signalThread_(PyThread_get_thread_ident() == pybind11::module_::import("threading")
                                                         .attr("main_thread")()
                                                         .attr("ident")
                                                         .cast<unsigned long>()) {}

  /// The hook for the C++ loops (copyable: it refers to this object, which outlives the call).
  solver::CancelHook hook() {
    return [this] { return poll(); };
  }

  /// True once a signal handler has raised.
  bool poll() {
    if (raised_.load(std::memory_order_relaxed))
      return true;
    if (!signalThread_ || std::this_thread::get_id() != caller_)
      return false;
    const auto now = std::chrono::steady_clock::now();
    if (now - lastCheck_ < kSignalCheckInterval)
      return false;
    lastCheck_ = now;
    pybind11::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      error_.emplace(); // fetches the handler's exception; raise() restores it
      raised_.store(true, std::memory_order_relaxed);
    }
    return raised_.load(std::memory_order_relaxed);
  }

  /// Call with the GIL held after solver::WalkCancelled: raises the handler's exception.
  [[noreturn]] void raise() {
    if (error_)
      throw *error_;
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw pybind11::error_already_set();
  }

  /// Runs `work` (with the GIL released by the caller) and turns a cancellation into the
  /// Python exception that caused it.
  template <typename Work> auto run(Work&& work) -> decltype(work()) {
    try {
      pybind11::gil_scoped_release release;
      return work();
    } catch (const solver::WalkCancelled&) {
      raise();
    }
  }

private:
  std::thread::id caller_;
  bool signalThread_;
  std::atomic<bool> raised_{false};
  std::chrono::steady_clock::time_point lastCheck_ = std::chrono::steady_clock::now();
  std::optional<pybind11::error_already_set> error_;
};

} // namespace gaitscope::python
