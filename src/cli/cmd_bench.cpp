// `tiltlab bench`: sweeps over many worlds (src/tilt/experiments/bench.hpp, docs/bench.md).
//   tiltlab bench WORLD|FOLDER|GLOB|FAMILY|@LIST... --algorithms A,B [--models M,..]
//                 [--particles small,large] [--seeds 1..3] [limits] [--jobs N] [--shard K/N]
//                 [--out FILE.csv|FILE.jsonl]...
//   tiltlab bench merge SHARD... --out FILE
//   tiltlab bench sbatch WORLD... [sweep options] --shards N [--jobs C] --out FILE > sweep.sbatch
//   tiltlab bench report FILE [--plots DIR]
// Parse options, make the sweep, one library call, print a summary line on stderr.
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/progress.hpp"
#include "tilt/experiments/bench.hpp"
#include "tilt/experiments/bench_report.hpp"
#include "tilt/experiments/bench_rows.hpp"

namespace tilt::cli {
namespace {

struct SweepOptions {
  std::vector<std::string> inputs;
  std::vector<std::string> algorithms;
  std::vector<std::string> models{"discrete"};
  std::vector<std::string> particles{"small"};
  std::string seeds = "1";
  unsigned threads = 1;
  Limits limits;
  unsigned jobs = 1;
  std::vector<std::string> outputs;

  experiments::BenchSettings settings() const {
    experiments::BenchSettings s;
    s.inputs = inputs;
    s.algorithms = algorithms;
    s.models = models;
    s.particles = particles;
    s.seeds = experiments::parse_number_list(seeds, "--seeds");
    s.limits = limits;
    s.threads = threads;
    return s;
  }
  // The sweep's arguments again, for the job script.
  std::vector<std::string> args() const {
    auto join = [](const std::vector<std::string>& v) {
      std::string s;
      for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
      return s;
    };
    std::vector<std::string> a = inputs;
    a.insert(a.end(), {"--algorithms", join(algorithms), "--models", join(models), "--particles", join(particles),
                       "--seeds", seeds, "--threads", std::to_string(threads)});
    auto number = [](double v) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%g", v);
      return std::string(buf);
    };
    if (limits.max_seconds > 0) a.insert(a.end(), {"--max-seconds", number(limits.max_seconds)});
    if (limits.max_nodes > 0) a.insert(a.end(), {"--max-nodes", std::to_string(limits.max_nodes)});
    if (limits.max_memory_mb > 0) a.insert(a.end(), {"--max-memory-mb", std::to_string(limits.max_memory_mb)});
    return a;
  }
};

struct BenchCliOptions {
  SweepOptions sweep;
  std::string shard = "1/1";
  bool retry_failed = false;
  bool quiet = false;
  // merge
  std::vector<std::string> shard_files;
  std::string merge_out;
  // sbatch
  experiments::SbatchOptions sbatch;
  // report
  std::string report_file;
  std::string plots_prefix;
  bool no_plots = false;
};

void add_sweep_options(CLI::App* cmd, SweepOptions& o) {
  cmd->add_option("WORLD", o.inputs, "World files, folders, globs, families (polyomino:100..300:seeds=1..5) or @LIST files");
  cmd->add_option("--algorithms", o.algorithms, "Comma-separated: auto, bfs, exact, collect_ab, greedy, beam, sticky; NAME:STRATEGY "
                                                "picks a strategy (collect_ab:random, greedy:eppstein)")
      ->delimiter(',');
  cmd->add_option("--models", o.models, "Comma-separated move kinds: discrete, maximal")->delimiter(',')->capture_default_str();
  cmd->add_option("--particles", o.particles, "Comma-separated particle kinds: small, large")->delimiter(',')->capture_default_str();
  cmd->add_option("--seeds", o.seeds, "Run seeds (collect_ab's random pairs): 1..3, 1,5,9, 10..100/10")->capture_default_str();
  cmd->add_option("--threads", o.threads, "Exact search threads per run (runs in parallel come from --jobs)")
      ->check(integer_in(1, 64))
      ->capture_default_str();
  add_limit_options(cmd, o.limits);
}

int run_sweep(const BenchCliOptions& o) {
  if (o.quiet) set_progress_quiet(true);
  const experiments::Sweep sweep(o.sweep.settings());
  experiments::ExecOptions e;
  e.jobs = o.sweep.jobs;
  std::tie(e.shard, e.shards) = parse_shard(o.shard);
  e.outputs = o.sweep.outputs;
  e.retry_failed = o.retry_failed;
  const auto s = experiments::run_bench(sweep, e);
  if (s.runs == 0 && s.done == 0 && s.skipped == 0) return exit_ok;  // an MPI rank other than 0
  std::string where;
  for (const auto& p : e.outputs) where += (where.empty() ? " in " : ", ") + p;
  std::cerr << "bench: " << s.runs << " runs" << (e.shards > 1 ? " (shard " + o.shard + ")" : "") << ", " << s.skipped
            << " already" << where << ", " << s.done << " run now, " << s.failed << " failed\n";
  return exit_ok;
}

int run_report(const BenchCliOptions& o) {
  std::error_code ec;
  if (!std::filesystem::exists(o.report_file, ec)) throw InputError(o.report_file, 0, 0, "no such file");
  const auto rows = experiments::read_rows(o.report_file);
  if (rows.empty()) throw InputError(o.report_file, 0, 0, "no rows in this file");
  std::cout << experiments::format_summary(experiments::summarize(rows));
  if (o.no_plots) return exit_ok;
  std::string prefix = o.plots_prefix;
  if (prefix.empty()) {
    const auto dot = o.report_file.rfind('.');
    prefix = o.report_file.substr(0, dot == std::string::npos || dot < o.report_file.find_last_of('/') + 1 ? o.report_file.size() : dot);
  }
  experiments::draw_report_plots(rows, prefix);
  for (const auto& p : experiments::report_plot_paths(prefix)) std::cerr << "bench report: wrote " << p << "\n";
  return exit_ok;
}

}  // namespace

