#pragma once
// The free space of a 2D world as polygons with holes (the boundary of the polyomino),
// built with CGAL: one polygon per edge-connected component of free cells, its outer
// boundary and its holes, with area, perimeter and the number of holes (hole-free worlds
// matter for later bounds). Cell (x, y) is the unit square [x, x+1] x [y, y+1] in grid
// coordinates (y down, as in the world files); rings are listed in those coordinates.
//
// Rule at a pinch vertex (two free cells touching only at a corner): free cells are
// edge-connected, obstacles corner-connected, so the boundary turns around each free cell
// separately — the two cells belong to different boundary cycles, and an obstacle region
// that touches the outside only at a corner is not a hole. An outer boundary may touch
// itself at such a vertex (a weakly simple polygon). With this rule the number of holes
// equals the number of 8-connected obstacle regions that do not reach the grid border.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "tilt/core/world.hpp"

namespace tilt::geometry {

/// A closed polygonal ring; consecutive points differ, the last joins the first.
/// Collinear vertices are removed. Points are lattice points (x, y) in grid coordinates.
struct Ring {
  std::vector<std::array<std::int32_t, 2>> points;  ///< vertices in boundary order
};

/// One component of the free space as a polygon with holes.
struct FreePolygon {
  Ring outer;                 ///< outer boundary, counter-clockwise in math orientation (y up)
  std::vector<Ring> holes;    ///< holes, clockwise in math orientation
  std::int64_t area = 0;      ///< area in cells (CGAL polygon area: outer minus holes)
  std::int64_t perimeter = 0; ///< length of outer boundary plus holes, in cell sides
  std::int32_t first_cell = 0;  ///< smallest grid index of the component's cells
};

/// The free space of a 2D world.
struct FreeSpaceGeometry {
  std::vector<FreePolygon> polygons;  ///< one per component, ordered by first_cell
  std::int64_t holes = 0;             ///< total number of holes
  std::int64_t area = 0;              ///< total free area (= free cells)
  std::int64_t perimeter = 0;         ///< total boundary length (= free/obstacle cell sides)
};

/// Polygons with holes of the free space of a 2D world (one layer); nullopt for a 3D
/// world (holes of a 3D free space are not polygons).
std::optional<FreeSpaceGeometry> free_space_geometry(const World& world);

}  // namespace tilt::geometry
