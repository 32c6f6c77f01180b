#!/usr/bin/env bash
# The published Beam search (Szykula & Zyzik, ESA 2022: the synchrowords package, configs/beam.json:
# Eppstein, then Beam with beam width N log2 N, one thread) beside `tiltlab collect --algorithm beam`
# (the thorough planner) and `--algorithm greedy`, on the automata `tiltlab convert --format synchro`
# writes (every free cell full, small particles, discrete moves).
#
#   SYNCHRO_DIR=/path/to/built/synchrowords bench/published_beam.sh [NAME...]
#
# SYNCHRO_DIR is a built copy of the published solver (`make` in its source tree; it compiles
# itself per automaton size, so the script first runs it once on a trivial automaton of the same
# size and letters, and times only the second run). Unset: the script says so and exits 0.
# NAME... limits the run to those worlds (names below). One CSV row per world goes to OUT
# (default bench/results/published_beam.csv, header written when the file is new), with the
# 1-minute load average (`uptime`) before each run: the machine may be shared, compare CPU seconds.
#
# Environment: TILTLAB (default build/tiltlab), SHARED (default ../shared), OUT, CAP (wall cap of
# a published run, default 1200 s), OUR_CAP (cap of our budget, default 120 s: our budget is the
# published run's wall time, at most OUR_CAP), TMPDIR.
# Method and results: docs/benchmarks.md, "The thorough planner", "Beside the published Beam search".
set -euo pipefail

if [[ -z "${SYNCHRO_DIR:-}" ]]; then
  echo "published_beam.sh: SYNCHRO_DIR is not set (a built synchrowords solver); skipping"
  exit 0
fi
if [[ ! -x "$SYNCHRO_DIR/build/main" || ! -f "$SYNCHRO_DIR/configs/beam.json" ]]; then
  echo "published_beam.sh: $SYNCHRO_DIR has no build/main or configs/beam.json (run make there first)" >&2
  exit 1
fi

TILTLAB=$(realpath "${TILTLAB:-build/tiltlab}")
SHARED=$(realpath "${SHARED:-../shared}")
OUT=${OUT:-bench/results/published_beam.csv}
CAP=${CAP:-1200}
OUR_CAP=${OUR_CAP:-120}
SYNCHRO_DIR=$(realpath "$SYNCHRO_DIR")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# name|source: "shared:PATH" (under SHARED) or "gen:ARGS" (tiltlab generate ARGS).
# Chosen before the measurement (docs/benchmarks.md lists them with their sizes).
worlds=(
  "leaf|shared:worlds/leaf/leafBW.png"
  "arena|shared:worlds/movingai/arena.map"
  "den312d|shared:worlds/movingai/den312d.map"
  "warehouse-10-20-10-2-1|shared:worlds/movingai/warehouse-10-20-10-2-1.map"
  "vascular-96-s23|gen:vascular --size 96 --seed 23"
  "vascular-160-s24|gen:vascular --size 160 --seed 24"
  "rooms-10-s25|gen:rooms --size 10 --seed 25"
  "square-64-d0.3-s26|gen:square --size 64 --density 0.3 --seed 26"
)

load() { uptime | sed 's/.*load average: \([0-9.]*\).*/\1/'; }
json_field() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(d.get(sys.argv[2], ''))" "$1" "$2"; }

mkdir -p "$(dirname "$OUT")"
if [[ ! -s "$OUT" ]]; then
  echo "world,free_cells,load_published,published_status,published_length,published_eppstein,published_wall_s,published_cpu_s,published_rss_mb,budget_s,budget_capped,load_ours,ours_length,ours_lower_bound,ours_wall_s,ours_cpu_s,ours_rss_mb,greedy_length,greedy_wall_s,greedy_cpu_s" > "$OUT"
fi

