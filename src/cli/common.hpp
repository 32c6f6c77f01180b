#pragma once
// Options and output shared by the commands: model options, world loading, JSON printing.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "tilt/core/limits.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/world.hpp"

namespace tilt::cli {

inline constexpr int exit_ok = 0;
inline constexpr int exit_bad_input = 1;
inline constexpr int exit_internal = 2;
inline constexpr int exit_yes = 10;
inline constexpr int exit_no = 20;
inline constexpr int exit_unknown = 30;

/// --model and --particles (and --no-sticky) as given on the command line.
struct ModelOptions {
  std::string move = "discrete";
  std::string particles = "small";
  bool no_sticky = false;
  /// The model; large particles in a world with targets use sticky targets unless --no-sticky.
  Model model() const;
};
/// Adds --model, --particles, --no-sticky.
void add_model_options(CLI::App* cmd, ModelOptions& o);

/// --max-nodes, --max-memory-mb, --max-seconds (0 = unlimited).
void add_limit_options(CLI::App* cmd, Limits& limits);

/// World-reading options (--threshold, --largest-component, --swamp-water blocked|free ...).
struct WorldOptions {
  double threshold = 0.5;
  bool largest_component = false;
  std::string swamp_water = "free";
  std::string crop;                  ///< image: "X,Y,W,H" rectangle to keep first (empty = all)
  std::string resize;                ///< image: "WxH" grid size to resample to (empty = keep)
  std::string resample = "nearest";  ///< image: nearest | average
  std::string input_format;          ///< force a reader (tilt map pbm pgm png); empty = detect
};
/// Adds the world-reading options.
void add_world_options(CLI::App* cmd, WorldOptions& o);
/// Reads a world file (format by content or extension); throws InputError.
World load_world(const std::string& path, const WorldOptions& o);

/// [x,y] or [x,y,z] for a grid index.
nlohmann::json cell_json(const World& w, std::int32_t i);
/// Parses "X,Y" or "X,Y,Z" into a free cell's grid index; throws InputError naming `what`.
std::int32_t parse_cell(const World& w, const std::string& text, const std::string& what);
/// `render --frames` value: "every:K" (K >= 1, at most 9 digits) gives K, "all" 1, "ends" 0
/// (start and end only), "auto" about eight frames for a plan of `plan_length` commands
/// (1 for plans of at most 8); anything else throws InputError naming --frames.
std::size_t parse_frames_every(const std::string& text, std::size_t plan_length);
/// Prints one JSON object on stdout.
void print_json(const nlohmann::json& j);

}  // namespace tilt::cli
