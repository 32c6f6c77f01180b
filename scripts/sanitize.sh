#!/usr/bin/env bash
# Builds the project with AddressSanitizer + UndefinedBehaviorSanitizer (TILT_SANITIZE=ON,
# benchmarks off) in build-asan/ and runs CTest there. Any sanitizer report aborts the test
# that triggered it (-fno-sanitize-recover, halt_on_error), so "all tests passed" means zero
# reports.
# Usage: scripts/sanitize.sh [fast|full] [JOBS]
#   fast (default): the library test programs of the engine and reference simulator, the
#         world readers/writers, the bound checkers, the CNF reader/reduction (the parts
#         that take external input or index bitsets), the analysis (pair graph, transition
#         graph, verdicts) and the planners: test_core test_io test_bounds test_reductions
#         test_analysis test_plan. Override with FAST_TARGETS="test_a test_b".
#   full: the whole default suite (-LE long), including the CLI process tests.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-fast}
jobs=${2:-$(nproc)}
# The Python package is left out: an ASan-built extension cannot load into the system's
# uninstrumented python3 (the runtime must come first); its suite runs in the normal build.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTILT_SANITIZE=ON \
  -DTILT_BUILD_BENCH=OFF -DTILT_PYTHON=OFF >/dev/null
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Third-party memory kept until exit (fontconfig's caches behind cairo's text) is not
# reported; the MPI ranks of the sweep tests run without the leak check (same_with_jobs.cmake,
# tilt::test::mpirun); tests of address-space limits and deliberate crashes skip under ASan.
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
read -r -a fast_targets <<<"${FAST_TARGETS:-test_core test_io test_bounds test_reductions test_analysis test_plan}"
if [[ $mode == fast ]]; then
  present=()
  # The target list is read once: `cmake ... | grep -q` would fail under pipefail when grep
  # stops reading early (SIGPIPE), silently dropping targets.
  help=$(cmake --build build-asan --target help)
  for t in "${fast_targets[@]}"; do
    grep -q "^$t:" <<<"$help" && present+=("$t")
  done
  ((${#present[@]} > 0)) || { echo "sanitize: none of the targets exist: ${fast_targets[*]}" >&2; exit 1; }
  cmake --build build-asan --target "${present[@]}" -j "$jobs"
  regex=$(IFS='|'; echo "${present[*]}")
  # gtest_discover_tests names tests Suite.Case; select them by executable via -R on the
  # suite names each program registers (listed from the programs themselves).
  names=()
  for t in "${present[@]}"; do
    exe=$(find build-asan/tests -name "$t" -type f -executable | head -1)
    while IFS= read -r s; do names+=("^${s}\\."); done < <("$exe" --gtest_list_tests | grep -E '^[^ ]' | sed 's/\.$//')
  done
  cd build-asan
  ctest --output-on-failure -j "$jobs" -LE long -R "$(IFS='|'; echo "${names[*]}")"
else
  cmake --build build-asan -j "$jobs"
  cd build-asan
  ctest --output-on-failure -j "$jobs" -LE long
fi
