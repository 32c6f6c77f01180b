#include "tilt/core/limits.hpp"

#include <algorithm>
#include <cmath>

namespace tilt {

std::string_view to_string(StopReason r) {
  switch (r) {
    case StopReason::None: return "none";
    case StopReason::Time: return "time";
    case StopReason::Nodes: return "nodes";
    case StopReason::Memory: return "memory";
    case StopReason::Horizon: return "horizon";
    case StopReason::StoreFull: return "store_full";
    case StopReason::DiedOut: return "died_out";
    case StopReason::Stopped: return "stopped";
  }
  return "none";
}

namespace detail {
Ambient& ambient() {
  thread_local Ambient a;
  return a;
}
}  // namespace detail

void check_budget_in_scope(std::string_view doing) {
  const auto& a = detail::ambient();
  if (a.stop && a.stop->load(std::memory_order_relaxed))
    throw LimitReached(StopReason::Stopped, "stopped while " + std::string(doing));
  if (a.until != std::chrono::steady_clock::time_point::max() && std::chrono::steady_clock::now() >= a.until)
    throw LimitReached(StopReason::Time, "the time limit was reached while " + std::string(doing));
}

namespace {
// Deadlines beyond a century are "none": they also keep the arithmetic below finite.
constexpr double forever_seconds = 3.0e9;
}  // namespace

Budget::Budget(const Limits& limits, const std::atomic<bool>* stop)
    : limits_(limits), start_(Clock::now()), until_(Clock::time_point::max()), stop_(stop) {
  if (limits.max_seconds > 0 && limits.max_seconds < forever_seconds)
    until_ = start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.max_seconds));
  // A budget made inside a scope keeps the enclosing question's deadline and flag.
  const auto& outer = detail::ambient();
  until_ = std::min(until_, outer.until);
  if (!stop_) stop_ = outer.stop;
}

double Budget::seconds_left() const {
  if (!has_deadline()) return forever_seconds;
  return std::max(0.0, std::chrono::duration<double>(until_ - Clock::now()).count());
}

Limits Budget::stage(double share, double cap_seconds) const {
  Limits l = limits_;
  double s = has_deadline() ? seconds_left() * std::clamp(share, 0.0, 1.0) : 0;
  if (cap_seconds > 0) s = s > 0 ? std::min(s, cap_seconds) : cap_seconds;
  // A stage whose share rounds to nothing still gets a moment: 0 would mean "no limit".
  if (has_deadline() && s <= 0) s = 1e-3;
  l.max_seconds = s;
  return l;
}

StopReason Budget::reason_for(StopReason otherwise) const {
  if (stop_requested()) return StopReason::Stopped;
  if (has_deadline() && Clock::now() >= until_) return StopReason::Time;
  return otherwise;
}

Budget::Scope::Scope(const Budget& b) : saved_(detail::ambient()) {
  auto& a = detail::ambient();
  a.until = std::min(a.until, b.until_);
  if (b.stop_) a.stop = b.stop_;
  const std::uint64_t mb = b.limits_.max_memory_mb;
  if (mb && (!a.max_memory_mb || mb < a.max_memory_mb)) a.max_memory_mb = mb;
}

Budget::Scope::~Scope() { detail::ambient() = saved_; }

}  // namespace tilt
