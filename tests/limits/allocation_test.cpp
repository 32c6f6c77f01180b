// Regression for the fuzz finding fuzz_image-timeout (docs/reliability.md): a PBM/PGM header
// declaring a huge image followed by almost no pixel data made parse_pnm allocate the whole
// pixel array (about 500 MB for a 15-byte file) before noticing the data was missing. The
// test counts the largest single allocation made while parsing such files (operator new is
// replaced in this test program, counting only) and expects the same error as before.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "tilt/core/input_error.hpp"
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

}  // namespace
