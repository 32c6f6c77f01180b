#pragma once
// The brute-force collectability oracle of the differential tests: a breadth-first search
// over every configuration reachable from the particles, driven by the independent
// reference simulator (never the fast engine, never the analysis code).
#include <algorithm>
#include <cstdint>
#include <set>
#include <vector>

#include "checkers/reference_simulator.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/world.hpp"

namespace tilt::test {

/// Sorted occupied grid cells of a simulator.
inline std::vector<std::int32_t> occupied(const World& w, const checkers::ReferenceSimulator& sim) {
  std::vector<std::int32_t> s;
  for (const Cell& c : sim.occupied_cells()) s.push_back(w.index(c));
  std::sort(s.begin(), s.end());
  return s;
}

/// Whether some plan collects the world's particles (reference simulator only).
inline bool brute_collectable(const World& world, const Model& model) {
  using State = std::vector<std::int32_t>;
  World probe = world;
  const checkers::ReferenceSimulator first(world, model);
  if (first.collected()) return true;
  std::set<State> seen{occupied(world, first)};
  std::vector<State> queue{*seen.begin()};
  for (std::size_t h = 0; h < queue.size(); ++h) {
    for (auto d : world.directions()) {
      probe.set_particles(queue[h]);
      checkers::ReferenceSimulator sim(probe, model);
      sim.apply(d);
      if (sim.collected()) return true;
      const State next = occupied(world, sim);
      if (seen.insert(next).second) queue.push_back(next);
    }
  }
  return false;
}

}  // namespace tilt::test
