#pragma once
// `tiltlab info`'s answer, built once for the program and the Python package: size,
// dimension, free and obstacle cells, components and holes of the free space, particles,
// targets, the diameter (exact, or bounds when the work limit is hit) and the metadata.
#include <cstdint>

#include <nlohmann/json.hpp>

#include "tilt/core/world.hpp"

namespace tilt::geometry {

/// The program's default work limit for the exact diameter, in visited cells.
inline constexpr std::int64_t default_info_bfs_visits = 100'000'000;

/// The fields of `tiltlab info --json` except `world` (docs/json.md, schemas/info.json);
/// `max_bfs_visits` bounds the diameter's work (0 = none).
nlohmann::json info_json(const World& world, std::int64_t max_bfs_visits = default_info_bfs_visits);

}  // namespace tilt::geometry
