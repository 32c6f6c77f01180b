#pragma once
// Output formats of the drawing library. The format of a picture is chosen by the file
// extension (.svg, .png, .pdf) so that every command that draws takes a plain `-o FILE`.
#include <string>
#include <string_view>

namespace tilt::render {

/// A vector (SVG, PDF) or raster (PNG) output format.
enum class ImageFormat { Svg, Png, Pdf };

/// The format named by a path's extension (case-insensitive); throws tilt::InputError
/// naming the path for any other extension.
ImageFormat format_from_path(const std::string& path);

/// "svg" / "png" / "pdf".
std::string_view to_string(ImageFormat f);

}  // namespace tilt::render
