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

/// What a world's `; model MOVE SIZE [sticky|non-sticky]` line declares (SPEC.md "The
/// model of a world"); every part absent when the world has no such line.
struct DeclaredModel {
  std::optional<MoveKind> move;
  std::optional<ParticleSize> size;
  std::optional<bool> sticky;
  /// The line's text as written ("maximal large non-sticky"), empty without one.
  std::string text;
};
/// Parses a `; model` value; throws InputError (naming `source`) when it is malformed.
DeclaredModel parse_declared_model(std::string_view value, const std::string& source);
/// "maximal large non-sticky": the value of a `; model` line for `m`.
std::string model_line(const Model& m);

}  // namespace tilt
