#pragma once
// Reading and writing worlds: the native .tilt text format (SPEC.md), Moving AI .map,
// PBM/PGM/PNG images (free = bright pixel) and the plain DFA text format of synchronizing-
// word solvers. Readers check everything and throw tilt::InputError with FILE:LINE:COL on
// bad input (never a guess, never a crash); writers are exact inverses where the format
// can hold the information. docs/formats.md describes every format and limit.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "tilt/core/model.hpp"
#include "tilt/core/world.hpp"

namespace tilt::io {

/// The world file formats tiltlab knows.
enum class Format { Tilt, Map, Pbm, Pgm, Png, Synchro };

/// "tilt" / "map" / "pbm" / "pgm" / "png" / "synchro".
std::string_view to_string(Format f);
/// Parses a format name (as above; "aut" is accepted for synchro).
std::optional<Format> parse_format(std::string_view name);
/// The format implied by a file name's extension (.tilt .map .pbm .pgm .png .aut), if any.
std::optional<Format> format_from_extension(const std::string& path);

/// How images are resampled onto the grid before thresholding.
enum class Resample {
  Nearest,  ///< grid cell (x, y) takes pixel (floor((x+0.5)*Wi/W), floor((y+0.5)*Hi/H))
  Average   ///< grid cell takes the mean brightness of the pixels its area covers (exact box filter)
};

/// Options for the readers. Image options are ignored for text formats.
struct ReadOptions {
  double threshold = 0.5;            ///< image: free iff brightness/maxval > threshold
  bool largest_component = false;    ///< keep only the largest 4/6-connected free component (any format)
  bool swamp_water_blocked = false;  ///< .map: `S` and `W` are obstacles instead of free
  int crop_x = 0;                    ///< image: left column of the crop rectangle
  int crop_y = 0;                    ///< image: top row of the crop rectangle
  int crop_width = 0;                ///< image: crop to this many columns first (0 = no crop)
  int crop_height = 0;               ///< image: crop to this many rows first (0 = no crop)
  int resize_width = 0;              ///< image: resample to this many columns (0 = keep)
  int resize_height = 0;             ///< image: resample to this many rows (0 = keep)
  Resample resample = Resample::Nearest;  ///< image: how to resample when resizing
  std::optional<Format> format;      ///< force a format instead of detecting it
};

/// Reads a world file; the format comes from ReadOptions::format, else the content
/// (PNG signature, `P1`..`P5`, a .map `type` header), else the extension, else .tilt.
World read_world(const std::string& path, const ReadOptions& options = {});
/// Parses a world from bytes already in memory; `name` is used in error messages.
World parse_world(std::string_view bytes, const std::string& name, const ReadOptions& options = {});

/// Parses .tilt text (SPEC.md "Native world format"); `name` appears in errors.
World parse_tilt(std::string_view text, const std::string& name);
/// Formats a world as .tilt text; parse_tilt(format_tilt(w)) reproduces w.
std::string format_tilt(const World& world);

/// Parses a Moving AI .map (every free cell holds a particle).
World parse_map(std::string_view text, const std::string& name, bool swamp_water_blocked = false);
/// Formats a 2D world as a Moving AI .map (`.` free, `@` obstacle; targets and particle
/// placement are not representable and are dropped). Throws InputError for 3D worlds.
std::string format_map(const World& world);

/// Parses a PBM (P1/P4) or PGM (P2/P5) image into a world (see ReadOptions).
World parse_pnm(std::string_view bytes, const std::string& name, const ReadOptions& options = {});
/// Decodes a PNG (any colour type, via libpng) into a world (see ReadOptions).
World parse_png(std::string_view bytes, const std::string& name, const ReadOptions& options = {});
/// Formats a 2D world as a binary PBM (P4): black = obstacle, white = free.
std::string format_pbm(const World& world);
/// Formats a 2D world as a binary PGM (P5, maxval 255): 0 obstacle, 255 free, 128 target.
std::string format_pgm(const World& world);

/// The DFA of small particles under `model` (discrete or maximal moves) in the plain text
/// format of the published synchronizing-word solvers: a line `K N` (letters, states),
/// then for every state (free cell in dense order) one line with its successor under
/// each letter u d l r (f b in 3D). States are 0-based.
std::string format_synchro(const World& world, MoveKind move);

/// The bytes write_world would write for `format` (PNG output is not supported: throws
/// InputError naming `name`, as for a 3D world as .map).
std::string format_world(const World& world, Format format, MoveKind move = MoveKind::Discrete,
                         const std::string& name = "<output>");

/// Writes `world` to `path` in `format` (default: by extension; .tilt when unknown).
/// `move` is used only by the synchro format. Throws InputError when the file cannot be
/// written or the format cannot hold the world (e.g. a 3D world as .map).
void write_world(const World& world, const std::string& path, std::optional<Format> format = std::nullopt,
                 MoveKind move = MoveKind::Discrete);

/// Keeps only the largest face-connected component of free space (ties: the one containing
/// the lowest grid index); particles and the designated particle outside it are dropped.
World keep_largest_component(const World& world);

}  // namespace tilt::io
