#pragma once
// The model a question runs under (SPEC.md "The model of a world"): each part the caller
// gives wins, else the world's `; model` line, else discrete small; large particles use
// sticky targets unless the caller or the line says non-sticky. The program's --model,
// --particles, --no-sticky and the Python package's model=, particles=, sticky= both go
// through choose_model, so a world's declared model is the default of every call.
#include <optional>
#include <string>

#include "tilt/core/model.hpp"
#include "tilt/core/world.hpp"

namespace tilt {

/// What the caller gave; every part absent means "the world's, else the default".
struct ModelChoice {
  std::optional<MoveKind> move;
  std::optional<ParticleSize> size;
  std::optional<bool> sticky;  ///< false: --no-sticky; true: sticky even if the line says non-sticky
};

/// The world's `; model` line (every part absent without one); throws InputError when it
/// is malformed.
DeclaredModel declared_model(const World& world);
/// The model for `world` under `choice`.
Model choose_model(const World& world, const ModelChoice& choice);
/// "--model discrete overrides the world's '; model maximal large non-sticky'" when a given
/// part contradicts the world's line (`names` spell the parts as the caller knows them:
/// "--model", "--particles", "--no-sticky"), else "".
std::string override_note(const World& world, const ModelChoice& choice, const std::string& move_name,
                          const std::string& size_name, const std::string& sticky_name);

}  // namespace tilt
