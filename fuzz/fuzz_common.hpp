#pragma once
// Shared helpers of the fuzz targets: the bytes as a string_view, and the rule every target
// enforces — a parser either returns or throws tilt::InputError; any other exception is a
// finding (the target traps so libFuzzer records the input as a crash).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <string_view>

#include "tilt/core/input_error.hpp"

namespace tilt::fuzz {

/// The fuzzer's bytes as text.
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// Runs `f`; InputError is the accepted failure, anything else traps (a finding).
template <class F>
bool accepts(F&& f) {
  try {
    f();
    return true;
  } catch (const tilt::InputError&) {
    return false;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz finding: non-InputError exception: %s\n", e.what());
    __builtin_trap();
  } catch (...) {
    std::fprintf(stderr, "fuzz finding: unknown exception\n");
    __builtin_trap();
  }
}

/// Traps with a message when a checked property fails.
inline void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "fuzz finding: %s\n", what);
    __builtin_trap();
  }
}

}  // namespace tilt::fuzz