void add_bench(CLI::App& app, Runner& run) {
  auto o = std::make_shared<BenchCliOptions>();
  auto* cmd = app.add_subcommand("bench", "Run sweeps: worlds x algorithms x models x seeds, one row per run (docs/bench.md)");
  add_sweep_options(cmd, o->sweep);
  cmd->add_option("--jobs", o->sweep.jobs, "Runs at once, each in its own process")->check(integer_in(1, 1024))->capture_default_str();
  cmd->add_option("--shard", o->shard, "Run only the K-th of N shares of the runs (job arrays)")->capture_default_str();
  cmd->add_option("--out", o->sweep.outputs, "Output file (.csv or .jsonl; repeat for both); rows already there are skipped. "
                                             "Default: CSV on stdout");
  cmd->add_flag("--retry-failed", o->retry_failed, "Run again the rows whose status is error or crashed");
  cmd->add_flag("--quiet", o->quiet, "No progress line on stderr");
  cmd->callback([o, &run, cmd] {
    if (cmd->get_subcommands().empty()) run = [o] { return run_sweep(*o); };
  });

  auto* merge = cmd->add_subcommand("merge", "Join shard files into one (every run once, in run order)");
  merge->add_option("SHARD", o->shard_files, "Shard files (.csv or .jsonl)")->required();
  merge->add_option("--out", o->merge_out, "The joined file (.csv or .jsonl)")->required();
  merge->callback([o, &run] {
    run = [o] {
      const auto n = experiments::merge_rows(o->shard_files, o->merge_out);
      std::cerr << "bench merge: " << n << " rows in " << o->merge_out << "\n";
      return exit_ok;
    };
  });

  auto sb = std::make_shared<SweepOptions>();
  auto* sbatch = cmd->add_subcommand("sbatch", "Print a Slurm job-array script that runs the sweep in shards");
  add_sweep_options(sbatch, *sb);
  sbatch->add_option("--shards", o->sbatch.shards, "Array tasks (shards)")->check(integer_in(1, 100000))->required();
  sbatch->add_option("--jobs", o->sbatch.cpus, "Cores per task (each task's --jobs)")->check(integer_in(1, 1024))->capture_default_str();
  sbatch->add_option("--out", o->sbatch.output, "The merged output; shard K writes NAME.shardK.EXT beside it")->capture_default_str();
  sbatch->add_option("--time", o->sbatch.time, "Slurm --time per task (default: from --max-seconds, else one day)");
  sbatch->add_option("--program", o->sbatch.program, "How the cluster's nodes call tiltlab")->capture_default_str();
  sbatch->callback([o, sb, &run] {
    run = [o, sb] {
      const experiments::Sweep sweep(sb->settings());  // checks the inputs and counts the runs
      std::cout << experiments::sbatch_script(sb->args(), o->sbatch, sweep.runs().size(), sb->limits.max_seconds);
      return exit_ok;
    };
  });

  auto* report = cmd->add_subcommand("report", "Per-algorithm table and three plots (performance profile, length ratio, time)");
  report->add_option("FILE", o->report_file, "A bench output (.csv or .jsonl)")->required();
  report->add_option("--plots", o->plots_prefix, "Write PREFIX.profile.png, PREFIX.ratio.png, PREFIX.time.png "
                                                 "(default: FILE without its extension)");
  report->add_flag("--no-plots", o->no_plots, "Only the table");
  report->callback([o, &run] { run = [o] { return run_report(*o); }; });
}

}  // namespace tilt::cli
