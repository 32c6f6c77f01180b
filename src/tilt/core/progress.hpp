#pragma once
// A live progress line for long runs (exact search, sweeps, experiments): nodes, depth,
// bounds and rate, redrawn in place on stderr at most a few times a second — but only
// when stderr is a terminal, so logs, pipes and tests stay clean. `--quiet` silences it
// for the whole process (set_progress_quiet). Searches take a `Progress*` (may be null)
// and call update() as often as they like: it costs a counter increment between redraws.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

namespace tilt {

/// Silences every Progress in this process (the CLI's --quiet), also those made before (the
/// child processes of a sweep inherit their parent's; Mode::Always excepted).
void set_progress_quiet(bool quiet);
/// Whether --quiet is in force.
bool progress_quiet();

/// What a search reports.
struct ProgressState {
  std::uint64_t nodes = 0;               ///< configurations expanded
  std::uint64_t depth = 0;               ///< current search depth / plan length
  std::optional<std::uint64_t> lower;    ///< proven lower bound
  std::optional<std::uint64_t> upper;    ///< best plan length so far
  std::string note;                      ///< short free text (e.g. "map 07", "strategy first")
  /// A sweep of `total` runs (`nodes` of them done, `failed` of those failed): the line
  /// shows done/total, failures and the time left instead of nodes, depth and rate.
  std::optional<std::uint64_t> total;
  std::uint64_t failed = 0;
};

/// "12.3k", "4.5M": compact counts for the line.
std::string compact_count(double v);
/// The line's text (without the carriage return and erase codes), for a given state,
/// elapsed seconds and label.
std::string format_progress(const std::string& label, const ProgressState& s, double seconds);

/// A live status line on a terminal.
class Progress {
 public:
  /// Auto: draw only when `out` is a terminal and not quiet. Always: draw regardless (tests).
  /// Lines: unless quiet, one plain line per interval (logs of batch jobs, not a terminal).
  enum class Mode { Auto, Always, Never, Lines };
  /// A reporter called `label` (e.g. "exact", "experiment").
  explicit Progress(std::string label, Mode mode = Mode::Auto, std::FILE* out = stderr,
                    double interval_seconds = 0.2);
  /// Erases the line (finish()).
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Whether anything is drawn.
  bool enabled() const { return enabled_; }
  /// Records the state and redraws when the interval has passed.
  void update(const ProgressState& s);
  /// Shorthand for update({nodes, depth, lower, upper}).
  void update(std::uint64_t nodes, std::uint64_t depth, std::optional<std::uint64_t> lower = std::nullopt,
              std::optional<std::uint64_t> upper = std::nullopt);
  /// Redraws now (if enabled).
  void draw();
  /// Erases the line; later updates draw again.
  void finish();
  /// The last state recorded.
  const ProgressState& state() const { return state_; }

 private:
  std::string label_;
  std::FILE* out_;
  bool enabled_;
  bool lines_;
  bool always_;
  bool drawn_ = false;
  std::uint32_t calls_ = 0;
  std::chrono::steady_clock::time_point start_, last_;
  std::chrono::duration<double> interval_;
  ProgressState state_;
};

}  // namespace tilt
