#!/usr/bin/env bash
# bench/published_beam.sh against a stand-in for the published solver: without SYNCHRO_DIR it
# skips (exit 0, no file); with a stub solver it writes one row per world with the solver's
# length, its Eppstein bound, the run status (found / cap) and our verified plans, whose
# length is never above greedy's. The world is a generated one (no ../shared needed).
#   published_beam_script_test.sh TILTLAB SOURCE_DIR
set -euo pipefail
tiltlab=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# 1. No SYNCHRO_DIR: a message, exit 0, nothing written.
out=$(cd "$src" && env -u SYNCHRO_DIR OUT="$work/none.csv" bash bench/published_beam.sh rooms-10-s25)
[[ "$out" == *"SYNCHRO_DIR is not set"*"skipping"* ]] || fail "no skip message: $out"
[[ ! -e "$work/none.csv" ]] || fail "a file was written without SYNCHRO_DIR"

# 2. A stub solver: answers [0, 77] with Eppstein's bound 99, or sleeps past the cap (STUB_SLEEP).
fake="$work/synchro"
mkdir -p "$fake/build" "$fake/configs"
echo '{}' > "$fake/configs/beam.json"
cat > "$fake/build/main" <<'EOF'
#!/usr/bin/env bash
while (($#)); do case $1 in -f) in=$2; shift 2 ;; -o) out=$2; shift 2 ;; *) shift ;; esac; done
[[ -n "${out:-}" ]] || exit 0   # the warm-up run (no output file)
[[ -n "${STUB_SLEEP:-}" ]] && sleep "$STUB_SLEEP"
read -r k n < "$in"
echo "[00:00:00.000] [INFO] Read 1 automata ($k letters, $n states)"
echo "[00:00:00.001] [INFO@eppstein] Upper bound: 99"
echo "0: [0, 77] ((Eppstein, 1), (Beam, 2))" > "$out"
EOF
chmod +x "$fake/build/main"

field() {  # field FILE ROW COLUMN
  python3 -c "import csv,sys; r=list(csv.DictReader(open(sys.argv[1]))); print(r[int(sys.argv[2])][sys.argv[3]])" "$@"
}
csv="$work/rows.csv"
(cd "$src" && SYNCHRO_DIR="$fake" TILTLAB="$tiltlab" OUT="$csv" OUR_CAP=1 bash bench/published_beam.sh rooms-10-s25) > /dev/null
(cd "$src" && SYNCHRO_DIR="$fake" TILTLAB="$tiltlab" OUT="$csv" OUR_CAP=0.5 CAP=1 STUB_SLEEP=3 \
   bash bench/published_beam.sh rooms-10-s25) > /dev/null
[[ $(wc -l < "$csv") -eq 3 ]] || fail "expected a header and two rows: $(cat "$csv")"

for row in 0 1; do
  [[ $(field "$csv" $row world) == rooms-10-s25 ]] || fail "world"
  [[ $(field "$csv" $row free_cells) == 1705 ]] || fail "free cells"
  ours=$(field "$csv" $row ours_length)
  greedy=$(field "$csv" $row greedy_length)
  ((ours > 0 && ours <= greedy)) || fail "row $row: ours $ours, greedy $greedy"
done
[[ $(field "$csv" 0 published_status) == found ]] || fail "status of the finished run"
[[ $(field "$csv" 0 published_length) == 77 ]] || fail "length of the finished run"
[[ $(field "$csv" 0 published_eppstein) == 99 ]] || fail "Eppstein bound"
[[ $(field "$csv" 0 budget_s) == 0.1 ]] || fail "budget of a run shorter than 0.1 s: $(field "$csv" 0 budget_s)"
[[ $(field "$csv" 1 published_status) == cap ]] || fail "status of the run stopped at the cap"
[[ -z $(field "$csv" 1 published_length) ]] || fail "a length for the run stopped at the cap"
[[ $(field "$csv" 1 budget_s) == 0.5 && $(field "$csv" 1 budget_capped) == yes ]] || fail "budget of the capped run"
echo "published_beam.sh: 2 passed, 0 failed"
