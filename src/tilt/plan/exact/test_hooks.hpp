#pragma once
// Internal to the exact solver: what the tests look into (not part of exact_search.hpp).
#include <cstdint>
#include <vector>

#include "tilt/core/engine.hpp"
#include "tilt/plan/exact_search.hpp"

namespace tilt::plan::detail {

/// Small particles: builds the merge-distance tables and the fourth-cell lists of
/// ExactOptions::fourth_cells for the engine's world and counts list entries that
/// disagree with the quadruple table (wrong cell or value, out of order — by value, then
/// larger cell first —, a wrong length, or an unlisted cell that should have been listed
/// before the last one); -1 when no lists were built (large particles, fewer than 8 free
/// cells).
long fourth_list_errors(const Engine& engine, int fourth_cells);

/// Small particles: the quadruple merge-distance table of the engine's world as the
/// search builds it (on the build threads), one byte per quadruple of dense cells i < j <
/// k < l in the order l, k, j, i (outermost first); 255 = never merges. Empty when no
/// table was built.
std::vector<std::uint8_t> quadruple_table(const Engine& engine);

/// exact_search (small particles) with the sub-swarm bound of ExactOptions::sub_swarm also
/// on worlds small enough for the quadruple table.
PlanResult exact_search_sub_swarm_anywhere(const Engine& engine, const Bitset& start, const Limits& limits,
                                          const ExactOptions& options);

}  // namespace tilt::plan::detail
