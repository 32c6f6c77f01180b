#pragma once
// Which reader a world file goes to (kept apart from world_io.hpp, which most of the tree
// includes): the forced format, else the content (PNG signature, `P1`..`P5`, a .map `type`
// header), else the extension, else .tilt. parse_world decides the same way.
#include <optional>
#include <string>
#include <string_view>

#include "tilt/io/world_io.hpp"

namespace tilt::io {

/// The format parse_world reads `bytes` (named `name`) as.
Format detect_format(std::string_view bytes, const std::string& name, std::optional<Format> forced = std::nullopt);

}  // namespace tilt::io
