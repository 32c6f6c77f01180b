// The sweep runner (bench.hpp): the cross product, one plan::collect call per run in a
// child process, rows appended as runs end, resuming, shards, MPI, merging, Slurm scripts.
#include "tilt/experiments/bench.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "tilt/core/input_error.hpp"
#include "tilt/core/model.hpp"
#include "tilt/core/progress.hpp"
#include "tilt/experiments/bench_mpi.hpp"
#include "tilt/experiments/bench_rows.hpp"
#include "tilt/experiments/child_pool.hpp"

#ifndef TILT_VERSION
#define TILT_VERSION "unknown"
#endif

namespace tilt::experiments {
namespace {

using nlohmann::json;

const std::string& host_name() {
  static const std::string name = [] {
    char buf[256] = {};
    return ::gethostname(buf, sizeof buf - 1) == 0 ? std::string(buf) : std::string("unknown");
  }();
  return name;
}

bool failed_status(const json& row) {
  const auto it = row.find("status");
  return it != row.end() && it->is_string() && (*it == "error" || *it == "crashed");
}

// The hard limits of a run's child: a backstop above the limits the search keeps itself.
ChildLimits child_limits(const Limits& l) {
  ChildLimits c;
  if (l.max_seconds > 0) c.kill_after_seconds = 2 * l.max_seconds + 30;
  if (l.max_memory_mb > 0) c.address_space_mb = 2 * l.max_memory_mb + 1024;
  return c;
}

// The outputs of a sweep on the process that writes them: what is done already, appends,
// the progress line, and the final rewrite in run order.
class Collector {
 public:
  Collector(const Sweep& sweep, const ExecOptions& o, const std::vector<std::size_t>& mine)
      : sweep_(sweep), options_(o) {
    std::vector<std::unordered_set<std::string>> present;
    for (const auto& path : o.outputs) {
      std::unordered_set<std::string> keys;
      for (const auto& row : read_rows(path))
        if (!(o.retry_failed && failed_status(row))) keys.insert(row_key(row));
      present.push_back(std::move(keys));
    }
    for (const auto run : mine) {
      const auto key = row_key(sweep.settings_row(run));
      bool everywhere = !present.empty();
      for (const auto& keys : present) everywhere = everywhere && keys.count(key) > 0;
      if (everywhere) ++summary_.skipped;
      else todo_.push_back(run);
    }
    summary_.runs = mine.size();
    for (std::size_t k = 0; k < o.outputs.size(); ++k) {
      writers_.push_back(std::make_unique<RowWriter>(o.outputs[k]));
      present_.push_back(std::move(present[k]));
    }
    if (o.outputs.empty()) std::cout << csv_header() << "\n" << std::flush;
    if (o.progress && !progress_quiet()) {
      progress_ = std::make_unique<Progress>("bench", Progress::Mode::Auto);
      if (!progress_->enabled()) progress_ = std::make_unique<Progress>("bench", Progress::Mode::Lines, stderr, 10.0);
      state_.total = todo_.size();
    }
  }

  const std::vector<std::size_t>& todo() const { return todo_; }

  void record(const json& row) {
    const auto key = row_key(row);
    for (std::size_t k = 0; k < writers_.size(); ++k)
      if (present_[k].insert(key).second) writers_[k]->write(row);
    if (options_.outputs.empty()) std::cout << csv_line(row) << "\n" << std::flush;
    ++summary_.done;
    if (failed_status(row)) ++summary_.failed;
    if (progress_) {
      state_.nodes = summary_.done;
      state_.failed = summary_.failed;
      progress_->update(state_);
      const auto now = std::chrono::steady_clock::now();
      const double interval = progress_->enabled() && ::isatty(2) ? 0.2 : 10.0;
      if (std::chrono::duration<double>(now - last_draw_).count() >= interval || summary_.done == todo_.size()) {
        progress_->draw();
        last_draw_ = now;
      }
    }
  }

  // Every run is done: rewrite each output with one row per run, in run order.
  BenchSummary finish() {
    if (progress_) progress_->finish();
    writers_.clear();
    std::unordered_map<std::string, std::size_t> order;
    for (std::size_t i = 0; i < sweep_.runs().size(); ++i) order.emplace(row_key(sweep_.settings_row(i)), i);
    for (const auto& path : options_.outputs) {
      std::vector<json> rows = read_rows(path), ours, others;
      std::unordered_map<std::string, std::size_t> last;
      for (std::size_t k = 0; k < rows.size(); ++k) last[row_key(rows[k])] = k;
      for (std::size_t k = 0; k < rows.size(); ++k) {
        const auto key = row_key(rows[k]);
        if (last[key] != k) continue;  // a failed row that was run again
        const auto it = order.find(key);
        if (it == order.end()) {
          others.push_back(std::move(rows[k]));
        } else {
          rows[k]["run"] = it->second;
          ours.push_back(std::move(rows[k]));
        }
      }
      std::stable_sort(ours.begin(), ours.end(), [](const json& a, const json& b) { return a["run"] < b["run"]; });
      ours.insert(ours.end(), std::make_move_iterator(others.begin()), std::make_move_iterator(others.end()));
      write_rows(path, ours);
    }
    return summary_;
  }

