#!/bin/sh
# Plan length against robustness on the paper's maps (docs/robustness.md): for each map,
# the plan of collect --algorithm exact, greedy and beam, and its collection probability
# under slip P = 0.01, 0.05, 0.1 (collect --evaluate-slip for the first P; the same plan
# through simulate --slip for the others, which prints the same estimate for a plan,
# trials and seed: tests/cli/collect_cli_test.cpp EvaluateSlipEqualsSimulateSlip).
# Usage: bench/slip_robustness.sh [TILTLAB] [MAPS_DIR] [TRIALS] > out.csv
set -eu
T=${1:-build/tiltlab}
D=${2:-../shared/worlds/becker}
N=${3:-2000}
echo "map,model,algorithm,length,optimal,p,probability,low,high,mean_unique"
for map in "$D"/becker_map*.map; do
  name=$(basename "$map" .map)
  for model in discrete maximal; do
    for a in exact greedy beam; do
      j=$("$T" collect "$map" --model "$model" --algorithm "$a" --max-seconds 30 --evaluate-slip 0.01 --trials "$N" --seed 1 --json || true)
      plan=$(printf '%s' "$j" | python3 -c 'import sys,json; j=json.load(sys.stdin); print(j["plan"] or "")')
      [ -n "$plan" ] || { echo "$name,$model,$a,,,,,,,"; continue; }
      for p in 0.01 0.05 0.1; do
        if [ "$p" = 0.01 ]; then s=$j; else
          s=$("$T" simulate "$map" --model "$model" --moves "$plan" --no-check --slip "$p" --trials "$N" --seed 1 --json); fi
        printf '%s' "$s" | python3 -c '
import sys, json
c = json.loads(sys.argv[1]); s = json.load(sys.stdin)["slip"]
print(",".join(map(str, [sys.argv[2], sys.argv[3], sys.argv[4], c["length"], str(c["optimal"]).lower(), s["p"],
      s["probability"], round(s["interval"][0], 4), round(s["interval"][1], 4), s["mean_unique"]])))' "$j" "$name" "$model" "$a"
      done
    done
  done
done
