"""What a Python call adds to the search: tiltlab.collect on the 49-cell
instances/default.tilt, timed around the whole call in Python and, inside the same call,
around plan::collect alone (the module records it: _tiltlab._last_search_seconds()). The
difference, paired per call, is the binding's overhead: keyword handling, the worker
thread hand-off, the JSON -> dict conversion and the Result object. Results and the
command: docs/benchmarks.md ("Python package").

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [CALLS]
"""
import pathlib
import statistics
import sys
import time

import tiltlab
from tiltlab import _tiltlab

WORLD = pathlib.Path(__file__).resolve().parent.parent / "instances" / "default.tilt"


def measure(label, call, calls):
    call()  # warm up
    total, search = [], []
    for _ in range(calls):
        t0 = time.perf_counter()
        call()
        total.append(time.perf_counter() - t0)
        search.append(_tiltlab._last_search_seconds())
    over = sorted(t - s for t, s in zip(total, search))
    ms = lambda v: f"{1000 * v:8.3f}"
    print(f"{label:<28} {ms(statistics.median(total))} {ms(statistics.median(search))} "
          f"{ms(statistics.median(over))} {ms(over[int(0.9 * (len(over) - 1))])}")


def main():
    calls = int(sys.argv[1]) if len(sys.argv) > 1 else 200
    world = tiltlab.load(WORLD)
    print(f"{world.free_cells}-cell world {WORLD.name}, {calls} calls each; milliseconds")
    print(f"{'call':<28} {'total':>8} {'search':>8} {'overhead':>8} {'p90 over':>8}")
    if hasattr(_tiltlab, "collect"):
        for algorithm in ["exact", "greedy", "bfs"]:
            measure(f"collect {algorithm}", lambda: tiltlab.collect(world, algorithm=algorithm), calls)
    measure("analyze", lambda: tiltlab.analyze(world), calls)


if __name__ == "__main__":
    main()
