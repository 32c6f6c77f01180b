#pragma once
// Options and output shared by the commands: model options, world loading, JSON printing.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <atomic>
#include <initializer_list>
#include <iostream>
#include <limits>
#include <optional>
#include <string>

#include "tilt/analysis/verdict.hpp"
#include "tilt/core/limit_ranges.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/core/outcome_json.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/model_choice.hpp"
#include "tilt/core/world.hpp"
#include "tilt/experiments/unit_sweep.hpp"

namespace tilt::cli {

inline constexpr int exit_ok = 0;
inline constexpr int exit_bad_input = 1;
inline constexpr int exit_internal = 2;
inline constexpr int exit_yes = 10;
inline constexpr int exit_no = 20;
inline constexpr int exit_unknown = 30;
/// The decision commands' exit status for a verdict: 10 yes, 20 no, 30 unknown.
inline int exit_for(analysis::Verdict v) {
  return v == analysis::Verdict::Collectable ? exit_yes : v == analysis::Verdict::NotCollectable ? exit_no : exit_unknown;
}

/// --model and --particles (and --no-sticky) as given on the command line; empty when not
/// given, so that a world's `; model` line (SPEC.md) supplies the default.
struct ModelOptions {
  std::string move;
  std::string particles;
  bool no_sticky = false;
  /// The model for `world`: its `; model` line, overridden by the options given.
  Model model(const World& world) const;
  /// Whether a given option contradicts the world's `; model` line.
  bool conflict(const World& world) const;
  /// "--model discrete overrides the world's '; model maximal large non-sticky'".
  std::string conflict_note(const World& world) const;
  /// The options as a ModelChoice (tilt/core/model_choice.hpp).
  ModelChoice choice() const;
};
/// Adds --model, --particles, --no-sticky.
void add_model_options(CLI::App* cmd, ModelOptions& o);

/// --allow-loss K|all and --ignore-sensitive (SPEC.md "Exits, sensitive cells, losses").
struct GoalOptions {
  std::string allow_loss;
  bool ignore_sensitive = false;
  /// The goal's loss allowance (any_loss for "all"); throws InputError when malformed.
  std::size_t loss() const;
};
/// Adds --allow-loss and --ignore-sensitive.
void add_goal_options(CLI::App* cmd, GoalOptions& o);
/// The one rule for every numeric option (issue 24): an integer is plain decimal digits, a
/// real a finite decimal (no nan, inf or hex), and either lies in [lo, hi] (reals: above lo
/// when `above_lo`). A bad value is refused with one short line naming the option and the
/// range ("--max-nodes: expected an integer from 0 to 18446744073709551615, got '-1'"); the
/// value is echoed only when short. Validators are named "number".
CLI::Validator integer_in(std::uint64_t lo, std::uint64_t hi);
CLI::Validator real_in(double lo, double hi, bool above_lo = false);
/// The ranges of the limit options (tilt/core/limit_ranges.hpp, shared with the Python package).
inline constexpr std::uint64_t max_memory_mb_option = max_memory_mb_accepted;
inline constexpr double max_seconds_option = max_seconds_accepted;
/// Gives every numeric option of `app` and its subcommands that has no "number" validator
/// the rule of its type (unsigned: 0 to 2^64-1; signed: the int64 range; real: finite), so
/// that no option is converted without the rule.
void apply_number_rule(CLI::App& app);

/// --max-nodes, --max-memory-mb, --max-seconds (0 = unlimited). `memory_default_mb`: the
/// memory limit the command applies when none is given (0: none), as its help says.
void add_limit_options(CLI::App* cmd, Limits& limits, std::uint64_t memory_default_mb = 0);

/// World-reading options (--threshold, --largest-component, --swamp-water blocked|free ...).
struct WorldOptions {
  double threshold = 0.5;
  bool threshold_given = false;      ///< --threshold was given (images only)
  bool largest_component = false;
  std::string swamp_water = "free";
  std::string crop;                  ///< image: "X,Y,W,H" rectangle to keep first (empty = all)
  std::string resize;                ///< image: "WxH" grid size to resample to (empty = keep)
  std::string resample = "nearest";  ///< image: nearest | average
  std::string input_format;          ///< force a reader (tilt map pbm pgm png wkt); empty = detect
  double cell_size = 0;              ///< WKT polygons: the rasterisation cell size (required for .wkt)
  bool swamp_water_given = false;    ///< --swamp-water was given (.map only)
  bool resample_given = false;       ///< --resample was given (images only)
};
/// Adds the world-reading options.
void add_world_options(CLI::App* cmd, WorldOptions& o);
/// Reads a world file (format by content or extension, WKT polygons with --cell-size;
/// `-` = stdin); throws InputError, also for an option that does not apply to the world's
/// format (--crop on a .tilt world, --swamp-water on an image).
World load_world(const std::string& path, const WorldOptions& o);

/// Parses "X,Y" or "X,Y,Z" into a free cell's grid index; throws InputError naming `what`.
std::int32_t parse_cell(const World& w, const std::string& text, const std::string& what);
/// `render --frames` value: "every:K" (K >= 1, at most 9 digits) gives K, "all" 1, "ends" 0
/// (start and end only), "auto" about eight frames for a plan of `plan_length` commands
/// (1 for plans of at most 8); anything else throws InputError naming --frames.
std::size_t parse_frames_every(const std::string& text, std::size_t plan_length);
/// Prints one JSON object on stdout.
void print_json(const nlohmann::json& j);
/// Prints the `keys` of `j` that are present and not null as `key: value` lines (strings
/// bare, booleans true/false, seconds with six decimals, upper bounds as "22 (exact), 24
/// (greedy)") — the text output of a command, in the JSON's words.
void print_text(const nlohmann::json& j, std::initializer_list<const char*> keys);
/// The budget of one command: `limits`, with the process's Ctrl-C flag as its stop flag.
Budget command_budget(const Limits& limits);
/// Writes `text` to `path` (`-` = stdout); throws InputError naming `option` when it cannot.
void write_text_file(const std::string& path, const std::string& option, const std::string& text);
/// "K/N" (1 <= K <= N) of --shard; throws InputError naming --shard.
std::pair<unsigned, unsigned> parse_shard(const std::string& text);

/// --jobs, --shard K/N, --units-out FILE and --merge FILE... of the sweeps made of units
/// (check bounds, check worst, experiment paper; docs/bench.md "Other sweeps").
struct UnitCliOptions {
  unsigned jobs = 1;
  std::string shard;  ///< empty: no shard
  std::string units_out;
  std::vector<std::string> merge;
  /// The options for experiments::unit_map; throws InputError for a bad --shard.
  experiments::UnitOptions options() const;
};
/// Adds the four options; `jobs_help` says what runs at once.
void add_unit_options(CLI::App* cmd, UnitCliOptions& o, const std::string& jobs_help);
/// sweep() — a call that runs its units through an experiments::unit_map — or nothing when
/// this process has no outputs to write: an MPI rank other than 0 (rank 0 writes), or a
/// shard that wrote its units to --units-out (its summary line goes to stderr).
template <class Sweep>
auto run_units(Sweep&& sweep) -> std::optional<decltype(sweep())> {
  try {
    return sweep();
  } catch (const experiments::RankServed&) {
    return std::nullopt;
  } catch (const experiments::ShardWritten& shard) {
    std::cerr << shard.message << "\n";
    return std::nullopt;
  }
}

/// Raised by the first Ctrl-C (SIGINT); a second one ends the process.
const std::atomic<bool>& interrupt_flag();
/// Installs the SIGINT handler that raises interrupt_flag().
void install_interrupt_handler();

}  // namespace tilt::cli
