#pragma once
// What a world format cannot hold: `convert` (and Python's `World.save`) refuse to drop any
// of it silently.
#include <string>
#include <vector>

#include "tilt/core/world.hpp"
#include "tilt/io/world_io.hpp"

namespace tilt::io {

/// The parts of `world` that writing it as `format` would lose, in words ("the 2 target
/// cells", "the designated particle ('; deliver')", "3 of 9 particles: the format reads back
/// as every free cell full", …); empty when the format keeps the world. The synchro DFA text
/// is the automaton by design and loses nothing it is meant to hold.
std::vector<std::string> format_losses(const World& world, Format format);

}  // namespace tilt::io
