"""An algorithms x worlds table: plan length (and whether it is proven optimal) of every
collecting algorithm on a few worlds, in one process.

Usage: python3 examples/algorithms_table.py
"""
import pathlib

import tiltlab

ALGORITHMS = ["exact", "greedy", "beam", "collect_ab", "auto"]


def worlds():
    root = pathlib.Path(__file__).resolve().parent.parent
    yield "default", tiltlab.load(root / "instances" / "default.tilt")
    becker = root.parent / "shared" / "worlds" / "becker"
    for name in ["becker_map01.map", "becker_map05.map"]:
        if (becker / name).exists():
            yield name, tiltlab.load(becker / name)
    yield "maze 4", tiltlab.generate("maze", 4, seed=3)
    yield "comb 4", tiltlab.generate("comb", 4, seed=1)


def main():
    print(f"{'world':<18} {'cells':>5} " + " ".join(f"{a:>11}" for a in ALGORITHMS))
    for name, world in worlds():
        row = {}
        for a in ALGORITHMS:
            r = tiltlab.collect(world, algorithm=a, max_seconds=20)
            assert r.verified, (name, a)
            row[a] = r
        best = row["exact"]
        assert best.optimal
        for a, r in row.items():  # nothing beats the proven optimum, and every plan collects
            assert r.length >= best.length and tiltlab.simulate(world, r.plan).collected
        cells = " ".join(f"{r.length:>10}{'*' if r.optimal else ' '}" for r in row.values())
        print(f"{name:<18} {world.free_cells:>5} {cells}")
    print("* = proven optimal")


if __name__ == "__main__":
    main()
