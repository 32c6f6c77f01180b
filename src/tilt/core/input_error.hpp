#pragma once
// Bad external input (files, plan strings, option values). Only the CLI catches it:
// it prints `FILE:LINE:COL: message` and exits 1 (see docs/cli.md).
#include <stdexcept>
#include <string>

namespace tilt {

/// Error in external input, located at file:line:col (line/col 1-based; 0 = unknown).
class InputError : public std::runtime_error {
 public:
  /// An error at a position in a named input.
  InputError(std::string file, int line, int col, const std::string& message)
      : std::runtime_error(message), file_(std::move(file)), line_(line), col_(col) {}
  /// An error without a position (e.g. an option value).
  explicit InputError(const std::string& message) : InputError("", 0, 0, message) {}

  /// The input's name (a path, or "<moves>" for a plan string); may be empty.
  const std::string& file() const { return file_; }
  /// 1-based line, 0 when not applicable.
  int line() const { return line_; }
  /// 1-based column, 0 when not applicable.
  int col() const { return col_; }
  /// `FILE:LINE:COL: message` (the parts that are known).
  std::string located() const {
    std::string out;
    if (!file_.empty()) out += file_ + ":";
    if (line_ > 0) out += std::to_string(line_) + ":" + std::to_string(col_ > 0 ? col_ : 1) + ":";
    if (!out.empty()) out += " ";
    return out + what();
  }

 private:
  std::string file_;
  int line_;
  int col_;
};

}  // namespace tilt
