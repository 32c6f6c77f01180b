// tiltlab: a thin program over the library. Exit status (docs/cli.md): 0 done; 1 bad input
// or arguments; 2 internal error; decision commands 10 yes / 20 no / 30 unknown.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "tilt/core/input_error.hpp"
#include "tilt/core/limits.hpp"
#include "tilt/io/file_io.hpp"

int main(int argc, char** argv) {
  CLI::App app{"tiltlab: steer swarms of particles that share one global command through grid worlds", "tiltlab"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "tiltlab 0.1.0");
  tilt::cli::Runner run;
  tilt::cli::add_info(app, run);
  tilt::cli::add_simulate(app, run);
  tilt::cli::add_convert(app, run);
  tilt::cli::add_render(app, run);
  tilt::cli::add_replay(app, run);
  tilt::cli::add_experiment(app, run);
  tilt::cli::add_analyze(app, run);
  tilt::cli::add_smt(app, run);
  tilt::cli::add_generate(app, run);
  tilt::cli::add_check(app, run);
  tilt::cli::add_collect(app, run);
  tilt::cli::add_reduce(app, run);
  tilt::cli::add_repair(app, run);
  tilt::cli::add_bench(app, run);
  tilt::cli::apply_number_rule(app);  // every numeric option, the same rule (issue 24)
  // An unknown first word is a misspelt command: say so instead of CLI11's generic line.
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    for (const auto* sub : app.get_subcommands({})) known = known || sub->get_name() == argv[1];
    if (!known) {
      std::cerr << "tiltlab: unknown command '" << argv[1] << "' (see tiltlab --help)\n";
      return tilt::cli::exit_bad_input;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "tiltlab: " << e.what() << " (see tiltlab --help)\n";
    return tilt::cli::exit_bad_input;
  } catch (const tilt::InputError& e) {  // option values checked in callbacks
    std::cerr << e.located() << "\n";
    return tilt::cli::exit_bad_input;
  }
  tilt::cli::install_interrupt_handler();  // Ctrl-C stops the search; the best answer is printed
  try {
    const int rc = run ? run() : tilt::cli::exit_bad_input;
    tilt::io::finish_stdout();  // output lost to a full or closed stdout is an error, not exit 0
    return rc;
  } catch (const tilt::InputError& e) {
    std::cerr << e.located() << "\n";
    return tilt::cli::exit_bad_input;
  } catch (const tilt::LimitReached& e) {  // a limit reached where no partial answer exists (reading the world)
    std::cerr << "tiltlab: limit reached (" << tilt::to_string(e.reason) << "): " << e.what() << "\n";
    return tilt::cli::exit_unknown;
  } catch (const std::bad_alloc&) {
    std::cerr << "tiltlab: out of memory (lower the limits, e.g. --max-memory-mb)\n";
    return tilt::cli::exit_internal;
  } catch (const std::exception& e) {
    std::cerr << "tiltlab: internal error: " << e.what() << "\n";
    return tilt::cli::exit_internal;
  }
}
