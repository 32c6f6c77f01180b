#pragma once
// Shared pieces of the `_tiltlab` module: the world as Python sees it (a tilt::World with
// the name it was read from and its summary computed once), JSON -> Python objects (one
// vocabulary with the program's --json), and running a search off the GIL so that Ctrl-C
// stops it. The binding wraps library calls only; it decides nothing a command decides.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include "tilt/core/limits.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/outcome_json.hpp"
#include "tilt/core/world.hpp"
#include "tilt/io/world_summary.hpp"

namespace tilt::python {

namespace py = pybind11;

/// A world held by Python: immutable once built, so searches may read it off the GIL.
struct PyWorld {
  World world;
  std::string name;  ///< the path it was read from, or "<array>", "<text>", ... (JSON "world")
  mutable std::optional<io::WorldSummary> summary;  ///< components and diameter, computed on demand

  const io::WorldSummary& summarize() const;
};

/// The JSON value as plain Python objects (dict, list, str, int, float, bool, None).
py::object to_python(const nlohmann::json& j);

/// Grid index of a free cell given as (x, y) or (x, y, z); throws InputError naming `what`.
std::int32_t cell_index(const World& w, const py::object& cell, const std::string& what);

/// Called every `poll` while a search runs (GIL held): returns false to stop the search.
/// Raises whatever Python raised in a progress callback or a signal handler.
class Poller {
 public:
  explicit Poller(py::object progress) : progress_(std::move(progress)) {}
  /// Checks for signals (KeyboardInterrupt) and calls the progress callback with the
  /// elapsed seconds; false when the search must stop.
  bool poll(double seconds);
  /// The Python error that stopped the search, if any.
  std::optional<py::error_already_set>& error() { return error_; }

 private:
  py::object progress_;
  std::optional<py::error_already_set> error_;
};

/// Runs `work(stop)` on a worker thread while the calling thread, with the GIL released,
/// wakes every 50 ms to check for Ctrl-C and call `progress(seconds)`. On KeyboardInterrupt
/// (or an exception from the callback, or a False return) it raises `stop` — the worker
/// runs under a Budget::Scope holding it, so every search's Deadline sees it, and the front
/// doors get it in their own Budget — waits for the worker and re-raises the Python error.
/// `work` must not touch Python objects.
template <class Work>
auto run_interruptible(Work work, const py::object& progress) {
  using Result = decltype(work(std::declval<const std::atomic<bool>&>()));
  std::atomic<bool> stop{false};
  std::optional<Result> result;
  std::exception_ptr failure;
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  Poller poller(progress);
  const auto start = std::chrono::steady_clock::now();
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        const Budget flag(Limits{}, &stop);
        const Budget::Scope scope(flag);
        result.emplace(work(stop));
      } catch (...) {
        failure = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(m);
      done = true;
      cv.notify_all();
    });
    std::unique_lock<std::mutex> lock(m);
    while (!cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) {
      lock.unlock();
      if (!stop.load()) {
        py::gil_scoped_acquire acquire;
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!poller.poll(seconds)) stop.store(true);
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (poller.error()) throw *poller.error();
  if (failure) std::rethrow_exception(failure);
  return std::move(*result);
}

/// Seconds the last library call (the search itself, without the binding's work around
/// it) took; bench/python_overhead.py subtracts it from the whole Python call.
inline std::atomic<double> last_search_seconds{0};

/// Calls `f()` and records its duration in last_search_seconds.
template <class F>
auto timed(F f) {
  const auto start = std::chrono::steady_clock::now();
  auto r = f();
  last_search_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

void bind_world(py::module_& m);
void bind_questions(py::module_& m);

}  // namespace tilt::python
