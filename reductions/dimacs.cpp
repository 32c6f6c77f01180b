#include "reductions/dimacs.hpp"

#include <cstdint>
#include "tilt/core/input_error.hpp"
#include "tilt/io/file_io.hpp"

namespace tilt::reductions {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

struct Token {
  std::string_view text;
  int line = 0, col = 0;
};

// Splits one line into whitespace-separated tokens with their columns.
std::vector<Token> tokens_of(std::string_view line, int number) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && !is_space(line[j])) ++j;
    out.push_back({line.substr(i, j - i), number, static_cast<int>(i) + 1});
    i = j;
  }
  return out;
}

// Parses a decimal integer with optional sign; false for anything else or > 10 digits.
bool parse_int(std::string_view s, std::int64_t& out) {
  std::size_t i = 0;
  bool neg = false;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) {
    neg = s[i] == '-';
    ++i;
  }
  if (i == s.size() || s.size() - i > 10) return false;
  std::int64_t v = 0;
  for (; i < s.size(); ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
    v = v * 10 + (s[i] - '0');
  }
  out = neg ? -v : v;
  return true;
}

std::string show(std::string_view t) {
  std::string s;
  for (char c : t) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "0x%02X", static_cast<unsigned char>(c));
      s += buf;
    } else {
      s += c;
    }
  }
  return s;
}

}  // namespace

Cnf parse_dimacs(std::string_view text, const std::string& name) {
  Cnf f;
  bool have_header = false;
  std::int64_t declared = 0;
  int header_line = 0, header_col = 0;  // position of the clause count in the header
  std::vector<int> clause;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view line = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    ++line_no;
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    const auto toks = tokens_of(line, line_no);
    if (toks.empty()) continue;
    const auto first = toks.front().text;
    if (first[0] == 'c') continue;  // comment line (c, c..., anywhere in the file)
    if (first == "%") break;        // SATLIB trailer: the rest is not part of the formula
    if (first == "p") {
      if (have_header) throw InputError(name, line_no, toks[0].col, "second 'p cnf' header");
      if (!clause.empty() || !f.clauses.empty())
        throw InputError(name, line_no, toks[0].col, "'p cnf' header after the first clause");
      if (toks.size() < 2 || toks[1].text != "cnf")
        throw InputError(name, line_no, toks.size() < 2 ? static_cast<int>(line.size()) + 1 : toks[1].col,
                         "expected 'p cnf VARIABLES CLAUSES'");
      if (toks.size() != 4)
        throw InputError(name, line_no, toks.size() > 4 ? toks[4].col : static_cast<int>(line.size()) + 1,
                         toks.size() > 4 ? "unexpected text after 'p cnf VARIABLES CLAUSES'"
                                         : "expected 'p cnf VARIABLES CLAUSES'");
      std::int64_t v = 0, c = 0;
      if (!parse_int(toks[2].text, v) || v < 0)
        throw InputError(name, line_no, toks[2].col, "bad variable count '" + show(toks[2].text) + "' in the header");
      // Checked before anything is sized by it (Z3 makes one constant per declared variable).
      if (v > max_dimacs_variables)
        throw InputError(name, line_no, toks[2].col,
                         "the header declares " + counted(v, "variable") + ", over the limit of " +
                             std::to_string(max_dimacs_variables));
      if (!parse_int(toks[3].text, c) || c < 0 || c > 1000000000)
        throw InputError(name, line_no, toks[3].col, "bad clause count '" + show(toks[3].text) + "' in the header");
      f.variables = static_cast<int>(v);
      declared = c;
      header_line = line_no;
      header_col = toks[3].col;
      have_header = true;
      continue;
    }
    for (const auto& t : toks) {
      std::int64_t lit = 0;
      if (!parse_int(t.text, lit))
        throw InputError(name, t.line, t.col, "'" + show(t.text) + "' is not a literal (expected an integer)");
      if (!have_header)
        throw InputError(name, t.line, t.col, "clause before the 'p cnf VARIABLES CLAUSES' header");
      if (lit == 0) {
        if (clause.empty()) throw InputError(name, t.line, t.col, "empty clause (a 0 that closes no literal)");
        f.clauses.push_back(std::move(clause));
        clause.clear();
        continue;
      }
      if (lit > f.variables || -lit > f.variables)
        throw InputError(name, t.line, t.col,
                         "literal " + std::string(t.text) + " is out of range (the header declares " +
                             counted(f.variables, "variable") + ")");
      clause.push_back(static_cast<int>(lit));
    }
  }
  if (!have_header) throw InputError(name, line_no > 0 ? 1 : 0, 1, "no 'p cnf VARIABLES CLAUSES' header");
  if (!clause.empty()) f.clauses.push_back(std::move(clause));  // missing final 0
  if (static_cast<std::int64_t>(f.clauses.size()) != declared)
    throw InputError(name, header_line, header_col,
                     "the header declares " + counted(declared, "clause") + " but the file has " +
                         std::to_string(f.clauses.size()));
  return f;
}

Cnf read_dimacs(const std::string& path) { return parse_dimacs(io::read_input(path, max_dimacs_bytes), path); }

}  // namespace tilt::reductions