 private:
  const Sweep& sweep_;
  const ExecOptions& options_;
  std::vector<std::size_t> todo_;
  std::vector<std::unique_ptr<RowWriter>> writers_;
  std::vector<std::unordered_set<std::string>> present_;
  std::unique_ptr<Progress> progress_;
  ProgressState state_;
  std::chrono::steady_clock::time_point last_draw_{};
  BenchSummary summary_;
};

// A run's row from its child's outcome: the row it sent, or the settings with why it died.
json row_of(const Sweep& sweep, const ChildOutcome& o) {
  if (o.ok) {
    try {
      return json::parse(o.output);
    } catch (const json::exception&) {
    }
  }
  json row = sweep.settings_row(o.task);
  row["status"] = "crashed";
  row["seconds"] = o.seconds;
  row["note"] = o.ok ? "the run's result could not be read" : o.failure;
  return row;
}

}  // namespace

Sweep::Sweep(BenchSettings s, RunKind kind) : settings_(std::move(s)), kind_(std::move(kind)) {
  if (settings_.inputs.empty()) throw InputError("WORLD", 0, 0, "no worlds given (files, folders, globs or families)");
  if (settings_.algorithms.empty()) kind_.check("");
  for (const auto& a : settings_.algorithms) kind_.check(a);
  for (const auto& m : settings_.models)
    if (!parse_move_kind(m)) throw InputError("--models", 0, 0, "unknown model '" + m + "' (expected discrete or maximal)");
  for (const auto& p : settings_.particles)
    if (!parse_particle_size(p)) throw InputError("--particles", 0, 0, "unknown particle kind '" + p + "' (expected small or large)");
  if (settings_.models.empty() || settings_.particles.empty() || settings_.seeds.empty())
    throw InputError("--models", 0, 0, "empty list of models, particle kinds or seeds");
  worlds_ = expand_inputs(settings_.inputs);
  for (const auto& w : worlds_) hashes_.push_back(world_hash(w.world));
  for (std::size_t w = 0; w < worlds_.size(); ++w)
    for (const auto& a : settings_.algorithms)
      for (const auto& m : settings_.models)
        for (const auto& p : settings_.particles)
          for (const auto seed : settings_.seeds) runs_.push_back({w, a, m, p, seed});
}

json Sweep::settings_row(std::size_t i) const {
  const RunSpec& r = runs_.at(i);
  json row = json::object();
  for (const auto& c : bench_columns()) row[c.name] = nullptr;
  row["run"] = i;
  row["world"] = worlds_[r.world].name;
  row["world_hash"] = hashes_[r.world];
  row["cells"] = worlds_[r.world].world.free_count();
  row["algorithm"] = r.algorithm;
  row["model"] = r.model;
  row["particles"] = r.particles;
  row["seed"] = r.seed;
  row["max_seconds"] = settings_.limits.max_seconds;
  row["max_nodes"] = settings_.limits.max_nodes;
  row["max_memory_mb"] = settings_.limits.max_memory_mb;
  row["tiltlab_version"] = tiltlab_version();
  row["host"] = host_name();
  return row;
}

json Sweep::run(std::size_t i) const {
  const RunSpec& r = runs_.at(i);
  json row = settings_row(i);
  const json result = kind_.run(worlds_[r.world].world, r, settings_);
  // Only the result columns: the identity of the run is the sweep's, not the run's to change.
  static const std::set<std::string> identity = {"run", "cells", "tiltlab_version", "host"};
  for (const auto& c : bench_columns())
    if (!c.key && !identity.count(c.name) && result.contains(c.name)) row[c.name] = result[c.name];
  return row;
}

std::vector<std::size_t> shard_runs(std::size_t count, unsigned shard, unsigned shards) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < count; ++i)
    if (i % shards == shard - 1) out.push_back(i);
  return out;
}

BenchSummary run_bench(const Sweep& sweep, const ExecOptions& o) {
  if (o.shards == 0 || o.shard == 0 || o.shard > o.shards)
    throw InputError("--shard", 0, 0, "expected K/N with 1 <= K <= N");
  for (const auto& path : o.outputs) row_format(path);  // a bad extension fails before any run
  const auto mine = shard_runs(sweep.runs().size(), o.shard, o.shards);
  const auto work = [&sweep](std::size_t run) { return sweep.run(run).dump(); };
  const ChildLimits limits = child_limits(sweep.settings().limits);

  if (launched_by_mpi()) {
    if (!mpi_built())
      throw InputError("mpirun", 0, 0, "this tiltlab was built without MPI (install libopenmpi-dev and rebuild), "
                                       "so every rank would run the whole sweep");
    const auto mpi = detail::mpi_start();
    if (mpi->rank != 0) {
      // One run at a time per rank, still in a child so that a crash costs only that run.
      detail::mpi_serve([&](std::size_t run) {
        json row;
        run_in_children({run}, 1, limits, work, [&](const ChildOutcome& c) { row = row_of(sweep, c); });
        return row.dump();
      });
      detail::mpi_finish();
      return {};
    }
    BenchSummary summary;
    try {
      Collector collector(sweep, o, mine);
      detail::mpi_dispatch(collector.todo(), [&](const std::string& text) { collector.record(json::parse(text)); });
      summary = collector.finish();
    } catch (const std::exception& e) {
      // The other ranks wait for work: release them before reporting the error.
      try {
        detail::mpi_dispatch({}, [](const std::string&) {});
      } catch (...) {
      }
      detail::mpi_finish();
      throw;
    }
    detail::mpi_finish();
    return summary;
  }

  Collector collector(sweep, o, mine);
  run_in_children(collector.todo(), o.jobs, limits, work, [&](const ChildOutcome& c) { collector.record(row_of(sweep, c)); });
  return collector.finish();
}

