#pragma once
// Slip (SPEC.md "Exits, sensitive cells, losses"): at every command each particle
// independently fails to move with probability P — under discrete moves it stays for that
// command; under maximal moves it stops after each unit step with probability P (so a
// particle that can move makes at least one step). A merged small particle moves or slips
// as one; a large particle that slips blocks those behind it. Particles are followed one
// unit step at a time (the fast engine's tables assume no slip); exits lose and sticky
// targets deliver as without slip. Small particles that end a command on one cell merge.
// A Monte Carlo estimate over seeded trials: deterministic for a seed.
#include <cstdint>
#include <string>
#include <utility>

#include "tilt/core/direction.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/world.hpp"

namespace tilt {

/// What slip_trials() estimated.
struct SlipStats {
  double p = 0;                     ///< the slip probability asked for
  std::uint64_t seed = 0;           ///< the seed of the trials
  std::uint64_t trials = 0;
  std::uint64_t collected = 0;      ///< trials that ended collected (Engine::collected's goal)
  double probability = 0;           ///< collected / trials
  double low = 0, high = 0;         ///< 95 % Wilson score interval of the probability
  double mean_lost = 0;             ///< initial particles lost through exits, per trial
  double mean_unique = 0;           ///< occupied cells at the end, per trial
};

/// Replays `plan` `trials` times under slip probability `p` (0..1) from the world's
/// initial particles, with a generator seeded by `seed`.
SlipStats slip_trials(const World& world, const Model& model, const Plan& plan, double p, std::uint64_t trials,
                      std::uint64_t seed);

/// The one line `simulate` and `collect --evaluate-slip` print for `s`.
std::string slip_line(const SlipStats& s);

/// The 95 % Wilson score interval of `successes` out of `trials` (trials > 0).
std::pair<double, double> wilson_interval(std::uint64_t successes, std::uint64_t trials);

}  // namespace tilt
