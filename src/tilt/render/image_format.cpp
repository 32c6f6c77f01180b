// Extension -> output format.
#include "tilt/render/image_format.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "tilt/core/input_error.hpp"

namespace tilt::render {

ImageFormat format_from_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".svg") return ImageFormat::Svg;
  if (ext == ".png") return ImageFormat::Png;
  if (ext == ".pdf") return ImageFormat::Pdf;
  throw InputError(path, 0, 0, "unknown picture format '" + ext + "' (use .svg, .png or .pdf)");
}

std::string_view to_string(ImageFormat f) {
  switch (f) {
    case ImageFormat::Svg: return "svg";
    case ImageFormat::Png: return "png";
    case ImageFormat::Pdf: return "pdf";
  }
  return "?";
}

}  // namespace tilt::render
