// The units of check bounds, check worst and experiment paper over children, MPI ranks and
// shards (unit_sweep.hpp).
#include "tilt/experiments/unit_sweep.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>

#include "tilt/core/input_error.hpp"
#include "tilt/core/progress.hpp"
#include "tilt/experiments/bench.hpp"
#include "tilt/experiments/bench_mpi.hpp"
#include "tilt/experiments/bench_rows.hpp"
#include "tilt/experiments/child_pool.hpp"

namespace tilt::experiments {
namespace {

using nlohmann::json;
using Work = std::function<std::string(std::size_t)>;

std::string unit_name(const std::string& what, std::size_t i, std::size_t n) {
  return what + ": unit " + std::to_string(i + 1) + " of " + std::to_string(n);
}

// The lines of a units file that belong to this sweep, by unit (a later line wins).
std::size_t read_units(const std::string& path, const json& settings, std::size_t n, std::vector<std::optional<json>>& out) {
  if (row_format(path) != RowFormat::JsonLines) throw InputError(path, 0, 0, "a units file is JSON Lines: name it .jsonl");
  std::size_t mine = 0;
  for (auto& row : read_rows(path)) {
    const auto unit = row.find("unit"), units = row.find("units"), sweep = row.find("sweep");
    if (unit == row.end() || units == row.end() || sweep == row.end() || !row.contains("result") ||
        !unit->is_number_unsigned() || !units->is_number_unsigned())
      throw InputError(path, 0, 0, "a line that is not a unit of a tiltlab sweep (sweep, unit, units, result)");
    if (*sweep != settings || units->get<std::size_t>() != n || unit->get<std::size_t>() >= n) continue;
    out[unit->get<std::size_t>()] = std::move(row["result"]);
    ++mine;
  }
  return mine;
}

// Appends unit lines to a units file, each flushed at once (a killed shard keeps them).
class UnitWriter {
 public:
  UnitWriter(std::string path, json settings, std::size_t n) : path_(std::move(path)), settings_(std::move(settings)), n_(n) {
    drop_cut_line(path_);
    file_ = std::fopen(path_.c_str(), "ab");
    if (!file_) throw InputError(path_, 0, 0, "cannot write this file");
  }
  ~UnitWriter() { std::fclose(file_); }
  UnitWriter(const UnitWriter&) = delete;
  UnitWriter& operator=(const UnitWriter&) = delete;
  void write(std::size_t unit, const std::string& text) {
    // The key first, the result last (a person reads the lines with head and cut).
    const std::string s = "{\"sweep\":" + settings_.dump() + ",\"unit\":" + std::to_string(unit) + ",\"units\":" +
                          std::to_string(n_) + ",\"result\":" + json::parse(text).dump() + "}\n";
    if (std::fwrite(s.data(), 1, s.size(), file_) != s.size() || std::fflush(file_) != 0)
      throw InputError(path_, 0, 0, "cannot write this file (disk full?)");
  }

 private:
  std::string path_;
  json settings_;
  std::size_t n_;
  std::FILE* file_ = nullptr;
};

std::vector<std::string> merged(const std::vector<std::string>& files, const json& settings, std::size_t n) {
  std::vector<std::optional<json>> units(n);
  std::size_t found = 0;
  for (const auto& path : files) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(path, 0, 0, "no such file");
    found += read_units(path, settings, n, units);
  }
  if (found == 0)
    throw InputError("--merge", 0, 0, "no unit of this sweep in these files (were they written with other options?)");
  std::string missing;
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!units[i]) {
      if (++count <= 10) missing += (missing.empty() ? "" : ", ") + std::to_string(i + 1);
    }
  if (count > 0)
    throw InputError("--merge", 0, 0, std::to_string(count) + " of the " + std::to_string(n) + " units (" + missing +
                                          (count > 10 ? ", ..." : "") + ") are in none of the files: run their shards first");
  std::vector<std::string> out;
  out.reserve(n);
  for (auto& u : units) out.push_back(u->dump());
  return out;
}

// An MPI rank other than 0: runs the units rank 0 hands out, each in a child, and sends back
// "<unit> ok\n<output>" or "<unit> <failure>" so that rank 0 learns which unit each text answers.
[[noreturn]] void serve(const Work& work) {
  detail::mpi_serve([&](std::size_t task) {
    std::string text;
    run_in_children({task}, 1, {}, work, [&](const ChildOutcome& c) {
      text = std::to_string(task) + (c.ok ? " ok\n" + c.output : " " + c.failure);
    });
    return text;
  });
  detail::mpi_finish();
  throw RankServed{};
}

}  // namespace

