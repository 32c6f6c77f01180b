#!/usr/bin/env bash
# Peak resident memory of each search under its limits, measured from outside with
# /usr/bin/time -v (docs/reliability.md records the numbers). Each case runs on an input far
# too big for the limit; the line printed per case: exit code, wall seconds, peak RSS (MiB),
# the memory limit given, and the status/reason fields of the JSON.
# Usage: scripts/limits_rss.sh [TILTLAB] [MEMORY_MB]   (defaults: build/tiltlab, 256)
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/tiltlab}
mb=${2:-256}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$exe" generate polyomino --size 400 --seed 1 -o "$tmp/poly400.tilt"
python3 - "$tmp/large_room.tilt" <<'PY'
import random, sys
random.seed(5)
rows = []
for y in range(22):
    r = ''
    for x in range(22):
        if x in (0, 21) or y in (0, 21): r += '#'
        elif random.random() < 0.12: r += '#'
        elif random.random() < 0.3: r += 'o'
        else: r += '.'
    rows.append(r)
open(sys.argv[1], 'w').write('\n'.join(rows) + '\n')
PY
maze=/work/shared/worlds/movingai/maze512-1-0.map
[[ -f $maze ]] || { "$exe" generate maze --size 200 --seed 1 -o "$tmp/maze.tilt"; maze=$tmp/maze.tilt; }
run() {
  local name=$1; shift
  set +e
  /usr/bin/time -v "$exe" "$@" --json >"$tmp/out.json" 2>"$tmp/time.txt"
  local rc=$?
  set -e
  local rss wall
  rss=$(grep 'Maximum resident set size' "$tmp/time.txt" | grep -Eo '[0-9]+$')
  wall=$(grep 'Elapsed (wall clock)' "$tmp/time.txt" | grep -Eo '[0-9:.]+$')
  local fields
  fields=$(python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); print(" ".join(f"{k}={j[k]}" for k in ("status","verdict","reason","result","optimal","length","lower_bound","nodes_expanded","peak_memory_mb","proven_none_up_to") if k in j))' "$tmp/out.json" 2>/dev/null || echo "no JSON")
  printf '%-34s exit=%s wall=%s peak_rss_mib=%s %s\n' "$name" "$rc" "$wall" "$((rss / 1024))" "$fields"
}
run "collect exact small (mem $mb, 60s)" collect "$tmp/poly400.tilt" --algorithm exact --max-memory-mb "$mb" --max-seconds 60
run "collect exact large (mem $mb, 120s)" collect "$tmp/large_room.tilt" --particles large --algorithm exact --max-memory-mb "$mb" --max-seconds 120
run "analyze large config (mem $mb, 120s)" analyze "$tmp/large_room.tilt" --particles large --max-memory-mb "$mb" --max-seconds 120
run "analyze pairs maze512 (mem $mb)" analyze "$maze" --max-memory-mb "$mb"
run "smt horizon 5000 (10s)" smt "$tmp/poly400.tilt" --max-horizon 5000 --max-seconds 10
run "smt maze512 (mem $mb)" smt "$maze" --max-horizon 5000 --max-memory-mb "$mb"
run "smt poly400 (mem 24)" smt "$tmp/poly400.tilt" --max-horizon 5000 --max-memory-mb 24
# Time limits that used to overshoot: the pair table of a 150 x 150 room (506 M pairs,
# 965 MiB to fill) under 1 s, and Z3 on maze512 under 10 s.
python3 -c 'print("type octile\nheight 150\nwidth 150\nmap"); [print("." * 150) for _ in range(150)]' >"$tmp/room150.map"
run "analyze pairs room150 (1s)" analyze "$tmp/room150.map" --max-seconds 1
run "smt maze512 (10s)" smt "$maze" --max-horizon 5000 --max-seconds 10
