#pragma once
// The replay page: ONE self-contained HTML file (inline CSS and JS, no network) that
// animates a plan with play, pause, step, back, a speed slider and a step scrubber,
// showing the command, the step number, the unique positions, (sticky targets) the
// delivered particles and (exits) the particles lost so far; exits and sensitive cells are
// drawn, and a frame after which a particle rests on a sensitive cell is flagged. The page carries the world and the plan and runs its own small
// JavaScript simulator of the four motion models; every step it computes is checked
// against tiltlab's own frames embedded in the page (unique count and a hash of the
// occupied cells for every step, full occupied-cell lists at checkpoints), and the page
// says "all N steps match tiltlab" or names the first step that differs.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tilt/core/direction.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/world.hpp"

namespace tilt::render {

/// Options of the replay page.
struct ReplayOptions {
  std::string title = "tiltlab replay";  ///< page title and heading
  std::string source;                    ///< world file name shown under the heading
  /// Total number of cell indices embedded in full checkpoints (the start and the end are
  /// always embedded; intermediate checkpoints are spread evenly within this budget).
  std::size_t checkpoint_budget = 400000;
};

/// The hash of an occupied-cell set that the page recomputes: 32-bit FNV-1a over the
/// increasing grid indices (h = (h ^ i) * 16777619, from 2166136261).
std::uint32_t occupancy_hash(const std::vector<std::int32_t>& increasing_cells);

/// What the page embeds about tiltlab's own replay (exposed for tests).
struct ReplayTrace {
  std::vector<std::size_t> unique;     ///< per step 0..n
  std::vector<std::uint32_t> hash;     ///< per step 0..n
  std::vector<std::size_t> delivered;  ///< per step 0..n
  std::vector<std::size_t> lost;       ///< per step 0..n: initial particles lost through exits so far
  /// Steps 1..n after which a particle rests on a sensitive cell (SPEC.md "rests").
  std::vector<std::size_t> sensitive_steps;
  std::vector<std::size_t> checkpoint_steps;
  std::vector<std::vector<std::int32_t>> checkpoint_cells;
  bool collected = false;              ///< after the last command
};

/// Replays with the fast engine and records the trace.
ReplayTrace replay_trace(const World& world, const Model& model, const Plan& plan, std::size_t checkpoint_budget);

/// The HTML page as a string.
std::string replay_html(const World& world, const Model& model, const Plan& plan, const ReplayOptions& options);

/// Writes the page; throws InputError when the file cannot be written.
void write_replay(const std::string& path, const World& world, const Model& model, const Plan& plan,
                  const ReplayOptions& options);

}  // namespace tilt::render
