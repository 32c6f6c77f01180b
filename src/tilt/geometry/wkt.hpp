#pragma once
// Polygonal workspaces in WKT (POLYGON or MULTIPOLYGON, read with CGAL's WKT reader) and
// their rasterisation to a grid world at a chosen cell size.
//
// Rasterisation rule (docs/formats.md, docs/theory.md): the grid covers the bounding box of
// all polygons, anchored at its top-left corner (min x, max y); W = ceil(width / S) columns,
// H = ceil(height / S) rows; row 0 is the top (WKT y grows upwards, grid y downwards). Cell
// (c, r) is the closed square [x0 + cS, x0 + (c+1)S] x [y1 - (r+1)S, y1 - rS]. A cell is
// free exactly when its square lies inside one polygon (boundary included, holes excluded):
// its centre is inside the polygon and no polygon edge (outer or hole) meets the open
// square. Squares that touch the boundary only along their own sides or corners stay free.
// The tests are exact (CGAL exact predicates and constructions).
//
// Size limit: a few bytes of WKT can describe any grid size (large coordinates or a tiny
// cell size), so the rasterised grid is capped at max_wkt_cells (2^24 = 16,777,216 cells,
// e.g. 4096 x 4096: about 3 s and 640 MB for `tiltlab convert`), below the general
// max_grid_cells; a finer cell size is an InputError that names the smallest one that fits.
#include <cstdint>
#include <string>
#include <string_view>

#include "tilt/core/world.hpp"

namespace tilt::geometry {

/// Largest grid (W x H cells) that rasterize_wkt builds by default.
inline constexpr std::int64_t max_wkt_cells = std::int64_t{1} << 24;
/// Largest WKT file read_wkt_world accepts (16 MiB: about a million vertices).
inline constexpr std::uint64_t max_wkt_bytes = std::uint64_t{1} << 24;

/// Summary of the polygons read from a WKT text.
struct WktInfo {
  int polygons = 0;        ///< polygons read
  int holes = 0;           ///< holes over all polygons
  double area = 0;         ///< total area (outer minus holes)
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;  ///< bounding box
};

/// Reads a WKT POLYGON or MULTIPOLYGON (may span several lines) and rasterises it at cell
/// size `cell_size` (> 0) by the rule above; every free cell holds a particle. Throws
/// InputError naming `name` for unreadable WKT, an empty or degenerate polygon, a bad cell
/// size, a grid over `max_cells` (at most max_grid_cells), or a grid without a free cell
/// (a cell size too large for the polygons). `info` (optional) receives
/// the polygon summary.
World rasterize_wkt(std::string_view text, const std::string& name, double cell_size, WktInfo* info = nullptr,
                    std::int64_t max_cells = max_wkt_cells);

/// Reads a WKT file (at most max_wkt_bytes) and rasterises it (see rasterize_wkt); throws
/// InputError.
World read_wkt_world(const std::string& path, double cell_size, WktInfo* info = nullptr,
                     std::int64_t max_cells = max_wkt_cells);

}  // namespace tilt::geometry
