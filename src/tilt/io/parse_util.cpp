#include "tilt/io/parse_util.hpp"

#include <cstdio>

#include "tilt/core/limits.hpp"
#include "tilt/core/world.hpp"

namespace tilt::io::detail {

bool LineCursor::next(Line& line) {
  if (pos_ >= text_.size()) return false;
  const std::size_t e = text_.find('\n', pos_);
  std::string_view l = text_.substr(pos_, e == std::string_view::npos ? std::string_view::npos : e - pos_);
  pos_ = e == std::string_view::npos ? text_.size() : e + 1;
  if (strip_) {
    while (!l.empty() && (l.back() == '\r' || l.back() == ' ')) l.remove_suffix(1);
  } else if (!l.empty() && l.back() == '\r') {
    l.remove_suffix(1);
  }
  line = {l, ++number_};
  // A world's text can take seconds to walk: the question's deadline covers it.
  if ((number_ & 255) == 0) check_budget_in_scope("reading the world");
  return true;
}

std::pair<int, int> position_of(std::string_view text, std::size_t offset) {
  int line = 1, col = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

std::string show_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 33 && u < 127) return std::string("'") + c + "'";
  if (c == ' ') return "' ' (space)";
  if (c == '\t') return "'\\t' (tab)";
  char buf[16];
  std::snprintf(buf, sizeof buf, "byte 0x%02X", u);
  return buf;
}

bool is_binary_byte(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u >= 0x80 || (u < 32 && c != '\t' && c != '\r' && c != '\n');
}

bool parse_small_uint(std::string_view s, std::int64_t& out) {
  while (s.size() > 1 && s.front() == '0') s.remove_prefix(1);  // 0000000002 is 2, not absurd
  if (s.empty() || s.size() > 9) return false;
  std::int64_t v = 0;
  for (char c : s) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + (c - '0');
  }
  out = v;
  return true;
}

void check_grid_size(std::int64_t w, std::int64_t h, std::int64_t l, const std::string& name, int line, int col) {
  // Each factor is below 2^31 here, so compare step by step to avoid overflow.
  const bool too_big = w > max_grid_cells || h > max_grid_cells || l > max_grid_cells || w * h > max_grid_cells ||
                       w * h * l > max_grid_cells;
  if (too_big)
    throw InputError(name, line, col,
                     "world too large: " + std::to_string(w) + " x " + std::to_string(h) +
                         (l > 1 ? " x " + std::to_string(l) : std::string()) + " cells (limit " +
                         std::to_string(max_grid_cells) + " grid cells)");
  // The question's memory limit covers the world: refuse before building what would not fit.
  if (const std::uint64_t mb = tilt::detail::ambient().max_memory_mb) {
    const std::uint64_t need = world_bytes(static_cast<std::uint64_t>(w * h * l), l > 1 ? 3 : 2);
    if (need > (mb << 20))
      throw LimitReached(StopReason::Memory, "the world (" + std::to_string(w) + " x " + std::to_string(h) +
                                                 (l > 1 ? " x " + std::to_string(l) : std::string()) + " cells) would take " +
                                                 std::to_string((need + (1 << 20) - 1) >> 20) +
                                                 " MiB, more than the memory limit of " + std::to_string(mb) +
                                                 " MiB, which covers the world too");
  }
}

std::string count_of(std::int64_t n, std::string_view noun) {
  return std::to_string(n) + " " + std::string(noun) + (n == 1 ? "" : "s");
}

void require_free_cell(std::int64_t free_cells, const std::string& name, int line, int col) {
  if (free_cells == 0) throw InputError(name, line, col, "world has no free cell");
}

}  // namespace tilt::io::detail
