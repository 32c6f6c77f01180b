#pragma once
// Test helper: how far apart two sRGB colours look. CIELAB distance (CIE76, D65 white) for
// normal vision, and the same after simulating full protanopia, deuteranopia or tritanopia
// with the matrices of Machado, Oliveira and Fernandes (2009, severity 1) in linear RGB.
#include <algorithm>
#include <array>
#include <cmath>

namespace tilt::render::test {

using Srgb = std::array<double, 3>;  ///< components 0..255

enum class Vision { Normal, Protan, Deutan, Tritan };

inline double to_linear(double c) {
  c /= 255;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
inline double from_linear(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return 255 * (c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055);
}

inline Srgb simulate(const Srgb& c, Vision v) {
  static constexpr double m[3][3][3] = {
      {{0.152286, 1.052583, -0.204868}, {0.114503, 0.786281, 0.099216}, {-0.003882, -0.048116, 1.051998}},
      {{0.367322, 0.860646, -0.227968}, {0.280085, 0.672501, 0.047413}, {-0.011820, 0.042940, 0.968881}},
      {{1.255528, -0.076749, -0.178779}, {-0.078411, 0.930809, 0.147602}, {0.004733, 0.691367, 0.303900}}};
  if (v == Vision::Normal) return c;
  const auto& a = m[static_cast<int>(v) - 1];
  const double l[3] = {to_linear(c[0]), to_linear(c[1]), to_linear(c[2])};
  Srgb out;
  for (int i = 0; i < 3; ++i) out[i] = from_linear(a[i][0] * l[0] + a[i][1] * l[1] + a[i][2] * l[2]);
  return out;
}

inline std::array<double, 3> lab(const Srgb& c) {
  const double r = to_linear(c[0]), g = to_linear(c[1]), b = to_linear(c[2]);
  const double x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047, y = 0.2126 * r + 0.7152 * g + 0.0722 * b,
               z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116; };
  return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}

/// CIE76 distance between a and b as seen with vision v.
inline double distance(const Srgb& a, const Srgb& b, Vision v = Vision::Normal) {
  const auto p = lab(simulate(a, v)), q = lab(simulate(b, v));
  return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
}

}  // namespace tilt::render::test
