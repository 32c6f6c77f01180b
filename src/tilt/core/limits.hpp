#pragma once
// Resource limits passed into every search (OMPL-style termination condition): nodes,
// memory, seconds, horizon. Zero means "no limit".
#include <chrono>
#include <cstdint>

namespace tilt {

/// Limits for a search; 0 = unlimited.
struct Limits {
  std::uint64_t max_nodes = 0;      ///< configurations expanded
  std::uint64_t max_memory_mb = 0;  ///< the search's own storage, in MiB
  double max_seconds = 0;           ///< wall-clock seconds
  std::uint32_t max_horizon = 0;    ///< plan length / SMT horizon
};

/// Wall-clock deadline derived from Limits::max_seconds.
class Deadline {
 public:
  /// Starts the clock now.
  explicit Deadline(double seconds)
      : start_(std::chrono::steady_clock::now()), seconds_(seconds) {}
  /// Seconds since construction.
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  /// Whether the time limit (if any) has passed.
  bool expired() const { return seconds_ > 0 && elapsed() >= seconds_; }

 private:
  std::chrono::steady_clock::time_point start_;
  double seconds_;
};

}  // namespace tilt
