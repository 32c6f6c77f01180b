// Fuzzes plan strings: parse_plan must accept or throw InputError, and any accepted plan
// must run on a fixed 3D world in all four models with engine == reference simulator.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "checkers/reference_simulator.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/input_error.hpp"

namespace {

tilt::World make_world() {
  // 4 x 3 x 2 world with two obstacles and one target.
  std::vector<tilt::CellKind> k(24, tilt::CellKind::Free);
  k[5] = tilt::CellKind::Obstacle;
  k[18] = tilt::CellKind::Obstacle;
  k[10] = tilt::CellKind::Target;
  tilt::World w(4, 3, 2, k, {0, 1, 2, 3, 6, 7, 13, 14, 20, 23});
  return w;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const tilt::World world = make_world();
  std::string_view text(reinterpret_cast<const char*>(data), size);
  tilt::Plan plan;
  try {
    plan = tilt::parse_plan(text, 3);
  } catch (const tilt::InputError&) {
    return 0;
  }
  if (plan.size() > 200) plan.resize(200);
  for (auto move : {tilt::MoveKind::Discrete, tilt::MoveKind::Maximal})
    for (auto sz : {tilt::ParticleSize::Small, tilt::ParticleSize::Large}) {
      const tilt::Model model{move, sz, true};
      const tilt::Engine engine(world, model);
      tilt::checkers::ReferenceSimulator ref(world, model);
      tilt::Bitset c = engine.start();
      for (auto d : plan) {
        engine.apply(c, d);
        ref.apply(d);
      }
      std::vector<tilt::Cell> cells;
      c.for_each([&](std::size_t i) { cells.push_back(world.cell(static_cast<std::int32_t>(i))); });
      if (cells != ref.occupied_cells()) __builtin_trap();
    }
  return 0;
}
