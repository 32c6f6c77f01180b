// Plan files: letters, whitespace and comment lines.
#include "tilt/render/plan_file.hpp"

#include "tilt/core/escaped_byte.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/io/file_io.hpp"

namespace tilt::render {

Plan parse_plan_text(const std::string& text, int dimensions, const std::string& name) {
  Plan plan;
  int line = 1, col = 0;
  bool line_start = true, comment = false;
  for (char c : text) {
    ++col;
    if (c == '\n') {
      ++line;
      col = 0;
      line_start = true;
      comment = false;
      continue;
    }
    if (comment) continue;
    if (line_start && (c == ';' || c == '#')) {
      comment = true;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r' || c == ',') continue;
    line_start = false;
    auto d = from_letter(c);
    if (!d || (dimensions < 3 && (*d == Direction::Front || *d == Direction::Back))) {
      const std::string shown = escaped_byte(c);
      throw InputError(name, line, col,
                       "'" + shown + "' is not a move (use u d l r" + std::string(dimensions >= 3 ? " f b" : "") + ")");
    }
    plan.push_back(*d);
  }
  return plan;
}

Plan read_plan_file(const std::string& path, int dimensions) {
  return parse_plan_text(io::read_input(path), dimensions, path);
}

}  // namespace tilt::render
