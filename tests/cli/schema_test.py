#!/usr/bin/env python3
"""Runs every command's --json on small worlds and validates the output against
schemas/<command>.json (docs/json.md). Usage: schema_test.py TILTLAB SOURCE_DIR"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

import jsonschema

tiltlab, source = sys.argv[1], sys.argv[2]
shared = os.path.join(os.path.dirname(os.path.abspath(source)), "shared")
schemas_dir = os.path.join(source, "schemas")
store = {}
for name in sorted(n for n in os.listdir(schemas_dir) if not n.endswith(".runs.json")):
    with open(os.path.join(schemas_dir, name)) as f:
        s = json.load(f)
    store[s["$id"]] = s

scratch = tempfile.mkdtemp(prefix="tiltlab_schema_")
def world(name, text):
    path = os.path.join(scratch, name)
    with open(path, "w") as f:
        f.write(text)
    return path

room = world("room.tilt", "#####\n#...#\n#...#\n#####\n")
split = world("split.tilt", "#####\n#.#.#\n#####\n")
corridor = world("corridor.tilt", "######\n#oo.T#\n######\n")
default = os.path.join(source, "instances", "default.tilt")
exits = world("exits.tilt", "#####\n#..E#\n#X..#\n#####\n")
bottles = os.path.join(source, "instances", "impossible", "fig3b_bottles.tilt")
cnf = world("s.cnf", "p cnf 3 3\n1 2 3 0\n-1 -2 0\n-3 0\n")
unsat = world("u.cnf", "p cnf 2 4\n1 2 0\n-1 2 0\n1 -2 0\n-1 -2 0\n")

# (schema, arguments, allowed exit codes)
runs = [
    ("collect", ["collect", room], {0}),
    ("collect", ["collect", default], {0}),
    ("collect", ["collect", split], {20}),
    ("collect", ["collect", room, "--max-horizon", "1"], {30}),
    ("collect", ["collect", room, "--algorithm", "collect_ab", "--strategy", "random"], {0}),
    ("collect", ["collect", room, "--algorithm", "greedy", "--strategy", "eppstein"], {0}),
    ("collect", ["collect", room, "--algorithm", "beam"], {0}),
    ("collect", ["collect", room, "--algorithm", "bfs"], {0}),
    ("collect", ["collect", room, "--cell", "1,1"], {0}),
    ("collect", ["collect", corridor, "--particles", "large"], {0}),
    ("collect", ["collect", corridor, "--particles", "large", "--no-sticky", "--model", "maximal"], {0}),
    ("analyze", ["analyze", room], {10}),
    ("analyze", ["analyze", split], {20}),
    ("analyze", ["analyze", room, "--model", "maximal"], {10, 20}),
    ("analyze", ["analyze", corridor, "--particles", "large"], {10}),
    ("info", ["info", exits], {0}),
    ("simulate", ["simulate", exits, "--moves", "rd"], {0}),
    ("collect", ["collect", exits], {0, 20}),
    ("collect", ["collect", exits, "--allow-loss", "all", "--ignore-sensitive"], {0}),
    ("collect", ["collect", exits, "--algorithm", "greedy", "--allow-loss", "all", "--evaluate-slip", "0.1",
                 "--trials", "50"], {0, 30}),
    ("collect", ["collect", room, "--algorithm", "beam", "--evaluate-slip", "0.05", "--trials", "20"], {0}),
    ("simulate", ["simulate", exits, "--moves", "rd", "--slip", "0.2", "--trials", "30"], {0}),
    ("analyze", ["analyze", exits], {10, 20}),
    ("analyze", ["analyze", exits, "--allow-loss", "1", "--particles", "large"], {10, 20}),
    ("simulate", ["simulate", exits, "--moves", "rdl", "--slip", "0.2", "--trials", "50"], {0}),
    ("repair", ["repair", split], {10, 20}),
    ("repair", ["repair", exits, "--max-walls", "1"], {10, 20}),
]
for extra in sorted(f for f in os.listdir(schemas_dir) if f.endswith(".runs.json")):
    with open(os.path.join(schemas_dir, extra)) as f:
        for r in json.load(f):
            args = [a.replace("{room}", room).replace("{split}", split).replace("{corridor}", corridor)
                     .replace("{default}", default).replace("{cnf}", cnf).replace("{unsat}", unsat)
                     .replace("{scratch}", scratch).replace("{bottles}", bottles).replace("{shared}", shared) for a in r["args"]]
            runs.append((r["schema"], args, set(r["exit"])))

failed = 0
for schema_name, args, exits in runs:
    cmd = [tiltlab] + args + ["--json"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    label = " ".join(args)
    if p.returncode not in exits:
        print(f"FAIL {label}: exit {p.returncode} (expected {sorted(exits)}): {p.stderr.strip()}")
        failed += 1
        continue
    try:
        out = json.loads(p.stdout)
        schema = store[f"https://tiltlab.invalid/schemas/{schema_name}.json"]
        resolver = jsonschema.RefResolver(schema["$id"], schema, store=store)
        jsonschema.Draft202012Validator(schema, resolver=resolver).validate(out)
    except Exception as e:  # noqa: BLE001 - report any failure with its command
        print(f"FAIL {label}: {str(e).splitlines()[0]}")
        failed += 1
        continue
    print(f"ok   {label}")
shutil.rmtree(scratch, ignore_errors=True)
print(f"{len(runs) - failed} passed, {failed} failed")
sys.exit(1 if failed else 0)
