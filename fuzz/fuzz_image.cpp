// Fuzzes the image readers (PBM P1/P4, PGM P2/P5, PNG via libpng) through parse_world's
// content detection, with reader options taken from the first input byte (threshold,
// largest component, resize/resample). Accept or throw InputError; an accepted 2D world
// must round-trip through format_pbm / format_pgm with the same free cells.
#include "fuzz_common.hpp"
#include "tilt/io/world_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tilt;
  if (size == 0) return 0;
  const std::uint8_t opt = data[0];
  const auto bytes = fuzz::as_text(data + 1, size - 1);
  io::ReadOptions o;
  o.threshold = (opt & 3) * 0.25;
  o.largest_component = opt & 4;
  if (opt & 8) {
    o.resize_width = 1 + (opt >> 4);
    o.resize_height = 1 + ((opt >> 2) & 7);
    o.resample = (opt & 128) ? io::Resample::Average : io::Resample::Nearest;
  }
  std::optional<World> w;
  if (!fuzz::accepts([&] { w.emplace(io::parse_world(bytes, "fuzz.img", o)); })) return 0;
  if (w->layers() != 1) return 0;  // a text format detected as 3D .tilt: covered by fuzz_tilt
  for (const std::string& out : {io::format_pbm(*w), io::format_pgm(*w)}) {
    std::optional<World> again;
    fuzz::check(fuzz::accepts([&] { again.emplace(io::parse_pnm(out, "roundtrip.pnm")); }),
                "format_pbm/pgm output is not readable");
    fuzz::check(again->width() == w->width() && again->height() == w->height(), "image round trip changed size");
    fuzz::check(again->free_cells() == w->free_cells(), "image round trip changed free cells");
  }
  return 0;
}
