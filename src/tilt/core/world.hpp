#pragma once
// A bounded 2D or 3D grid world: free/obstacle cells, an optional target region, the
// initial particles and optional metadata. Cells are addressed by their grid index
// i = x + W*(y + H*z); everything outside the grid is obstacle. Configurations are
// bitsets over grid indices (not only free cells) so that a command is a shift of the
// whole bitset by 1, W or W*H bits with a mask — a few word operations per 64 cells.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tilt/core/bitset.hpp"
#include "tilt/core/direction.hpp"

namespace tilt {

/// A grid position (x = column, y = row, z = layer).
struct Cell {
  int x = 0, y = 0, z = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
  friend auto operator<=>(const Cell& a, const Cell& b) {  // z, y, x order
    if (a.z != b.z) return a.z <=> b.z;
    if (a.y != b.y) return a.y <=> b.y;
    return a.x <=> b.x;
  }
};

/// What a grid cell is. Exit and Sensitive cells are free (SPEC.md "Exits, sensitive
/// cells, losses"): a particle entering an exit is lost; no particle may rest on a
/// sensitive cell unless the goal ignores them.
enum class CellKind : std::uint8_t { Obstacle, Free, Target, Exit, Sensitive };

/// Sentinel for "no cell" (obstacle or outside the grid).
inline constexpr std::int32_t no_cell = -1;

/// Largest accepted number of grid cells (documented in docs/formats.md).
inline constexpr std::int64_t max_grid_cells = std::int64_t{1} << 26;

/// An immutable grid world with precomputed neighbour tables.
/// The bytes a World's own tables take (cell kinds, dense index and neighbour tables per
/// grid cell, four bitsets, and `list_entries` cells in the free/particle/target lists):
/// what a question spends before any search runs, and what readers weigh against the
/// memory limit before they build one.
std::uint64_t world_bytes(std::uint64_t grid_cells, int dimensions, std::uint64_t list_entries = 0);

class World {
 public:
  /// `kinds` is indexed by grid index (x fastest, then y, then z); `particles` are grid
  /// indices of initially occupied cells (duplicates removed, must be free). Throws
  /// std::invalid_argument on inconsistent input (the io readers check first).
  World(int width, int height, int layers, std::vector<CellKind> kinds,
        std::vector<std::int32_t> particles);
  /// Same, with every free cell except exits holding a particle (the paper's setting).
  World(int width, int height, int layers, std::vector<CellKind> kinds);

  int width() const { return width_; }
  int height() const { return height_; }
  int layers() const { return layers_; }
  /// 2 for a one-layer world, 3 otherwise... unless declared 3D by the file (see set_dimensions).
  int dimensions() const { return dimensions_; }
  /// Marks a one-layer world as 3D (commands f and b become available).
  void set_dimensions(int d);
  /// The commands available: u d l r, plus f b in 3D.
  std::span<const Direction> directions() const;

  /// world_bytes of this world.
  std::uint64_t memory_bytes() const;
  /// Number of grid cells W*H*L.
  std::int32_t grid_size() const { return static_cast<std::int32_t>(kinds_.size()); }
  /// Grid index of (x, y, z), or no_cell when outside the grid.
  std::int32_t index(int x, int y, int z = 0) const;
  /// Grid index of a cell, or no_cell when outside.
  std::int32_t index(Cell c) const { return index(c.x, c.y, c.z); }
  /// Coordinates of a grid index.
  Cell cell(std::int32_t i) const;
  /// Kind of a grid cell.
  CellKind kind(std::int32_t i) const { return kinds_[static_cast<std::size_t>(i)]; }
  /// Free (including target) cell?
  bool is_free(std::int32_t i) const { return kinds_[static_cast<std::size_t>(i)] != CellKind::Obstacle; }
  /// Target cell?
  bool is_target(std::int32_t i) const { return kinds_[static_cast<std::size_t>(i)] == CellKind::Target; }
  /// Exit cell?
  bool is_exit(std::int32_t i) const { return kinds_[static_cast<std::size_t>(i)] == CellKind::Exit; }
  /// Sensitive cell?
  bool is_sensitive(std::int32_t i) const { return kinds_[static_cast<std::size_t>(i)] == CellKind::Sensitive; }
  /// Grid index of the free neighbour in direction d, or no_cell (obstacle/outside).
  std::int32_t neighbour(std::int32_t i, Direction d) const {
    return neighbour_[static_cast<std::size_t>(d)][static_cast<std::size_t>(i)];
  }

  /// Free cells in increasing grid index order (the dense index of free cells).
  const std::vector<std::int32_t>& free_cells() const { return free_; }
  /// Number of free cells.
  std::int32_t free_count() const { return static_cast<std::int32_t>(free_.size()); }
  /// Dense index of a free grid cell in free_cells(), or no_cell for an obstacle.
  std::int32_t dense(std::int32_t i) const { return dense_[static_cast<std::size_t>(i)]; }
  /// Target cells, increasing grid index.
  const std::vector<std::int32_t>& targets() const { return targets_; }
  /// Exit cells, increasing grid index.
  const std::vector<std::int32_t>& exits() const { return exits_; }
  /// Sensitive cells, increasing grid index.
  const std::vector<std::int32_t>& sensitive_cells() const { return sensitive_; }
  /// Bitset of exit cells.
  const Bitset& exit_mask() const { return exit_mask_; }
  /// Bitset of sensitive cells.
  const Bitset& sensitive_mask() const { return sensitive_mask_; }
  /// Bitset of free cells.
  const Bitset& free_mask() const { return free_mask_; }
  /// Bitset of target cells.
  const Bitset& target_mask() const { return target_mask_; }

  /// Initially occupied cells, increasing grid index.
  const std::vector<std::int32_t>& particles() const { return particles_; }
  /// The particles of the paper's setting: every free cell except exits.
  std::vector<std::int32_t> default_particles() const;
  /// The initial configuration as a bitset.
  Bitset initial() const;
  /// Replaces the initial particles (cells must be free).
  void set_particles(std::vector<std::int32_t> particles);

  /// The designated particle of a delivery question (`; deliver X,Y`), if any.
  std::optional<std::int32_t> designated() const { return designated_; }
  /// Sets or clears the designated particle (must be a particle's cell).
  void set_designated(std::optional<std::int32_t> i);

  /// `; key value` metadata lines other than `deliver`, in file order.
  const std::vector<std::pair<std::string, std::string>>& metadata() const { return metadata_; }
  /// Appends a metadata entry.
  void add_metadata(std::string key, std::string value) { metadata_.emplace_back(std::move(key), std::move(value)); }

 private:
  void build();

  int width_, height_, layers_, dimensions_;
  std::vector<CellKind> kinds_;
  std::vector<std::int32_t> free_, dense_, targets_, exits_, sensitive_, particles_;
  std::array<std::vector<std::int32_t>, 6> neighbour_;
  Bitset free_mask_, target_mask_, exit_mask_, sensitive_mask_;
  std::optional<std::int32_t> designated_;
  std::vector<std::pair<std::string, std::string>> metadata_;
};

}  // namespace tilt
