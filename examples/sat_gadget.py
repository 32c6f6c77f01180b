"""A 3SAT gadget world built and verified: for a small formula, the reduction's world
delivers its designated particle exactly when the formula is satisfiable (checked against
trying every assignment), and a satisfying assignment's plan delivers it.

Usage: python3 examples/sat_gadget.py [OUT.svg]   (default: gadget.svg)
"""
import itertools
import sys

import tiltlab


def satisfiable(clauses, n):
    return any(all(any((lit > 0) == values[abs(lit) - 1] for lit in c) for c in clauses)
               for values in itertools.product([False, True], repeat=n))


def main(out):
    formulas = {
        "sat": [[1, 2, -3], [-1, 3], [-2, 3]],
        "unsat": [[1, 2], [1, -2], [-1, 2], [-1, -2]],
    }
    for name, clauses in formulas.items():
        v = tiltlab.verify(clauses)
        truth = satisfiable(clauses, 3 if name == "sat" else 2)
        assert v.agree and v.verdict == ("satisfiable" if truth else "unsatisfiable"), v.to_dict()
        print(f"{name}: {v.verdict}, world {v.width} x {v.height}, {v.configurations} configurations searched")
        if truth:  # the plan the search found decodes to a model of the formula
            values = [lit > 0 for lit in map(int, v.decoded_assignment.split())]
            assert all(any((lit > 0) == values[abs(lit) - 1] for lit in c) for c in clauses)
    r = tiltlab.reduce(formulas["sat"], assignment="1 -2 3")
    assert r.satisfied and r.verified  # the forward certificate, replayed by the validator
    wrong = tiltlab.reduce(formulas["sat"], assignment="1 -2 -3")
    assert not wrong.satisfied and wrong.plan is None and wrong.unsatisfied_clause == 2
    gadget = tiltlab.Model("maximal", "large", sticky=False)
    with open(out, "wb") as f:
        f.write(tiltlab.render(r.world, format="svg", model=gadget, highlights={"designated": [r.world.designated]}))
    print(f"assignment 1 -2 3: delivering plan of {r.plan_length} commands (validated); "
          f"1 -2 -3 leaves clause {wrong.unsatisfied_clause} unsatisfied; wrote {out}")

if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "gadget.svg")
