#pragma once
// Colours shared by every picture (worlds, frames, plots): one palette so that a series or
// a highlighted cell set has the same colour in every figure of a report.
#include <cstddef>
#include <cstdint>
#include <string>

namespace tilt::render {

/// An RGB colour with components in [0, 1].
struct Rgb {
  double r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// Colour from 0xRRGGBB.
constexpr Rgb rgb_hex(std::uint32_t hex) {
  return {((hex >> 16) & 0xff) / 255.0, ((hex >> 8) & 0xff) / 255.0, (hex & 0xff) / 255.0};
}

/// The i-th colour of a qualitative palette (colour-blind friendly, Okabe-Ito order),
/// cycling after eight colours.
Rgb palette(std::size_t i);

/// "#rrggbb" for HTML/SVG text.
std::string to_hex(const Rgb& c);

}  // namespace tilt::render
