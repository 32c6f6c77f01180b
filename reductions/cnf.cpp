#include "reductions/cnf.hpp"

#include <cstdlib>

#include "tilt/core/input_error.hpp"

namespace tilt::reductions {

std::string counted(std::int64_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

bool satisfies(const Cnf& f, const Assignment& a) {
  for (const auto& c : f.clauses) {
    bool sat = false;
    for (int lit : c) {
      const auto v = static_cast<std::size_t>(std::abs(lit));
      if (v < a.size() && a[v] == (lit > 0)) {
        sat = true;
        break;
      }
    }
    if (!sat) return false;
  }
  return true;
}

std::size_t max_width(const Cnf& f) {
  std::size_t w = 0;
  for (const auto& c : f.clauses) w = std::max(w, c.size());
  return w;
}

Assignment parse_assignment(const std::string& text, int variables) {
  Assignment a(static_cast<std::size_t>(variables) + 1, false);
  std::vector<int> seen(static_cast<std::size_t>(variables) + 1, 0);
  std::size_t i = 0;
  while (i < text.size()) {
    const char ch = text[i];
    if (ch == ' ' || ch == '\t' || ch == ',' || ch == '\n' || ch == '\r') {
      ++i;
      continue;
    }
    const std::size_t start = i;
    std::size_t j = i;
    if (text[j] == '-' || text[j] == '+') ++j;
    const std::size_t digits = j;
    while (j < text.size() && text[j] >= '0' && text[j] <= '9') ++j;
    const int col = static_cast<int>(start) + 1;
    std::size_t end = j;
    while (end < text.size() && text[end] != ' ' && text[end] != '\t' && text[end] != ',' && text[end] != '\n') ++end;
    const std::string token = text.substr(start, end - start);
    if (j == digits || j != end || j - digits > 9)
      throw InputError("--assignment", 1, col, "'" + token + "' is not a literal (expected an integer like 3 or -3)");
    const long lit = std::strtol(token.c_str(), nullptr, 10);
    i = end;
    if (lit == 0) continue;  // DIMACS-style terminator
    const long v = std::labs(lit);
    if (v > variables)
      throw InputError("--assignment", 1, col,
                       "literal " + token + " is out of range (the formula has " + counted(variables, "variable") + ")");
    const int sign = lit > 0 ? 1 : -1;
    auto& s = seen[static_cast<std::size_t>(v)];
    if (s == -sign) throw InputError("--assignment", 1, col, "variable " + std::to_string(v) + " is given both signs");
    s = sign;
    a[static_cast<std::size_t>(v)] = lit > 0;
  }
  return a;
}

std::string to_string(const Assignment& a) {
  std::string out;
  for (std::size_t v = 1; v < a.size(); ++v) {
    if (!out.empty()) out += ' ';
    out += (a[v] ? "" : "-") + std::to_string(v);
  }
  return out;
}

}  // namespace tilt::reductions
