#include "tilt/core/direction.hpp"

#include "tilt/core/escaped_byte.hpp"
#include "tilt/core/input_error.hpp"

namespace tilt {

std::string to_string(const Plan& plan) {
  std::string s;
  s.reserve(plan.size());
  for (auto d : plan) s.push_back(to_letter(d));
  return s;
}

Plan parse_plan(std::string_view letters, int dimensions, const std::string& source) {
  Plan plan;
  plan.reserve(letters.size());
  int line = 1, col = 0;
  for (char c : letters) {
    ++col;
    if (c == '\n') {
      ++line;
      col = 0;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r' || c == ',') continue;
    auto d = from_letter(c);
    if (!d) {
      const std::string shown = escaped_byte(c);
      throw InputError(source, line, col, "unknown move letter '" + shown + "' (expected u d l r" +
                                              std::string(dimensions == 3 ? " f b" : "") + ")");
    }
    if (dimensions != 3 && (*d == Direction::Front || *d == Direction::Back))
      throw InputError(source, line, col, std::string("move '") + c + "' needs a 3D world");
    plan.push_back(*d);
  }
  return plan;
}

}  // namespace tilt
