#!/bin/bash
# The same sweep with --jobs 1 and --jobs 2, alternating, three rounds (issue 20: the
# --jobs 2 throughput against --jobs 1). Usage, from the repository root after a build:
#   bash bench/bench_throughput.sh polyomino:400:seeds=1..100 --algorithms greedy
set -euo pipefail
tiltlab=${TILTLAB:-build/tiltlab}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
uptime
for round in 1 2 3; do
  for jobs in 1 2; do
    /usr/bin/time -f "round $round --jobs $jobs: %e s wall, %U s user, %S s sys" \
      "$tiltlab" bench "$@" --jobs "$jobs" --quiet --out "$out/r$round.j$jobs.csv" 2>&1 | grep -v '^bench:'
  done
done
uptime
