// The DFA of small particles in the plain text format read by published synchronizing-
// word solvers (e.g. the exact solvers of Kisielewicz, Kowalski and Szykula): first line
// `K N` (letters, states), then N lines, one per state, with its K successors. A reset
// word of this automaton is a collecting plan from "every free cell full" (SPEC.md).
#include "tilt/core/engine.hpp"
#include "tilt/io/world_io.hpp"

namespace tilt::io {

std::string format_synchro(const World& world, MoveKind move) {
  const Engine engine(world, Model{move, ParticleSize::Small, false});
  const auto dirs = world.directions();
  std::string out = std::to_string(dirs.size()) + " " + std::to_string(world.free_count()) + "\n";
  for (const auto i : world.free_cells()) {
    bool first = true;
    for (const auto d : dirs) {
      std::int32_t j = i;
      if (move == MoveKind::Maximal) {
        j = engine.slide(i, d);
      } else if (world.neighbour(i, d) != no_cell) {
        j = world.neighbour(i, d);
      }
      if (!first) out += ' ';
      first = false;
      out += std::to_string(world.dense(j));
    }
    out += '\n';
  }
  return out;
}

}  // namespace tilt::io
