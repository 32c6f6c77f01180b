// Fuzzes the native .tilt reader: parse_tilt must accept or throw InputError, and an
// accepted world must round-trip: format_tilt(parse_tilt(format_tilt(w))) == format_tilt(w).
#include "fuzz_common.hpp"
#include "tilt/io/world_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tilt;
  std::optional<World> w;
  if (!fuzz::accepts([&] { w.emplace(io::parse_tilt(fuzz::as_text(data, size), "fuzz.tilt")); })) return 0;
  const std::string text = io::format_tilt(*w);
  std::optional<World> again;
  fuzz::check(fuzz::accepts([&] { again.emplace(io::parse_tilt(text, "roundtrip.tilt")); }),
              "format_tilt output is not readable");
  fuzz::check(io::format_tilt(*again) == text, ".tilt write -> read -> write differs");
  fuzz::check(again->free_cells() == w->free_cells() && again->particles() == w->particles(),
              ".tilt round trip changed free cells or particles");
  return 0;
}
