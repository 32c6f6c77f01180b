#!/usr/bin/env python3
"""Writes the small DIMACS formulas of instances/hardness/ (deterministic; see README.md).
Every formula here is made by this script, none comes from SATLIB."""
import itertools
import random


def write(name, n, clauses, comment):
    with open(name + ".cnf", "w") as f:
        f.write("c %s\nc made by instances/hardness/make_formulas.py\n" % comment)
        f.write("p cnf %d %d\n" % (n, len(clauses)))
        for c in clauses:
            f.write(" ".join(str(l) for l in c) + " 0\n")


# Satisfiable: an implication chain x1 -> x2 -> ... -> x4 with x1 forced.
write("chain4_sat", 4, [[1]] + [[-i, i + 1] for i in range(1, 4)], "x1 and x1->x2->x3->x4 (sat, unique model)")
# Unsatisfiable: the chain with the last variable forced false.
write("chain4_unsat", 4, [[1]] + [[-i, i + 1] for i in range(1, 4)] + [[-4]], "x1, x1->...->x4, not x4 (unsat)")
# Unsatisfiable: all eight 3-clauses over three variables.
write("full3_unsat", 3, [[s1 * 1, s2 * 2, s3 * 3] for s1, s2, s3 in itertools.product([1, -1], repeat=3)],
      "every 3-clause over x1..x3 (unsat)")
# Satisfiable: seven of the eight (only x1=x2=x3=true survives).
write("seven3_sat", 3, [[s1 * 1, s2 * 2, s3 * 3] for s1, s2, s3 in itertools.product([1, -1], repeat=3)
                        if (s1, s2, s3) != (-1, -1, -1)], "seven of the eight 3-clauses (sat: all true)")
# Unsatisfiable: 3 pigeons, 2 holes (p_{i,h} = 2*(i-1)+h).
p = lambda i, h: 2 * (i - 1) + h
php = [[p(i, 1), p(i, 2)] for i in (1, 2, 3)] + [[-p(i, h), -p(j, h)] for h in (1, 2) for i, j in
                                                   itertools.combinations((1, 2, 3), 2)]
write("php3_2_unsat", 6, php, "pigeon hole: 3 pigeons, 2 holes (unsat)")
# Satisfiable: 2 pigeons, 2 holes.
php2 = [[p(i, 1), p(i, 2)] for i in (1, 2)] + [[-p(1, h), -p(2, h)] for h in (1, 2)]
write("php2_2_sat", 4, php2, "pigeon hole: 2 pigeons, 2 holes (sat)")
# Seeded random 3-CNFs near the threshold (ratio 4.3), n = 4..7, two seeds each.
for n in (4, 5, 6, 7):
    for seed in (1, 2):
        rng = random.Random(1000 * n + seed)
        m = round(4.3 * n)
        clauses = [[rng.choice((1, -1)) * rng.randint(1, n) for _ in range(3)] for _ in range(m)]
        write("rand3_n%d_s%d" % (n, seed), n, clauses, "random 3-CNF, n=%d, m=%d, Python random seed %d" % (n, m, 1000 * n + seed))
