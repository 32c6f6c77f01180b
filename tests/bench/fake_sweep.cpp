// The fake sweep (fake_runs.hpp) as a program, so that the tests can run the runner under
// mpirun: `bench_fake_sweep OUT.csv [JOBS]`. Exit 0 when the sweep ran.
#include <iostream>
#include <string>

#include "bench/fake_runs.hpp"
#include "tilt/experiments/bench.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: bench_fake_sweep OUT.csv [JOBS]\n";
    return 1;
  }
  try {
    const tilt::experiments::Sweep sweep(tilt::test::fake_settings({"one", "two", "crash"}), tilt::test::fake_runs());
    tilt::experiments::ExecOptions o;
    o.outputs = {argv[1]};
    o.jobs = argc > 2 ? static_cast<unsigned>(std::stoul(argv[2])) : 1;
    o.progress = false;
    tilt::experiments::run_bench(sweep, o);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
