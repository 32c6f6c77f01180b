#!/usr/bin/env bash
# Builds the libFuzzer targets (clang 14, ASan+UBSan) and runs each for SECONDS seconds
# (default 60) on a seed corpus made from tests/data and instances/. Prints one summary
# line per target: executions, and whether it found a crash (artifacts in build-fuzz/findings).
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
# FUZZ_RUNS=N stops each target after N executions (SECONDS stays the cap); FUZZ_MAX_LEN=B
# caps the input size (default 65536; 4096 runs several times more executions per second).
# FUZZ_TIMEOUT=S is libFuzzer's per-input timeout (default 10 s). It is wall-clock time: under
# `nice -n 19` on a loaded machine a 0.3 s input can pass 10 s, so re-run any timeout alone
# (build-fuzz/fuzz/TARGET -runs=20 FILE) before calling it a hang.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
command -v clang++-14 >/dev/null || { echo "fuzz: needs clang-14 and libclang-rt-14-dev (apt-get install clang-14 libclang-rt-14-dev)" >&2; exit 1; }
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DTILT_FUZZ=ON -DTILT_BUILD_TESTS=OFF \
  -DTILT_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build-fuzz --target fuzzers -j "$(nproc)"
targets=("$@")
if ((${#targets[@]} == 0)); then
  mapfile -t targets < <(find build-fuzz/fuzz -maxdepth 1 -type f -name 'fuzz_*' -executable -printf '%f\n' | sort)
fi
mkdir -p build-fuzz/findings
for t in "${targets[@]}"; do
  corpus=build-fuzz/corpus/$t
  mkdir -p "$corpus"
  # Seeds: the fuzz folder's own seeds, plus every small test input of the matching kind.
  [[ -d fuzz/seeds/$t ]] && cp -n fuzz/seeds/$t/* "$corpus"/ 2>/dev/null || true
  case $t in
    fuzz_tilt) find tests/data instances -name '*.tilt' -size -64k -exec cp -n {} "$corpus"/ \; ;;
    fuzz_map) find tests/data -name '*.map' -size -64k -exec cp -n {} "$corpus"/ \; ;;
    fuzz_image) find tests/data -regex '.*\.\(pbm\|pgm\|png\)' -size -64k -exec cp -n {} "$corpus"/ \; ;;
    fuzz_cnf) find tests/data instances -name '*.cnf' -size -64k -exec cp -n {} "$corpus"/ \; ;;
    fuzz_wkt) find tests/data instances -name '*.wkt' -size -64k -exec cp -n {} "$corpus"/ \; ;;
    fuzz_plan) find tests/data instances -name '*.plan' -size -64k -exec cp -n {} "$corpus"/ \; ;;
  esac
  log=build-fuzz/$t.log
  set +e
  "build-fuzz/fuzz/$t" ${FUZZ_RUNS:+-runs=$FUZZ_RUNS} -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 -max_len="${FUZZ_MAX_LEN:-65536}" \
    -artifact_prefix=build-fuzz/findings/$t- "$corpus" >"$log" 2>&1
  rc=$?
  set -e
  runs=$(grep -Eo 'Done [0-9]+ runs' "$log" | grep -Eo '[0-9]+' | tail -1 || true)
  if ((rc == 0)); then
    secs=$(grep -Eo 'Done [0-9]+ runs in [0-9]+ second' "$log" | grep -Eo '[0-9]+ second' | grep -Eo '[0-9]+' | tail -1) || true
    echo "$t: ${runs:-?} executions in ${secs:-$seconds}s, no crash"
  else
    echo "$t: FINDING (exit $rc) — see $log and build-fuzz/findings/"
  fi
done
