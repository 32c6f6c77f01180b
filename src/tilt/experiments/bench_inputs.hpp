#pragma once
// The worlds of a sweep (`tiltlab bench`): world files, folders (every world file in them,
// recursively, in path order), shell globs, generated families (`polyomino:100..300:seeds=1..5`)
// and `@LIST` files naming one input per line. Every world is loaded up front, so a bad
// input stops the sweep before any run starts and each world's hash is known for resuming.
#include <cstdint>
#include <string>
#include <vector>

#include "tilt/core/world.hpp"

namespace tilt::experiments {

/// One world of a sweep.
struct WorldSource {
  std::string name;  ///< the `world` column: a path, or `family:size:seed=S` for a generated one
  World world;
};

/// Parses a list of non-negative integers: `7`, `1..3`, `100..300/50` (a step), or several
/// of these joined by commas (`1..3,10`). Throws InputError naming `what` on bad text or
/// more than 100,000 values.
std::vector<std::uint64_t> parse_number_list(const std::string& text, const std::string& what);

/// Whether `input` names a generated family (`NAME:SIZES[:key=value]...` with NAME a family).
bool is_family_input(const std::string& input);

/// The worlds named by `input` (see the header comment), in a deterministic order. A family
/// input is `FAMILY:SIZES[:seeds=LIST][:loops=P][:density=P][:target=centre|random|corner|none]`
/// (sizes × seeds, seed 1 by default). Throws InputError for a missing file, an empty
/// folder or glob, an unknown family or a bad world file.
std::vector<WorldSource> expand_input(const std::string& input);

/// All inputs in order; a world named twice is kept once (its first place).
std::vector<WorldSource> expand_inputs(const std::vector<std::string>& inputs);

/// A stable 64-bit hash of a world's content (size, cells, particles, designated particle;
/// not its metadata or name), as 16 hex digits: the `world_hash` column.
std::string world_hash(const World& world);

}  // namespace tilt::experiments
