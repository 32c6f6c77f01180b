// Reader memory (issue 24, items 4 and 7), measured without using gigabytes: this program
// replaces operator new to count the bytes alive at once (malloc_usable_size), and each case
// bounds the peak reached while the reader runs on a few MB of adversarial input. Before
// the fixes the .tilt reader kept a 24-byte table entry per line and another per row (about
// 51 bytes per byte of a file of newlines: 3.0 GB for 60 MB), `---` lines one vector per
// layer, the .map reader a table of every line, the PNG reader allocated the declared image
// before finding the data missing or the world too large, and the reduction drew a canvas
// for a world it then refused (or overflowed an int width).
#include <malloc.h>

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <new>
#include <string>

#include "reductions/sat_to_tilt.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/io/file_io.hpp"
#include "tilt/io/world_io.hpp"

namespace {
std::atomic<std::size_t> live{0}, peak{0};
}  // namespace

void* operator new(std::size_t n) {
  void* p = std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  const std::size_t now = live += malloc_usable_size(p);
  for (std::size_t seen = peak.load(); now > seen && !peak.compare_exchange_weak(seen, now);) {
  }
  return p;
}
void operator delete(void* p) noexcept {
  if (!p) return;
  live -= malloc_usable_size(p);
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }

namespace {

// Bytes allocated beyond those alive before f ran (peak while it ran), and its error.
std::size_t peak_of(const std::function<void()>& f, std::string* error = nullptr) {
  const std::size_t base = live.load();
  peak = base;
  try {
    f();
  } catch (const tilt::InputError& e) {
    if (error) *error = e.located();
  }
  return peak.load() - base;
}

constexpr std::size_t MiB = std::size_t{1} << 20;

TEST(ReaderMemory, TiltFileOfNewlinesCostsNoTableOfLines) {
  const std::string text(8 * MiB, '\n');
  std::string err;
  EXPECT_LT(peak_of([&] { (void)tilt::io::parse_tilt(text, "nl.tilt"); }, &err), MiB);
  EXPECT_EQ(err, "nl.tilt:1:1: empty world: no grid rows");
}

TEST(ReaderMemory, TiltFileOfLayerSeparatorsCostsNoLayerTable) {
  std::string text = ".o.\n";
  while (text.size() < 8 * MiB) text += "---\n";
  std::string err;
  EXPECT_LT(peak_of([&] { (void)tilt::io::parse_tilt(text, "l.tilt"); }, &err), MiB);
  EXPECT_EQ(err, "l.tilt:3:1: layer 2 has no grid rows");
}

TEST(ReaderMemory, MapWithEndlessBlankLinesCostsNoTableOfLines) {
  const std::string text = "type octile\nheight 1\nwidth 2\nmap\n..\n" + std::string(8 * MiB, '\n');
  std::size_t bytes = peak_of([&] { EXPECT_EQ(tilt::io::parse_map(text, "m.map").free_count(), 2); });
  EXPECT_LT(bytes, MiB);
}

std::string bad_file(const std::string& name) {
  return tilt::io::read_input((std::filesystem::path(TILT_SOURCE_DIR) / "tests/data/bad" / name).string());
}

TEST(ReaderMemory, PngSizeIsCheckedBeforeDecoding) {
  // 96 bytes declaring 16384 x 16384 pixels (was: 268 MB allocated, then "read beyond end").
  const std::string truncated = bad_file("png_truncated_huge.png");
  std::string err;
  EXPECT_LT(peak_of([&] { (void)tilt::io::parse_png(truncated, "t.png"); }, &err), MiB);
  EXPECT_EQ(err, "t.png:1:1: truncated PNG: 16384 x 16384 pixels cannot be held in 96 bytes");
  // A valid 8192 x 8193 picture (18 KB): its world is over the grid limit (was: decoded first).
  const std::string big = bad_file("png_over_grid_limit.png");
  EXPECT_LT(peak_of([&] { (void)tilt::io::parse_png(big, "b.png"); }, &err), MiB);
  EXPECT_EQ(err, "b.png:1:1: world too large: 8192 x 8193 cells (limit 67108864 grid cells)");
  // With --resize the picture itself is decoded (a grid that fits is asked for).
  tilt::io::ReadOptions o;
  o.resize_width = o.resize_height = 64;
  EXPECT_EQ(tilt::io::parse_png(big, "b.png", o).free_count(), 64 * 64);
}

// Formulas too large for a world are bad input, refused before the canvas is drawn.
TEST(ReaderMemory, ReductionTooLargeForAWorldAllocatesLittle) {
  auto units = [](int n) {
    tilt::reductions::Cnf f{n, {}};
    for (int v = 1; v <= n; ++v) f.clauses.push_back({v});
    return f;
  };
  for (int n : {300, 3000, 20000}) {
    const auto f = units(n);
    std::string err;
    EXPECT_LT(peak_of([&] { (void)tilt::reductions::reduce(f, "u.cnf"); }, &err), 16 * MiB) << n;
    EXPECT_EQ(err.rfind("u.cnf: formula too large for a world: its reduction needs a grid of at least ", 0), 0u) << err;
    EXPECT_NE(err.find(std::to_string(n) + " occurring variables"), std::string::npos) << err;
  }
  // One clause of 10^6 literals (one variable, so the grid is tall rather than wide).
  tilt::reductions::Cnf wide{1, {std::vector<int>(1000000, 1)}};
  std::string err;
  EXPECT_LT(peak_of([&] { (void)tilt::reductions::reduce(wide, "w.cnf"); }, &err), 16 * MiB);
  EXPECT_NE(err.find("widest clause 1000000 literals"), std::string::npos) << err;
  // The largest formula of unit clauses that fits is still built.
  EXPECT_GT(tilt::reductions::reduce(units(40)).world.free_count(), 0);
}

}  // namespace
