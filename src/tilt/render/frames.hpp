#pragma once
// Replaying a plan for pictures and the replay page: the occupied cells after every
// command together with their multiplicity (how many of the initial particles are merged
// in a cell), obtained by tracking particle identity with Engine::track. Frames are the
// snapshots that pictures draw; the replay page embeds the per-step counts.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "tilt/core/bitset.hpp"
#include "tilt/core/direction.hpp"
#include "tilt/core/engine.hpp"
#include "tilt/core/world.hpp"

namespace tilt::render {

/// One snapshot of a replay.
struct Frame {
  std::size_t step = 0;                 ///< commands applied so far
  std::optional<Direction> command;     ///< the command that produced it (none at step 0)
  Bitset config;                        ///< occupied grid cells
  /// (grid index, number of initial particles in it), increasing grid index.
  std::vector<std::pair<std::int32_t, std::int32_t>> occupied;
  std::size_t delivered = 0;            ///< particles absorbed by sticky targets so far
  /// Number of distinct occupied cells (the paper's "unique positions").
  std::size_t unique() const { return occupied.size(); }
};

/// Steps through a plan, keeping per-cell multiplicities.
class Replayer {
 public:
  /// Starts from engine.start() (sticky targets deliver their starting particles).
  explicit Replayer(const Engine& engine);
  /// Applies one command.
  void step(Direction d);
  /// Commands applied so far.
  std::size_t steps() const { return steps_; }
  /// Current configuration.
  const Bitset& config() const { return config_; }
  /// Particles delivered so far.
  std::size_t delivered() const { return delivered_; }
  /// Distinct occupied cells.
  std::size_t unique() const { return config_.count(); }
  /// Snapshot of the current state (`command` = the last command applied, if any).
  Frame frame() const;

 private:
  const Engine* engine_;
  Bitset config_;
  std::vector<std::int32_t> count_;  // per grid cell
  std::size_t steps_ = 0, delivered_ = 0;
  std::optional<Direction> last_;
};

/// Which steps become frames: 0, every, 2*every, ... and always the final step.
/// `every` = 0 means only the start and the end.
std::vector<std::size_t> frame_steps(std::size_t plan_length, std::size_t every);

/// Replays `plan` and returns the frames at `steps` (increasing, each <= plan length).
std::vector<Frame> replay_frames(const Engine& engine, const Plan& plan, const std::vector<std::size_t>& steps);

/// Unique positions after each prefix of the plan: element k is the count after k commands.
std::vector<std::size_t> unique_counts(const Engine& engine, const Plan& plan);

}  // namespace tilt::render
