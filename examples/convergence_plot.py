"""The paper's convergence plot: unique particle positions after each command of
CollectAB's plan, for the five pair rules, on a leaf-like vascular world.

Usage: python3 examples/convergence_plot.py [OUT.png]   (default: convergence.png)
Uses the shared leaf image when it is beside the checkout, else a generated vascular tree.
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt

import tiltlab

RULES = ["closest", "furthest", "connect_to_first", "random", "first_to_last"]


def leaf_world():
    here = pathlib.Path(__file__).resolve().parent
    leaf = here.parent.parent / "shared" / "worlds" / "leaf" / "leafBW.png"
    if leaf.exists():
        return tiltlab.load(leaf, resize=(48, 48), largest_component=True)
    return tiltlab.generate("vascular", 30, seed=1)


def main(out):
    world = leaf_world()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for rule in RULES:
        result = tiltlab.collect(world, algorithm="collect_ab", strategy=rule)
        assert result.verified and result.status == "found", result.to_dict()
        unique = tiltlab.simulate(world, result.plan).trace
        # Small particles with discrete moves only merge: the count never grows, ends at 1.
        assert all(b <= a for a, b in zip(unique, unique[1:])) and unique[-1] == 1
        ax.plot(range(len(unique)), unique, label=f"{rule} ({result.length} commands)")
    ax.set_xscale("log")
    ax.set_xlabel("commands")
    ax.set_ylabel("unique positions")
    ax.set_title(f"CollectAB on {world.free_cells} free cells")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "convergence.png")
