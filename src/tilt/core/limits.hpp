#pragma once
// Resource limits passed into every search (OMPL-style termination condition): nodes,
// memory, seconds, horizon, and the one Budget a whole question runs under. Zero means
// "no limit".
//
// A Budget is the limits plus an absolute deadline plus a stop flag that another thread
// may raise (Ctrl-C in the program, KeyboardInterrupt in Python). A front-door call
// installs its budget on the calling thread (Budget::Scope); every Deadline made on that
// thread while the scope lives then also expires at the budget's deadline and when the
// flag is raised, so every search that polls its Deadline honours the whole question's
// budget without being handed it. Stages get their limits from Budget::stage, the one
// place where a budget is divided.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace tilt {

/// Limits for a search; 0 = unlimited.
struct Limits {
  std::uint64_t max_nodes = 0;      ///< configurations expanded
  std::uint64_t max_memory_mb = 0;  ///< the search's own storage, in MiB
  double max_seconds = 0;           ///< wall-clock seconds
  std::uint32_t max_horizon = 0;    ///< plan length / SMT horizon
};

/// Why a search stopped before it decided its question.
enum class StopReason {
  None,       ///< it did not stop early: the answer is complete
  Time,       ///< the time limit or the question's deadline passed
  Nodes,      ///< the node limit
  Memory,     ///< the memory limit
  Horizon,    ///< the horizon (plan length) limit
  StoreFull,  ///< a table or store reached the size it can address
  DiedOut,    ///< a heuristic search lost every candidate, or a solver gave up (nothing proven)
  Stopped     ///< stopped from outside (Ctrl-C, a stop flag)
};

/// "none", "time", "nodes", "memory", "horizon", "store_full", "died_out", "stopped".
std::string_view to_string(StopReason r);

namespace detail {
/// The deadline and stop flag installed on this thread by a Budget::Scope.
struct Ambient {
  std::chrono::steady_clock::time_point until = std::chrono::steady_clock::time_point::max();
  const std::atomic<bool>* stop = nullptr;
  std::uint64_t max_memory_mb = 0;  ///< the question's memory limit (0 = none): readers weigh worlds against it
};
/// This thread's ambient budget (no deadline, no flag outside any scope).
Ambient& ambient();
}  // namespace detail

/// A limit reached where no partial answer exists (e.g. while a world is being read):
/// thrown, caught by the front door, which answers "limit reached" with `reason`.
struct LimitReached : std::runtime_error {
  LimitReached(StopReason why, const std::string& what) : std::runtime_error(what), reason(why) {}
  StopReason reason;
};

/// Throws LimitReached (time, or stopped) when the budget in scope on this thread has
/// ended: for work that has no partial answer to return, such as reading a world. `doing`
/// names the work in the message ("reading w.tilt").
void check_budget_in_scope(std::string_view doing);

/// Wall-clock deadline derived from Limits::max_seconds (and from the budget in scope).
class Deadline {
 public:
  /// Starts the clock now; expires after `seconds` (0 = never by itself), at the deadline
  /// of the Budget in scope on this thread, or when its stop flag is raised.
  explicit Deadline(double seconds)
      : start_(std::chrono::steady_clock::now()), seconds_(seconds), ambient_(detail::ambient()) {}
  /// Seconds since construction.
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  /// Whether the time limit (if any) has passed, or the question's budget ended.
  bool expired() const {
    if (ambient_.stop && ambient_.stop->load(std::memory_order_relaxed)) return true;
    if (seconds_ > 0 && elapsed() >= seconds_) return true;
    return ambient_.until != std::chrono::steady_clock::time_point::max() &&
           std::chrono::steady_clock::now() >= ambient_.until;
  }
  /// Whether the stop flag in scope was raised (then `expired()` is true as well).
  bool stopped() const { return ambient_.stop && ambient_.stop->load(std::memory_order_relaxed); }

 private:
  std::chrono::steady_clock::time_point start_;
  double seconds_;
  detail::Ambient ambient_;
};

/// The budget of one question: limits, an absolute deadline and a stop flag.
class Budget {
 public:
  using Clock = std::chrono::steady_clock;
  /// A budget of `limits` starting now; `stop` (may be null) is polled by every search.
  explicit Budget(const Limits& limits = {}, const std::atomic<bool>* stop = nullptr);
  /// The limits the budget was made with.
  const Limits& limits() const { return limits_; }
  /// The stop flag (may be null).
  const std::atomic<bool>* stop_flag() const { return stop_; }
  /// Seconds since the budget started.
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  /// Whether the budget has a deadline.
  bool has_deadline() const { return until_ != Clock::time_point::max(); }
  /// Seconds to the deadline (at least 0); a very large number without one.
  double seconds_left() const;
  /// Whether the stop flag has been raised.
  bool stop_requested() const { return stop_ && stop_->load(std::memory_order_relaxed); }
  /// Whether the deadline passed or the stop flag was raised.
  bool expired() const { return stop_requested() || (has_deadline() && Clock::now() >= until_); }
  /// The limits for one stage: `share` (0 < share <= 1) of the time left, at most
  /// `cap_seconds` when that is positive (a stage's own default when the user set no time);
  /// nodes, memory and horizon as in the budget.
  Limits stage(double share = 1.0, double cap_seconds = 0) const;
  /// The reason a stage run under this budget stopped, for a search that says only that
  /// "a limit" stopped it: the stop flag, else the deadline, else `otherwise`.
  StopReason reason_for(StopReason otherwise) const;

  /// Installs the budget's deadline, stop flag and memory limit on this thread while it
  /// lives (the previous ones come back after; scopes nest, the earlier deadline and the
  /// smaller memory limit win).
  class Scope {
   public:
    explicit Scope(const Budget& b);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    detail::Ambient saved_;
  };

 private:
  Limits limits_;
  Clock::time_point start_;
  Clock::time_point until_;
  const std::atomic<bool>* stop_;
};

}  // namespace tilt
