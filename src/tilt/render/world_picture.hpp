#pragma once
// Pictures of worlds: obstacles, free cells, targets and particles (small particles as
// dots whose size and number show how many particles are merged in a cell; large
// particles as discs), labelled cell sets drawn on top (trapped regions and witnesses from
// `analyze`, gadgets from `reduce`), and a plan as a grid of frames. 3D worlds draw their
// layers side by side. Output format by extension (.svg, .png, .pdf).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tilt/core/model.hpp"
#include "tilt/core/world.hpp"
#include "tilt/render/color.hpp"
#include "tilt/render/frames.hpp"

namespace tilt::render {

/// A labelled set of grid cells to highlight (e.g. "bottle 1", "variable x3").
struct CellSet {
  std::string label;                ///< legend text
  std::vector<std::int32_t> cells;  ///< grid indices
  std::optional<Rgb> color;         ///< default: highlight_color(index of the set)
  bool outline_only = false;        ///< draw a frame around each cell instead of a fill
};

/// How a world picture looks.
struct PictureOptions {
  double cell_size = 0;          ///< units per cell; 0 = choose so the picture fits max_side
  double max_side = 1400;        ///< longest side of the picture when cell_size = 0
  bool particles = true;         ///< draw the particles
  bool counts = true;            ///< print multiplicities (cells of >= 14 units only)
  bool grid_lines = true;        ///< thin lines between free cells (cells of >= 6 units)
  std::string title;             ///< drawn above everything (optional)
  std::vector<CellSet> highlights;
  int columns = 0;               ///< frames per row; 0 = choose a near-4:3 arrangement
  bool axes = true;              ///< number the columns (x, under each grid) and rows (y, left of it)
};

/// A coordinate label around a grid: which column or row it numbers and where its text lies
/// (picture units, y down). Every `step`-th column and row is labelled, the step being the
/// smallest of 1, 2, 5, 10, 20, ... at which the labels do not touch.
struct AxisLabel {
  std::string text;
  bool column = true;  ///< true: x (column) number under the grid; false: y (row) number left of it
  int value = 0;       ///< the column or row
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< extent of the text
};

/// Draws the world with its initial particles (after sticky delivery) and highlights.
void draw_world(const std::string& path, const World& world, const Model& model, const PictureOptions& options);

/// Draws one panel per frame (caption: step, command, unique positions, delivered).
void draw_frames(const std::string& path, const World& world, const Model& model, const std::vector<Frame>& frames,
                 const PictureOptions& options);

/// The picture size in units that draw_frames would produce (for tests and callers that
/// lay out documents).
std::pair<double, double> frames_picture_size(const World& world, const Model& model, std::size_t frame_count,
                                              const PictureOptions& options);

/// The picture size in units that draw_world would produce.
std::pair<double, double> world_picture_size(const World& world, const Model& model, const PictureOptions& options);

/// The coordinate labels draw_frames draws, for every panel (for tests and callers that
/// place things next to a picture).
std::vector<AxisLabel> frames_axis_labels(const World& world, const Model& model, std::size_t frame_count,
                                          const PictureOptions& options);

/// The coordinate labels draw_world draws.
std::vector<AxisLabel> world_axis_labels(const World& world, const Model& model, const PictureOptions& options);

/// The cell size draw_frames uses for these options.
double effective_cell_size(const World& world, std::size_t frame_count, const PictureOptions& options);

}  // namespace tilt::render
