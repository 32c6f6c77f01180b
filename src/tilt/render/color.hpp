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

/// Colours of the parts of a world picture (the replay page uses the same values).
namespace world_colors {
inline constexpr Rgb free_cell = rgb_hex(0xffffff), obstacle = rgb_hex(0x404040), target = rgb_hex(0x9ad19a),
                     small_particle = rgb_hex(0x1f4e9c), large_particle = rgb_hex(0xe08a00),
                     large_edge = rgb_hex(0x8a4f00), designated = rgb_hex(0x000000),
                     exit = rgb_hex(0xf0c419), sensitive = rgb_hex(0xf4a3b4);
}  // namespace world_colors

/// The i-th highlight colour of world pictures, cycling after six. Chosen apart from the
/// world colours above (and not from the plot palette, whose blue, orange and green are the
/// particles' and the target's hues): drawn at highlight_alpha over a free cell, each differs
/// from every world colour and from the other five by a CIELAB distance of 35 or more, and
/// stays 20 apart from the world colours under simulated protan, deutan and tritan vision
/// (the first four also from each other).
Rgb highlight_color(std::size_t i);
/// Opacity of a highlight fill (the cell's own colour shows through a little).
inline constexpr double highlight_alpha = 0.85;

/// "#rrggbb" for HTML/SVG text.
std::string to_hex(const Rgb& c);

}  // namespace tilt::render
