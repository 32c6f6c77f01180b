#pragma once
// Test helper: a 2D world from rows of `#` (obstacle), `.` (free), `o` (free + particle),
// `T` (target), `*` (target + particle); no particle marks = every free cell full.
#include <string>
#include <vector>

#include "tilt/core/world.hpp"

namespace tilt::render::test {

inline World ascii_world(const std::vector<std::string>& rows) {
  int h = static_cast<int>(rows.size()), w = 0;
  for (const auto& r : rows) w = std::max(w, static_cast<int>(r.size()));
  std::vector<CellKind> kinds(static_cast<std::size_t>(w) * h, CellKind::Obstacle);
  std::vector<std::int32_t> particles;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < static_cast<int>(rows[y].size()); ++x) {
      char c = rows[y][x];
      auto i = static_cast<std::size_t>(x + w * y);
      if (c == '.' || c == 'o') kinds[i] = CellKind::Free;
      if (c == 'T' || c == '*') kinds[i] = CellKind::Target;
      if (c == 'o' || c == '*') particles.push_back(static_cast<std::int32_t>(i));
    }
  if (particles.empty()) return World(w, h, 1, kinds);
  return World(w, h, 1, kinds, particles);
}

}  // namespace tilt::render::test
