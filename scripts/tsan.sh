#!/usr/bin/env bash
# Builds the threaded parts with ThreadSanitizer (TILT_TSAN=ON) in build-tsan/ and runs
# their tests there: the exact search's helper threads and table-build threads
# (test_plan), a stop flag raised from another thread (the front-door tests), and the
# sweep runner's child processes (test_bench). Any report fails the test (halt_on_error).
# Usage: scripts/tsan.sh [JOBS]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${1:-$(nproc)}
cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTILT_TSAN=ON \
  -DTILT_BUILD_BENCH=OFF -DTILT_PYTHON=OFF >/dev/null
cmake --build build-tsan -j "$jobs" --target test_plan test_bench test_bench_cli tiltlab
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
cd build-tsan
# The threaded tests by name: every exact-search test (threads, batches, table builds,
# limits), the front door (stop flag from another thread), the runner (fork per run).
# BenchRunner.CrashesAreRows... is left out: its child raises SIGSEGV on purpose, which
# ThreadSanitizer catches and turns into an exit status instead of a death by signal.
ctest --output-on-failure -j "$jobs" -LE long -E 'CrashesAreRowsAndRetry' -R '^(ExactSearch|CollectFrontDoor|AnalyzeFrontDoor|Thorough|Bench[A-Za-z]*|CliBench)\.'
