// The shared palette.
#include "tilt/render/color.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace tilt::render {

Rgb palette(std::size_t i) {
  // Okabe & Ito (2008) colour-blind safe set, black moved last.
  static constexpr std::array<std::uint32_t, 8> colors = {0x0072B2, 0xD55E00, 0x009E73, 0xCC79A7,
                                                          0xE69F00, 0x56B4E9, 0xF0E442, 0x000000};
  return rgb_hex(colors[i % colors.size()]);
}

Rgb highlight_color(std::size_t i) {
  // cyan, red, wine, violet, lilac, brown: the first four stay apart under colour blindness.
  static constexpr std::array<std::uint32_t, 6> colors = {0x33BBEE, 0xCC3311, 0xAA3377, 0x6600CC, 0xCC99FF, 0x996633};
  return rgb_hex(colors[i % colors.size()]);
}

std::string to_hex(const Rgb& c) {
  auto comp = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", comp(c.r), comp(c.g), comp(c.b));
  return buf;
}

}  // namespace tilt::render
