#pragma once
// How a byte of a plan appears between quotes in an error message (core/direction.cpp and
// render/plan_file.cpp): itself when printable ASCII, else a hexadecimal escape `\xC3`.
#include <cstdio>
#include <string>

namespace tilt {

/// `c` itself when printable ASCII, otherwise `\xNN` (two hexadecimal digits).
inline std::string escaped_byte(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 32 && u < 127) return std::string(1, c);
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02X", u);
  return buf;
}

}  // namespace tilt