for entry in "${worlds[@]}"; do
  name=${entry%%|*}
  source=${entry#*|}
  if (($# > 0)); then
    wanted=0
    for w in "$@"; do [[ "$w" == "$name" ]] && wanted=1; done
    ((wanted)) || continue
  fi
  case "$source" in
    shared:*)
      world="$SHARED/${source#shared:}"
      if [[ ! -f "$world" ]]; then echo "published_beam.sh: $world not found; skipping $name"; continue; fi ;;
    gen:*)
      world="$work/$name.tilt"
      # shellcheck disable=SC2086
      "$TILTLAB" generate ${source#gen:} -o "$world" > /dev/null ;;
  esac
  aut="$work/$name.aut"
  "$TILTLAB" convert "$world" "$aut" --format synchro > /dev/null
  read -r letters states < <(head -1 "$aut")

  # The solver compiles itself for (states, letters) on first use: do that on a trivial automaton.
  warm="$work/warm.aut"
  awk -v k="$letters" -v n="$states" 'BEGIN { print k, n; for (i = 0; i < k; ++i) row = row "0 "; for (j = 0; j < n; ++j) print row }' > "$warm"
  # Its tables live on the stack (the Beam's transition tables: 70 MB at 2,054 states, 1.2 GB at
  # 8,493): it needs an unlimited stack, as it does in every run below.
  (ulimit -s unlimited && cd "$SYNCHRO_DIR" && build/main -f "$warm" -c configs/beam.json -q > /dev/null)

  load_published=$(load)
  rc=0
  (ulimit -s unlimited && cd "$SYNCHRO_DIR" && /usr/bin/time -f "%e %U %M" -o "$work/pub.time" \
     timeout "$CAP" stdbuf -oL build/main -f "$aut" -c configs/beam.json -o "$work/pub.out" > "$work/pub.log" 2>&1) || rc=$?
  case $rc in
    0) status=found ;;
    124) status=cap ;;
    *) echo "published_beam.sh: $name: the published solver failed (exit $rc):" >&2; tail -5 "$work/pub.log" >&2; exit 1 ;;
  esac
  read -r pub_wall pub_cpu pub_kb < <(tail -1 "$work/pub.time")
  # (line-buffered above, so that Eppstein's bound is in the log of a run stopped at the cap too)
  eppstein=$(sed -n 's/.*\[INFO@eppstein\] Upper bound: \([0-9]*\).*/\1/p' "$work/pub.log" | tail -1)
  pub_len=""
  if [[ "$status" == found ]]; then
    pub_len=$(sed -n 's/^[0-9]*: \[[0-9]*, \([0-9]*\)\].*/\1/p' "$work/pub.out")
  fi

  # (at least 0.1 s: --max-seconds 0 would mean no limit)
  budget=$(python3 -c "import sys; w=float(sys.argv[1]); c=float(sys.argv[2]); print(f'{max(0.1, min(w, c)):.1f}')" "$pub_wall" "$OUR_CAP")
  capped=$(python3 -c "import sys; print('yes' if float(sys.argv[1]) > float(sys.argv[2]) else 'no')" "$pub_wall" "$OUR_CAP")
  load_ours=$(load)
  /usr/bin/time -f "%e %U %M" -o "$work/ours.time" \
    "$TILTLAB" collect "$world" --algorithm beam --max-seconds "$budget" --json > "$work/ours.json"
  read -r ours_wall ours_cpu ours_kb < <(tail -1 "$work/ours.time")
  /usr/bin/time -f "%e %U %M" -o "$work/greedy.time" \
    "$TILTLAB" collect "$world" --algorithm greedy --json > "$work/greedy.json"
  read -r greedy_wall greedy_cpu _ < <(tail -1 "$work/greedy.time")

  for f in ours greedy; do
    if [[ "$(json_field "$work/$f.json" verified)" != True ]]; then
      echo "published_beam.sh: $name: the $f plan is not verified" >&2
      exit 1
    fi
  done
  row="$name,$(json_field "$work/ours.json" free_cells),$load_published,$status,$pub_len,$eppstein,$pub_wall,$pub_cpu,$((pub_kb / 1024)),$budget,$capped"
  row+=",$load_ours,$(json_field "$work/ours.json" length),$(json_field "$work/ours.json" lower_bound),$ours_wall,$ours_cpu,$((ours_kb / 1024))"
  row+=",$(json_field "$work/greedy.json" length),$greedy_wall,$greedy_cpu"
  echo "$row" >> "$OUT"
  echo "$row"
done
