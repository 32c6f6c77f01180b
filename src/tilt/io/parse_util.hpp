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

/// Walks the lines of a text one at a time, so that a reader keeps no table of lines (a
/// file of newlines would otherwise cost 24 bytes per byte). `strip` removes trailing '\r'
/// and spaces (SPEC.md .tilt rule), otherwise only one trailing '\r' is removed (CRLF).
/// A final '\n' ends the last line; it does not start an empty one.
class LineCursor {
 public:
  LineCursor(std::string_view text, bool strip) : text_(text), strip_(strip) {}
  /// Reads the next line into `line`; false after the last one.
  bool next(Line& line);
  /// Whether every line has been read.
  bool done() const { return pos_ >= text_.size(); }

 private:
  std::string_view text_;
  bool strip_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

/// 1-based line and column of byte `offset` in `text`.
std::pair<int, int> position_of(std::string_view text, std::size_t offset);

/// A character as shown in an error message: 'x', or a byte as 0xNN.
std::string show_char(char c);

/// Whether c is a byte no text world contains (control characters other than tab/CR/LF,
/// NUL, bytes >= 0x80).
bool is_binary_byte(char c);

/// Parses a non-negative decimal integer of at most 9 digits after any leading zeros;
/// nothing on any other text.
bool parse_small_uint(std::string_view s, std::int64_t& out);

/// Checks W*H*L against max_grid_cells; throws InputError(name, line, col, ...) when above.
void check_grid_size(std::int64_t w, std::int64_t h, std::int64_t l, const std::string& name, int line, int col);

/// "1 row", "2 rows": a count with its noun for messages (the noun's plural adds an s).
std::string count_of(std::int64_t n, std::string_view noun);

/// Throws an InputError when the world has no free cell.
void require_free_cell(std::int64_t free_cells, const std::string& name, int line, int col);

}  // namespace tilt::io::detail
