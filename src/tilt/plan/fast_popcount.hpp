#pragma once
// Popcount over word arrays for the hot loops of the heuristics. The project builds for
// generic x86-64 (no -mpopcnt), where std::popcount becomes a slow library call; on x86-64
// CPUs that have the POPCNT instruction (checked once at run time) a version compiled
// for it is used instead. Other platforms use std::popcount.
#include <bit>
#include <cstddef>
#include <cstdint>

namespace tilt::plan::detail {

#if defined(__x86_64__) && defined(__GNUC__)
__attribute__((target("popcnt"))) inline std::size_t popcount_hw(const std::uint64_t* a, std::size_t n) {
  std::size_t c = 0;
  for (std::size_t j = 0; j < n; ++j) c += static_cast<std::size_t>(__builtin_popcountll(a[j]));
  return c;
}
__attribute__((target("popcnt"))) inline std::size_t popcount_and_hw(const std::uint64_t* a, const std::uint64_t* b,
                                                                      std::size_t n) {
  std::size_t c = 0;
  for (std::size_t j = 0; j < n; ++j) c += static_cast<std::size_t>(__builtin_popcountll(a[j] & b[j]));
  return c;
}
inline bool has_popcnt() {
  static const bool yes = __builtin_cpu_supports("popcnt");
  return yes;
}
#endif

/// Number of set bits in a[0, n).
inline std::size_t popcount_words(const std::uint64_t* a, std::size_t n) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (has_popcnt()) return popcount_hw(a, n);
#endif
  std::size_t c = 0;
  for (std::size_t j = 0; j < n; ++j) c += static_cast<std::size_t>(std::popcount(a[j]));
  return c;
}

/// Number of set bits in a[0, n) & b[0, n).
inline std::size_t popcount_and_words(const std::uint64_t* a, const std::uint64_t* b, std::size_t n) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (has_popcnt()) return popcount_and_hw(a, b, n);
#endif
  std::size_t c = 0;
  for (std::size_t j = 0; j < n; ++j) c += static_cast<std::size_t>(std::popcount(a[j] & b[j]));
  return c;
}

}  // namespace tilt::plan::detail
