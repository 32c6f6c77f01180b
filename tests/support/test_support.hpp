#pragma once
// Shared helpers for the test suites: seeded random worlds and the shared-data folder.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <random>
#include <string>

#include "tilt/core/direction.hpp"
#include "tilt/core/world.hpp"

namespace tilt::test {

/// Options for random_world().
struct RandomWorldOptions {
  int max_width = 8, max_height = 8, max_layers = 1;  ///< layers > 1 gives 3D worlds
  double obstacle_density = 0.3;
  double particle_density = 1.0;  ///< fraction of free cells with a particle (>= 1 cell)
  double target_density = 0.0;    ///< fraction of free cells that are targets
  double exit_density = 0.0;      ///< fraction of the other free cells that are exits
  double sensitive_density = 0.0; ///< fraction of the remaining free cells that are sensitive
  bool connected = false;         ///< keep only the largest component of free space
};

/// A seeded random world with at least one free cell and one particle.
World random_world(std::mt19937_64& rng, const RandomWorldOptions& options);
/// A random plan of `length` commands over the world's alphabet.
Plan random_plan(std::mt19937_64& rng, const World& world, std::size_t length);
/// ../shared (TILT_SHARED_DIR) sub-path, or nothing when it does not exist.
std::optional<std::filesystem::path> shared_path(const std::string& relative);
/// Free cells reachable from the world's first free cell through free neighbours (a plain
/// BFS, independent of the library's component routine; 0 for a world without free cells).
int reachable_free_cells(const World& world);
/// The file() of the InputError that f() throws, or "(no InputError)".
std::string input_error_file(const std::function<void()>& f);

}  // namespace tilt::test
