#pragma once
// The rows of a sweep: one per run, a fixed list of columns (docs/bench.md documents each)
// written as CSV or JSON Lines, read back for resuming, merging and reports. A row is a JSON
// object whose keys are the columns; a value is null when it does not apply (no plan: no
// length). CSV keeps the difference between null (an empty cell) and an empty text (`""`).
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tilt::experiments {

/// What a column holds.
enum class ColumnType { Text, Integer, Number, Boolean };

/// One column of the row schema.
struct Column {
  const char* name;
  ColumnType type;
  bool key;  ///< part of the run's identity (resuming, merging)
};

/// The columns, in file order.
const std::vector<Column>& bench_columns();

/// The identity of a run (world, its hash and the run settings), from a row's key columns.
std::string row_key(const nlohmann::json& row);

/// Output formats.
enum class RowFormat { Csv, JsonLines };
/// By extension: .csv, .jsonl/.ndjson/.json; throws InputError otherwise.
RowFormat row_format(const std::string& path);

/// The CSV header line (without newline).
std::string csv_header();
/// One row as a CSV line (without newline), columns in order; missing keys are null.
std::string csv_line(const nlohmann::json& row);
/// One row as a JSON Lines line (without newline), columns in order.
std::string json_line(const nlohmann::json& row);

/// Reads every row of a CSV or JSON Lines file (format by extension). A missing file gives
/// no rows; a malformed one throws InputError with its line. A last line without newline
/// (cut off by a crash) is ignored.
std::vector<nlohmann::json> read_rows(const std::string& path);

/// Cuts off a last line without newline (a line cut off by a killed run) so that the next
/// line appended starts on a line of its own; returns the file's text that is kept.
std::string drop_cut_line(const std::string& path);

/// Appends rows to a file, each flushed to the operating system at once, so a killed sweep
/// keeps every finished row. Writes the CSV header when the file is new or empty.
class RowWriter {
 public:
  /// Opens `path` for appending; throws InputError when it cannot.
  explicit RowWriter(std::string path);
  ~RowWriter();
  RowWriter(const RowWriter&) = delete;
  RowWriter& operator=(const RowWriter&) = delete;
  /// Appends one row and flushes it.
  void write(const nlohmann::json& row);
  /// The file's path.
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  RowFormat format_;
  std::FILE* file_ = nullptr;
};

/// Writes `rows` to `path` in full (to a temporary file, then renamed over it).
void write_rows(const std::string& path, const std::vector<nlohmann::json>& rows);

}  // namespace tilt::experiments