std::size_t merge_rows(const std::vector<std::string>& inputs, const std::string& output) {
  if (inputs.empty()) throw InputError("SHARD", 0, 0, "no shard files given");
  row_format(output);
  std::vector<json> rows;
  std::unordered_map<std::string, std::size_t> at;
  for (const auto& path : inputs) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(path, 0, 0, "no such file");
    for (auto& row : read_rows(path)) {
      const auto key = row_key(row);
      const auto it = at.find(key);
      if (it == at.end()) {
        at.emplace(key, rows.size());
        rows.push_back(std::move(row));
      } else {
        rows[it->second] = std::move(row);
      }
    }
  }
  std::stable_sort(rows.begin(), rows.end(), [](const json& a, const json& b) {
    const auto ra = a.value("run", json(nullptr)), rb = b.value("run", json(nullptr));
    if (ra.is_number() && rb.is_number()) return ra.get<std::uint64_t>() < rb.get<std::uint64_t>();
    return ra.is_number() && !rb.is_number();
  });
  write_rows(output, rows);
  return rows.size();
}

namespace {

std::string shell_quote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=/.,:@%") == std::string::npos)
    return s;
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string shard_name(const std::string& output, const std::string& id) {
  const auto dot = output.rfind('.');
  const auto slash = output.rfind('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return output + ".shard" + id;
  return output.substr(0, dot) + ".shard" + id + output.substr(dot);
}

}  // namespace

std::string sbatch_script(const std::vector<std::string>& args, const SbatchOptions& o, std::size_t run_count,
                          double max_seconds) {
  if (o.shards == 0) throw InputError("--shards", 0, 0, "expected at least one shard");
  row_format(o.output);
  std::string time = o.time;
  if (time.empty()) {
    // Runs of a shard one after another on `cpus` cores at worst all use their whole time;
    // without a time limit, one day.
    double seconds = 86400;
    if (max_seconds > 0) {
      const double per_shard = std::ceil(static_cast<double>(run_count) / o.shards);
      seconds = std::ceil(per_shard / std::max(1u, o.cpus)) * (max_seconds + 5) * 1.5 + 300;
    }
    const long minutes = static_cast<long>(std::ceil(seconds / 60));
    char buf[32];
    std::snprintf(buf, sizeof buf, "%ld:%02ld:00", minutes / 60, minutes % 60);
    time = buf;
  }
  std::string cmd;
  for (const auto& a : args) cmd += " " + shell_quote(a);
  std::string s;
  s += "#!/bin/bash\n";
  s += "# A Slurm job array for a tiltlab sweep of " + std::to_string(run_count) + " runs in " + std::to_string(o.shards) +
       " shards (written by `tiltlab bench sbatch`).\n";
  s += "# Submit: sbatch THIS_FILE. Each task writes its own shard file and can be resubmitted:\n";
  s += "# a rerun skips the rows its file already holds. When all tasks are done, join them:\n";
  s += "#   " + shell_quote(o.program) + " bench merge " + shard_name(o.output, "*") + " --out " + shell_quote(o.output) + "\n";
  s += "#SBATCH --job-name=tiltlab-bench\n";
  s += "#SBATCH --array=1-" + std::to_string(o.shards) + "\n";
  s += "#SBATCH --ntasks=1\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(o.cpus) + "\n";
  s += "#SBATCH --time=" + time + "\n";
  s += "#SBATCH --output=tiltlab-bench-%A_%a.log\n";
  s += "set -euo pipefail\n";
  s += shell_quote(o.program) + " bench" + cmd + " --jobs " + std::to_string(o.cpus) + " --shard \"${SLURM_ARRAY_TASK_ID}/" +
       std::to_string(o.shards) + "\" --out \"" + shard_name(o.output, "${SLURM_ARRAY_TASK_ID}") + "\"\n";
  return s;
}

bool launched_by_mpi() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"}) {
    const char* v = std::getenv(var);
    if (v && std::atoi(v) > 1) return true;
  }
  return false;
}

bool mpi_built() {
#ifdef TILT_HAVE_MPI
  return true;
#else
  return false;
#endif
}

std::string tiltlab_version() { return TILT_VERSION; }

}  // namespace tilt::experiments
