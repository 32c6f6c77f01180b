#pragma once
// The four motion models of SPEC.md (discrete|maximal x small|large) plus sticky targets.
#include <optional>
#include <string>
#include <string_view>

namespace tilt {

/// How far a particle moves per command.
enum class MoveKind { Discrete, Maximal };
/// Whether particles merge (small) or block each other (large).
enum class ParticleSize { Small, Large };

/// A motion model. `sticky` only matters for large particles in worlds with targets:
/// a particle entering a target cell is absorbed (delivered) at that moment.
struct Model {
  MoveKind move = MoveKind::Discrete;
  ParticleSize size = ParticleSize::Small;
  bool sticky = false;

  bool large() const { return size == ParticleSize::Large; }
  bool maximal() const { return move == MoveKind::Maximal; }
  friend bool operator==(const Model&, const Model&) = default;
};

/// "discrete" / "maximal".
std::string_view to_string(MoveKind k);
/// "small" / "large".
std::string_view to_string(ParticleSize s);
/// Parses "discrete" / "maximal".
std::optional<MoveKind> parse_move_kind(std::string_view s);
/// Parses "small" / "large".
std::optional<ParticleSize> parse_particle_size(std::string_view s);

}  // namespace tilt