UnitMap unit_map(const UnitOptions& o, const std::string& what, const json& settings) {
  const bool sharded = o.shards > 0;
  if (sharded && (o.shard == 0 || o.shard > o.shards)) throw InputError("--shard", 0, 0, "expected K/N with 1 <= K <= N");
  if (sharded && o.units_out.empty())
    throw InputError("--shard", 0, 0, "a shard writes its units to a file: give --units-out FILE.jsonl");
  if (!o.merge.empty() && (sharded || !o.units_out.empty()))
    throw InputError("--merge", 0, 0, "--merge joins the units files of shards: give it without --shard and --units-out");
  if (!o.units_out.empty() && row_format(o.units_out) != RowFormat::JsonLines)
    throw InputError(o.units_out, 0, 0, "a units file is JSON Lines: name it .jsonl");
  const bool mpi = launched_by_mpi();
  if (mpi && !o.merge.empty()) throw InputError("--merge", 0, 0, "a merge runs nothing: start it without mpirun");
  if (mpi && !mpi_built())
    throw InputError("mpirun", 0, 0, "this tiltlab was built without MPI (install libopenmpi-dev and rebuild), "
                                     "so every rank would run the whole sweep");
  if (!o.merge.empty())
    return [o, settings](std::size_t n, const Work&) { return merged(o.merge, settings, n); };
  if (o.units_out.empty() && !mpi && o.jobs <= 1) return {};
  return [o, what, settings, mpi](std::size_t n, const Work& work) {
    if (mpi && detail::mpi_start()->rank != 0) serve(work);
    std::vector<std::string> out(n);
    std::vector<bool> got(n, false);
    std::string failed;
    std::optional<UnitWriter> writer;
    std::vector<std::size_t> todo;
    std::size_t skipped = 0;
    bool dispatched = false;
    // Units done/total when they run elsewhere (children, ranks): in this process the units'
    // own progress line shows.
    std::unique_ptr<Progress> progress;
    ProgressState state;
    auto last_draw = std::chrono::steady_clock::now();  // the first update draws itself
    const auto ended = [&](bool ok) {
      if (!progress) return;
      ++state.nodes;
      if (!ok) ++state.failed;
      progress->update(state);
      const auto now = std::chrono::steady_clock::now();
      const double interval = progress->enabled() && ::isatty(2) ? 0.2 : 10.0;
      if (std::chrono::duration<double>(now - last_draw).count() >= interval || state.nodes == state.total) {
        progress->draw();
        last_draw = now;
      }
    };
    const auto record = [&](std::size_t i, const std::string& text) {
      try {
        if (writer) writer->write(i, text);
        out.at(i) = text;
        got.at(i) = true;
      } catch (const std::exception& e) {
        if (failed.empty()) failed = unit_name(what, i, n) + ": " + e.what();
      }
      ended(true);
    };
    const auto fail = [&](std::size_t i, const std::string& why) {
      if (failed.empty()) failed = unit_name(what, i, n) + ": " + why;
      ended(false);
    };
    try {
      if (o.units_out.empty()) {
        for (std::size_t i = 0; i < n; ++i) todo.push_back(i);
      } else {
        std::vector<std::optional<json>> present(n);
        read_units(o.units_out, settings, n, present);
        for (std::size_t i = 0; i < n; ++i) {
          if (o.shards > 0 && i % o.shards != o.shard - 1) continue;
          if (present[i]) ++skipped;
          else todo.push_back(i);
        }
        writer.emplace(o.units_out, settings, n);
      }
      if (o.progress && (mpi || o.jobs > 1) && !progress_quiet()) {
        progress = std::make_unique<Progress>(what, Progress::Mode::Auto);
        if (!progress->enabled()) progress = std::make_unique<Progress>(what, Progress::Mode::Lines, stderr, 10.0);
        state.total = todo.size();
      }
      if (mpi) {
        dispatched = true;
        detail::mpi_dispatch(todo, [&](const std::string& text) {
          const auto space = text.find(' ');
          const std::size_t task = std::stoul(text.substr(0, space));
          if (text.compare(space + 1, 3, "ok\n") == 0) record(task, text.substr(space + 4));
          else fail(task, text.substr(space + 1));
        });
      } else if (o.jobs > 1) {
        run_in_children(todo, o.jobs, {}, work, [&](const ChildOutcome& c) {
          if (c.ok) record(c.task, c.output);
          else fail(c.task, c.failure);
        });
      } else {
        for (const auto i : todo) record(i, work(i));
      }
    } catch (...) {
      if (mpi) {
        if (!dispatched) {  // the other ranks wait for work: release them before reporting the error
          try {
            detail::mpi_dispatch({}, [](const std::string&) {});
          } catch (...) {
          }
        }
        detail::mpi_finish();
      }
      throw;
    }
    if (mpi) detail::mpi_finish();
    if (progress) progress->finish();
    if (!failed.empty()) throw std::runtime_error(failed);
    for (const auto i : todo)
      if (!got[i]) throw std::runtime_error(unit_name(what, i, n) + ": no answer from its rank");
    if (writer) {
      ShardWritten s;
      s.units = skipped + todo.size();
      s.skipped = skipped;
      s.done = todo.size();
      s.message = what + ": " + (o.shards > 0 ? "shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards) + ": " : "") +
                  std::to_string(s.units) + " units, " + std::to_string(s.skipped) + " already in " + o.units_out + ", " +
                  std::to_string(s.done) + " run now";
      throw s;
    }
    return out;
  };
}

}  // namespace tilt::experiments
