#pragma once
// The seeded world families of tiltlab (issue 7): random polyominoes, mazes with a loop
// density, combs, spirals, rooms, vascular trees (branching growth standing in for the
// paper's leaf), filled squares around a sticky target, and n × n worlds. Each family is
// a free function (size, seed, options) -> World, deterministic for its arguments on
// every platform (see rng.hpp), 4-connected, every free non-target cell holding a
// particle. `size` is each family's natural parameter (documented per function and in
// docs/bounds.md); the world records `; family`, `; size`, `; seed` metadata so a file
// says where it came from.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tilt/core/world.hpp"

namespace tilt::generate {

/// Where a family puts a (sticky) target cell.
enum class TargetPlacement {
  None,    ///< no target (the family's default unless it has its own target)
  Centre,  ///< the free cell closest to the bounding box centre (ties: lowest index)
  Random,  ///< a seeded uniformly random free cell
  Corner   ///< the free cell with the smallest x + y (ties: lowest index)
};

/// "none" / "centre" / "random" / "corner".
std::string_view to_string(TargetPlacement p);
/// Parses the names above ("center" accepted).
std::optional<TargetPlacement> parse_target_placement(std::string_view s);

/// Family knobs; each family reads only those it documents.
struct FamilyOptions {
  double loops = 0.1;    ///< maze/rooms: probability that a spare wall/door is opened
  double density = 0.2;  ///< square: obstacle density before keeping the largest component
  std::optional<TargetPlacement> target;  ///< override the family's target placement
};

/// Maze of size × size maze cells on a (2·size−1)² grid: a random spanning tree (randomised
/// depth-first search) plus every remaining wall opened with probability `loops`.
World maze(int size, std::uint64_t seed, double loops);
/// Comb: a spine of 2·size−1 cells with `size` teeth hanging below at even columns, tooth
/// lengths seeded uniformly in [ceil(size/2), size].
World comb(int size, std::uint64_t seed);
/// Square spiral corridor (width 1, walls width 1) inside a size × size box (size >= 1); the
/// seed picks one of the 8 symmetries of the square.
World spiral(int size, std::uint64_t seed);
/// size × size rooms of 4 × 4 cells separated by 1-cell walls; doors of width 1 at seeded
/// positions form a random spanning tree, and every other door opens with prob. `loops`.
World rooms(int size, std::uint64_t seed, double loops);
/// Vascular tree in a size × size box: space-colonisation growth from a root at the bottom
/// centre towards seeded attractor points, veins one cell wide (standing in for the leaf).
World vascular(int size, std::uint64_t seed);
/// Filled square: a size × size square (size odd, even sizes are rounded up) with a sticky
/// target at the centre and a particle on every other cell (Corollary 6's setting).
World filled_square(int size);
/// n × n world: random obstacles of density `density`, then only the largest component is
/// kept (density 0 gives the empty square); size = n.
World square(int size, std::uint64_t seed, double density);

/// Returns `world` with the cell chosen by `placement` made a target (the particle on it,
/// if any, removed); None returns the world unchanged. Metadata are kept.
World with_target(const World& world, TargetPlacement placement, std::uint64_t seed);

/// Largest grid (cells) generate() builds: 2^22, about 160 MiB of World tables.
inline constexpr std::int64_t max_family_cells = std::int64_t{1} << 22;
/// Largest size parameter generate() accepts.
inline constexpr int max_family_size = 1 << 21;

/// Names of all families, in documentation order.
const std::vector<std::string>& family_names();
/// Whether `name` is a family.
bool is_family(std::string_view name);
/// A family member by name with metadata `family`, `size`, `seed` (and the options used).
/// Throws std::invalid_argument for an unknown name, a size below the family's minimum
/// (polyomino 1, maze 1, comb 1, spiral 1, rooms 1, vascular 5, filled_square 1, square 1)
/// or a grid above max_family_cells.
World generate(std::string_view family, int size, std::uint64_t seed, const FamilyOptions& options = {});

}  // namespace tilt::generate
