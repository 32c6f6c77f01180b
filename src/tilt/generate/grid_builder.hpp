#pragma once
// A mutable 2D cell grid used while a family builds its world: set cells free, obstacle
// or target, query them, keep the largest component, and turn the result into a World.
// Every family draws into one of these and finishes with to_world().
#include <cstdint>
#include <vector>

#include "tilt/core/world.hpp"

namespace tilt::generate {

/// A W × H grid of cell kinds, all obstacle at first.
class GridBuilder {
 public:
  /// An all-obstacle grid; throws std::invalid_argument for non-positive sizes.
  GridBuilder(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  /// Whether (x, y) lies inside the grid.
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  /// The kind of (x, y); Obstacle outside the grid.
  CellKind at(int x, int y) const;
  /// Sets (x, y) (ignored outside the grid).
  void set(int x, int y, CellKind k);
  /// Whether (x, y) is free or target.
  bool is_free(int x, int y) const { return at(x, y) != CellKind::Obstacle; }
  /// Number of free (including target) cells.
  std::int64_t free_count() const;
  /// Turns every free cell outside the largest 4-connected component into obstacle (ties:
  /// the component reached first in row-major order); returns the number of cells kept.
  std::int64_t keep_largest_component();
  /// Number of 4-connected free components.
  int component_count() const;
  /// The world, cropped to the bounding box of the free cells (all-obstacle grids throw
  /// std::invalid_argument); every free non-target cell holds a particle.
  World to_world() const;

 private:
  int width_, height_;
  std::vector<CellKind> kinds_;
};

}  // namespace tilt::generate
