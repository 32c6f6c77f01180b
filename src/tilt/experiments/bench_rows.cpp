// CSV and JSON Lines rows of a sweep (bench_rows.hpp).
#include "tilt/experiments/bench_rows.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tilt/core/input_error.hpp"

namespace tilt::experiments {
namespace {

using nlohmann::json;

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string csv_cell(const json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) {
    const auto& s = v.get_ref<const std::string&>();
    if (!s.empty() && s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string out = "\"";
    for (const char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
  }
  return v.dump();
}

// Splits one CSV record (RFC 4180 quoting, no embedded newlines: our writer never makes
// them since text values are single-line). `quoted[k]` says whether field k was quoted.
bool split_csv(const std::string& line, std::vector<std::string>& fields, std::vector<bool>& quoted) {
  fields.clear();
  quoted.clear();
  std::size_t i = 0;
  while (true) {
    std::string f;
    bool q = false;
    if (i < line.size() && line[i] == '"') {
      q = true;
      ++i;
      while (true) {
        if (i >= line.size()) return false;
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            f += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        f += line[i++];
      }
      if (i < line.size() && line[i] != ',') return false;
    } else {
      const auto comma = line.find(',', i);
      f = line.substr(i, comma == std::string::npos ? std::string::npos : comma - i);
      if (f.find('"') != std::string::npos) return false;
      i = comma == std::string::npos ? line.size() : comma;
    }
    fields.push_back(std::move(f));
    quoted.push_back(q);
    if (i >= line.size()) return true;
    ++i;  // the comma
  }
}

json parse_cell(const std::string& text, bool quoted, ColumnType type) {
  if (type == ColumnType::Text) return text.empty() && !quoted ? json(nullptr) : json(text);
  if (text.empty()) return nullptr;
  if (type == ColumnType::Boolean) {
    if (text == "true") return true;
    if (text == "false") return false;
    throw std::invalid_argument("expected true or false");
  }
  const json v = json::parse(text);
  if (!v.is_number() || (type == ColumnType::Integer && !v.is_number_integer())) throw std::invalid_argument("expected a number");
  return v;
}

// The complete lines of a file: a last line without a newline was cut off mid-write.
std::vector<std::string> complete_lines(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> lines;
  if (!in) return lines;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string all = ss.str();
  std::size_t pos = 0;
  while (true) {
    const auto nl = all.find('\n', pos);
    if (nl == std::string::npos) break;
    std::string line = all.substr(pos, nl - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    pos = nl + 1;
  }
  return lines;
}

}  // namespace

const std::vector<Column>& bench_columns() {
  using T = ColumnType;
  static const std::vector<Column> columns = {
      {"run", T::Integer, false},           {"world", T::Text, true},          {"world_hash", T::Text, true},
      {"cells", T::Integer, false},         {"algorithm", T::Text, true},      {"model", T::Text, true},
      {"particles", T::Text, true},         {"seed", T::Integer, true},        {"max_seconds", T::Number, true},
      {"max_nodes", T::Integer, true},      {"max_memory_mb", T::Integer, true}, {"status", T::Text, false},
      {"stop_reason", T::Text, false},      {"length", T::Integer, false},     {"optimal", T::Boolean, false},
      {"lower_bound", T::Integer, false},   {"nodes_expanded", T::Integer, false}, {"seconds", T::Number, false},
      {"peak_memory_mb", T::Integer, false}, {"verified", T::Boolean, false},  {"plan", T::Text, false},
      {"note", T::Text, false},             {"tiltlab_version", T::Text, false}, {"host", T::Text, false},
  };
  return columns;
}

std::string row_key(const json& row) {
  std::string key;
  for (const auto& c : bench_columns()) {
    if (!c.key) continue;
    const auto it = row.find(c.name);
    const json v = it == row.end() ? json(nullptr) : *it;
    if (v.is_number()) {  // 10 and 10.0 are the same limit
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", v.get<double>());
      key += buf;
    } else {
      key += v.dump();
    }
    key += '\x1f';
  }
  return key;
}

RowFormat row_format(const std::string& path) {
  if (ends_with(path, ".csv")) return RowFormat::Csv;
  if (ends_with(path, ".jsonl") || ends_with(path, ".ndjson") || ends_with(path, ".json")) return RowFormat::JsonLines;
  throw InputError(path, 0, 0, "unknown output format (expected .csv or .jsonl)");
}

std::string csv_header() {
  std::string h;
  for (const auto& c : bench_columns()) {
    if (!h.empty()) h += ',';
    h += c.name;
  }
  return h;
}

std::string csv_line(const json& row) {
  std::string line;
  bool first = true;
  for (const auto& c : bench_columns()) {
    if (!first) line += ',';
    first = false;
    const auto it = row.find(c.name);
    if (it != row.end()) line += csv_cell(*it);
  }
  return line;
}

std::string json_line(const json& row) {
  nlohmann::ordered_json out;
  for (const auto& c : bench_columns()) {
    const auto it = row.find(c.name);
    out[c.name] = it == row.end() ? json(nullptr) : *it;
  }
  return out.dump();
}

std::vector<json> read_rows(const std::string& path) {
  const RowFormat format = row_format(path);
  const auto lines = complete_lines(path);
  std::vector<json> rows;
  if (format == RowFormat::JsonLines) {
    for (std::size_t k = 0; k < lines.size(); ++k) {
      if (lines[k].empty()) continue;
      try {
        json row = json::parse(lines[k]);
        if (!row.is_object()) throw std::invalid_argument("not an object");
        rows.push_back(std::move(row));
      } catch (const std::exception&) {
        throw InputError(path, static_cast<int>(k + 1), 1, "not a JSON object (a bench row)");
      }
    }
    return rows;
  }
  if (lines.empty()) return rows;
  std::vector<std::string> header, fields;
  std::vector<bool> quoted;
  if (!split_csv(lines[0], header, quoted)) throw InputError(path, 1, 1, "malformed CSV header");
  std::vector<const Column*> columns;
  for (const auto& name : header) {
    const Column* col = nullptr;
    for (const auto& c : bench_columns())
      if (name == c.name) col = &c;
    if (!col) throw InputError(path, 1, 1, "unknown column '" + name + "' (not a tiltlab bench file?)");
    columns.push_back(col);
  }
  for (std::size_t k = 1; k < lines.size(); ++k) {
    if (lines[k].empty()) continue;
    const int line_no = static_cast<int>(k + 1);
    if (!split_csv(lines[k], fields, quoted)) throw InputError(path, line_no, 1, "malformed CSV line");
    if (fields.size() != columns.size())
      throw InputError(path, line_no, 1, "expected " + std::to_string(columns.size()) + " fields, found " + std::to_string(fields.size()));
    json row = json::object();
    for (std::size_t f = 0; f < fields.size(); ++f) {
      try {
        row[columns[f]->name] = parse_cell(fields[f], quoted[f], columns[f]->type);
      } catch (const std::exception& e) {
        throw InputError(path, line_no, 1, std::string("column ") + columns[f]->name + ": " + e.what() + ", got '" + fields[f] + "'");
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string drop_cut_line(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto size = fs::exists(path, ec) ? fs::file_size(path, ec) : 0;
  if (size == 0) return {};
  std::ifstream in(path, std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto keep = all.rfind('\n') == std::string::npos ? 0 : all.rfind('\n') + 1;
  if (keep < all.size()) {
    fs::resize_file(path, keep, ec);
    all.resize(keep);
  }
  return all;
}

RowWriter::RowWriter(std::string path) : path_(std::move(path)), format_(row_format(path_)) {
  // Drop a last line cut off by a killed run, so the next row starts on a line of its own.
  const std::string all = drop_cut_line(path_);
  const auto size = all.size();
  if (format_ == RowFormat::Csv && size > 0 && all.substr(0, all.find('\n')) != csv_header() &&
      all.substr(0, all.find('\n')) != csv_header() + "\r")
    throw InputError(path_, 1, 1, "this file has other columns than this tiltlab's bench rows; choose a new --out");
  file_ = std::fopen(path_.c_str(), "ab");
  if (!file_) throw InputError(path_, 0, 0, "cannot write this file");
  if (size == 0 && format_ == RowFormat::Csv) {
    std::fprintf(file_, "%s\n", csv_header().c_str());
    std::fflush(file_);
  }
}

RowWriter::~RowWriter() {
  if (file_) std::fclose(file_);
}

void RowWriter::write(const json& row) {
  const std::string line = (format_ == RowFormat::Csv ? csv_line(row) : json_line(row)) + "\n";
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
    throw InputError(path_, 0, 0, "cannot write this file (disk full?)");
}

void write_rows(const std::string& path, const std::vector<json>& rows) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(tmp, 0, 0, "cannot write this file");
    if (row_format(path) == RowFormat::Csv) out << csv_header() << "\n";
    for (const auto& row : rows) out << (row_format(path) == RowFormat::Csv ? csv_line(row) : json_line(row)) << "\n";
    if (!out.flush()) throw InputError(tmp, 0, 0, "cannot write this file (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw InputError(path, 0, 0, "cannot replace this file: " + ec.message());
}

}  // namespace tilt::experiments
