#pragma once
// Small helpers shared by the readers (internal to tilt_io): line splitting that keeps
// line numbers, byte positions as line/column, printable renderings of bad bytes.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "tilt/core/input_error.hpp"

namespace tilt::io::detail {

/// One line of a text file without its '\n' (and, if asked, without trailing '\r'/spaces).
struct Line {
  std::string_view text;  ///< the line's characters
  int number = 0;         ///< 1-based line number
};

/// Splits text into lines; `strip` removes trailing '\r' and spaces (SPEC.md .tilt rule),
/// otherwise only one trailing '\r' is removed (CRLF files).
std::vector<Line> split_lines(std::string_view text, bool strip);

/// 1-based line and column of byte `offset` in `text`.
std::pair<int, int> position_of(std::string_view text, std::size_t offset);

/// A character as shown in an error message: 'x', or a byte as 0xNN.
std::string show_char(char c);

/// Whether c is a byte no text world contains (control characters other than tab/CR/LF,
/// NUL, bytes >= 0x80).
bool is_binary_byte(char c);

/// Parses a non-negative decimal integer of at most 9 digits; nothing on any other text.
bool parse_small_uint(std::string_view s, std::int64_t& out);

/// Checks W*H*L against max_grid_cells; throws InputError(name, line, col, ...) when above.
void check_grid_size(std::int64_t w, std::int64_t h, std::int64_t l, const std::string& name, int line, int col);

/// Throws an InputError when the world has no free cell.
void require_free_cell(std::int64_t free_cells, const std::string& name, int line, int col);

}  // namespace tilt::io::detail
