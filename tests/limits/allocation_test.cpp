// Regression for the fuzz finding fuzz_image-timeout (docs/reliability.md): a PBM/PGM header
// declaring a huge image followed by almost no pixel data made parse_pnm allocate the whole
// pixel array (about 500 MB for a 15-byte file) before noticing the data was missing. The
// test counts the largest single allocation made while parsing such files (operator new is
// replaced in this test program, counting only) and expects the same error as before.
// Likewise for WKT (fuzz_wkt's slow inputs): a 43-byte polygon at cell size 1 described an
// 8000 x 8000 grid, which was built (64 MB per cell array, about 50 s) because only the
// general 2^26-cell limit applied; the 2^24-cell WKT limit now rejects it before allocating.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "tilt/core/input_error.hpp"
#include "tilt/geometry/wkt.hpp"
#include "tilt/io/world_io.hpp"

namespace {
std::atomic<std::size_t> largest_allocation{0};
}  // namespace

void* operator new(std::size_t n) {
  std::size_t seen = largest_allocation.load();
  while (n > seen && !largest_allocation.compare_exchange_weak(seen, n)) {
  }
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

TEST(Allocation, ShortImageDeclaringHugeSizeAllocatesLittle) {
  const std::string cases[] = {
      std::string("P4 \n1\n244444444R44444444441 \xae"),  // the fuzzer's input (height 244,444,444)
      "P4\n16000 16000\n",                                // binary, no data
      "P5\n16000 16000\n255\n\x01",                       // binary grey, one byte
      "P1\n16000 16000\n0",                               // text, one pixel
      "P2\n16000 16000\n255\n7",                          // text grey, one value
  };
  for (const auto& bytes : cases) {
    largest_allocation = 0;
    EXPECT_THROW((void)tilt::io::parse_pnm(bytes, "short.pbm"), tilt::InputError) << bytes;
    EXPECT_LT(largest_allocation.load(), std::size_t{1} << 20) << "allocated " << largest_allocation.load()
                                                               << " bytes at once for: " << bytes;
  }
}

TEST(Allocation, TinyWktDescribingHugeGridAllocatesLittle) {
  const std::string cases[] = {
      "POLYGON((0 0,8000 0,8000 8000,0 8000,0 0))",  // 64 M cells at cell size 1
      "POLYGON((0 0,1e9 0,1e9 1,0 1,0 0))",          // one row of 10^9 cells
      "MULTIPOLYGON(((0 0,1 0,1 1,0 0)),((4100 4100,4101 4100,4101 4101,4100 4100)))",  // 4101 x 4101
  };
  for (const auto& text : cases) {
    largest_allocation = 0;
    try {
      (void)tilt::geometry::rasterize_wkt(text, "huge.wkt", 1.0);
      ADD_FAILURE() << "accepted " << text;
    } catch (const tilt::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("cell limit for WKT input"), std::string::npos) << e.what();
    }
    EXPECT_LT(largest_allocation.load(), std::size_t{1} << 20) << "allocated " << largest_allocation.load()
                                                               << " bytes at once for: " << text;
  }
  // The boundary, with a smaller cap (the same comparison as for max_wkt_cells, without
  // building 16 M cells): 10 x 10 fits 100 cells, 10 x 11 does not.
  EXPECT_EQ(tilt::geometry::rasterize_wkt("POLYGON((0 0,10 0,10 10,0 10,0 0))", "fits.wkt", 1.0, nullptr, 100).free_count(), 100);
  EXPECT_THROW((void)tilt::geometry::rasterize_wkt("POLYGON((0 0,10 0,10 11,0 11,0 0))", "over.wkt", 1.0, nullptr, 100),
               tilt::InputError);
}

}  // namespace
