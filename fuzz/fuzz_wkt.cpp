// Fuzzes the WKT reader and rasteriser (CGAL's WKT reader underneath) at three cell sizes
// chosen by the first byte: accept or throw InputError; an accepted world has every free
// cell holding a particle (the documented rule).
//
// The grid is capped at 2^12 cells here instead of the library's max_wkt_cells (2^24):
// every code path of the reader and rasteriser is reached on small grids, and the cost of
// an input is proportional to its grid, so the full limit would spend the budget on a few
// multi-second inputs (the 2^24 limit itself is checked by tests/data/bad/wkt_huge_grid.wkt
// and tests/limits/allocation_test.cpp).
#include "fuzz_common.hpp"
#include "tilt/geometry/wkt.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tilt;
  if (size == 0) return 0;
  static const double sizes[] = {1.0, 0.5, 0.25, 2.0};
  const double cell = sizes[data[0] & 3];
  std::optional<World> w;
  geometry::WktInfo info;
  if (!fuzz::accepts([&] { w.emplace(geometry::rasterize_wkt(fuzz::as_text(data + 1, size - 1), "fuzz.wkt", cell, &info, std::int64_t{1} << 12)); }))
    return 0;
  fuzz::check(w->particles().size() == w->free_cells().size(), "WKT world: a free cell without a particle");
  return 0;
}
