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
#include <string>
#include <string_view>

#include "tilt/core/world.hpp"

namespace tilt::geometry {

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
/// size, or a grid over max_grid_cells. `info` (optional) receives the polygon summary.
World rasterize_wkt(std::string_view text, const std::string& name, double cell_size, WktInfo* info = nullptr);

/// Reads a WKT file and rasterises it (see rasterize_wkt); throws InputError.
World read_wkt_world(const std::string& path, double cell_size, WktInfo* info = nullptr);

}  // namespace tilt::geometry
