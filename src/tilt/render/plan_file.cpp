// Plan files: letters, whitespace and comment lines.
#include "tilt/render/plan_file.hpp"

#include <fstream>
#include <sstream>

#include "tilt/core/input_error.hpp"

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
      std::string shown = (c >= 32 && c < 127) ? std::string(1, c) : "\\x" + std::to_string(static_cast<unsigned char>(c));
      throw InputError(name, line, col,
                       "'" + shown + "' is not a move (use u d l r" + std::string(dimensions >= 3 ? " f b" : "") + ")");
    }
    plan.push_back(*d);
  }
  return plan;
}

Plan read_plan_file(const std::string& path, int dimensions) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "cannot read plan file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_plan_text(ss.str(), dimensions, path);
}

}  // namespace tilt::render
