// Fuzzes the Moving AI .map reader (both S/W rules): accept or throw InputError; an
// accepted 2D world must round-trip through format_map with the same free cells.
#include "fuzz_common.hpp"
#include "tilt/io/world_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tilt;
  const auto text = fuzz::as_text(data, size);
  for (bool swamp : {false, true}) {
    std::optional<World> w;
    if (!fuzz::accepts([&] { w.emplace(io::parse_map(text, "fuzz.map", swamp)); })) continue;
    const std::string out = io::format_map(*w);
    std::optional<World> again;
    fuzz::check(fuzz::accepts([&] { again.emplace(io::parse_map(out, "roundtrip.map")); }),
                "format_map output is not readable");
    fuzz::check(again->free_cells() == w->free_cells(), ".map round trip changed free cells");
    fuzz::check(io::format_map(*again) == out, ".map write -> read -> write differs");
  }
  return 0;
}
