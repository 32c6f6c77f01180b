#pragma once
// The `tiltlab` commands. Each command lives in its own cmd_<name>.cpp and registers a
// subcommand; its callback stores the work to run in `run` (main runs it and maps errors
// to exit codes, see docs/cli.md).
#include <CLI/CLI.hpp>
#include <functional>

namespace tilt::cli {

/// The selected command's work; returns the process exit status.
using Runner = std::function<int()>;

void add_info(CLI::App& app, Runner& run);
void add_simulate(CLI::App& app, Runner& run);
void add_convert(CLI::App& app, Runner& run);
/// `tiltlab render` / `tiltlab replay`: pictures and the replay page (cmd_render.cpp, cmd_replay.cpp).
void add_render(CLI::App& app, Runner& run);
void add_replay(CLI::App& app, Runner& run);
/// `tiltlab experiment paper`: the paper's experiments with tables and figures (cmd_experiment.cpp).
void add_experiment(CLI::App& app, Runner& run);
/// `tiltlab analyze`: collectability verdict, reason and witness (cmd_analyze.cpp).
void add_analyze(CLI::App& app, Runner& run);
/// `tiltlab smt`: bounded-horizon reachability by Z3 (cmd_smt.cpp).
void add_smt(CLI::App& app, Runner& run);
/// `tiltlab generate`: seeded world families (cmd_generate.cpp).
void add_generate(CLI::App& app, Runner& run);
/// `tiltlab check bounds|worst`: bound checkers and worst-case search (cmd_check.cpp).
void add_check(CLI::App& app, Runner& run);
/// `tiltlab collect`: collection planners (cmd_collect.cpp).
void add_collect(CLI::App& app, Runner& run);
/// `tiltlab reduce`: 3SAT -> full-tilt gadget worlds and their verification (cmd_reduce.cpp).
void add_reduce(CLI::App& app, Runner& run);
/// `tiltlab repair`: the fewest virtual walls that make a world collectable (cmd_repair.cpp).
void add_repair(CLI::App& app, Runner& run);
/// `tiltlab bench`, `bench merge|sbatch|report`: sweeps over many worlds (cmd_bench.cpp).
void add_bench(CLI::App& app, Runner& run);

}  // namespace tilt::cli
