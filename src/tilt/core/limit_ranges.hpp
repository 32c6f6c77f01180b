#pragma once
// The largest limits every front end accepts (the program's --max-memory-mb and
// --max-seconds, the Python package's max_memory_mb= and max_seconds=): MiB times 2^20 must
// fit 64 bits (2^44 + 1 MiB wrapped to 1 MiB, issue 24); a billion seconds is 31 years.
#include <cstdint>

namespace tilt {

inline constexpr std::uint64_t max_memory_mb_accepted = std::uint64_t{1} << 24;
inline constexpr double max_seconds_accepted = 1e9;

/// The memory limit of the questions whose tables grow without bound when the user sets
/// none (analyze's pair graph, smt's encoding and Z3): they stop by themselves below it
/// instead of being killed by the system.
inline constexpr std::uint64_t default_memory_mb = 2048;

}  // namespace tilt
