"""The questions give the program's --json objects (timings aside), and every plan they
return replays under the package's own simulate."""
import pytest

import tiltlab
from conftest import DEFAULT, SOURCE, run_program, without

HARD = SOURCE / "instances" / "hardness"
IMPOSSIBLE = sorted((SOURCE / "instances" / "impossible").glob("*.tilt"))


@pytest.mark.parametrize("path,args", [(DEFAULT, []), (DEFAULT, ["--model", "maximal"]),
                                       *[(p, []) for p in IMPOSSIBLE[:4]]])
def test_analyze_matches_the_program(path, args):
    kw = dict(zip([a.lstrip("-") for a in args[::2]], args[1::2]))
    r = tiltlab.analyze(tiltlab.load(path), **kw)
    cli = run_program("analyze", path, *args)
    assert without(r.to_dict()) == without(cli)
    if r.plan is not None:
        assert r.verified and tiltlab.simulate(tiltlab.load(path), r.plan, **kw).collected


def test_analyze_limits_are_reported():
    r = tiltlab.analyze(tiltlab.load(DEFAULT), max_nodes=5, max_memory_mb=64, max_seconds=9)
    assert r.limits["max_nodes"] == 5 and r.limits["max_memory_mb"] == 64 and 8 < r.limits["max_seconds"] <= 9


SMT_DROP = ("horizons", "solver_stats")


@pytest.mark.parametrize("kw,args", [
    (dict(max_horizon=12), ["--max-horizon", "12"]),
    (dict(goal="occupy", cell=(10, 7), max_horizon=10), ["--goal", "occupy", "--cell", "10,7", "--max-horizon", "10"]),
    (dict(model="maximal", max_horizon=8), ["--model", "maximal", "--max-horizon", "8"]),
])
def test_smt_matches_the_program(kw, args):
    r = tiltlab.smt(tiltlab.load(DEFAULT), **kw)
    cli = run_program("smt", DEFAULT, *args)
    assert without(r.to_dict(), *SMT_DROP) == without(cli, *SMT_DROP)
    assert [h["answer"] for h in r.horizons] == [h["answer"] for h in cli["horizons"]]
    if r.result == "found":
        assert r.verified


def test_smt_reach_and_smt2():
    w = tiltlab.load(DEFAULT)
    goal = tiltlab.simulate(w, "rrdd")
    target = w.with_particles(goal.final_array)
    r = tiltlab.smt(w, goal="reach", target=target, max_horizon=4, smt2=True)
    assert r.result == "found" and r.length <= 4 and "(check-sat)" in r.smt2


@pytest.mark.parametrize("name", ["chain4_sat", "php2_2_sat", "rand3_n4_s1"])
def test_reduce_matches_the_program(tmp_path, name):
    cnf = HARD / f"{name}.cnf"
    r = tiltlab.reduce(str(cnf))
    cli = run_program("reduce", cnf, "-o", tmp_path / "w.tilt")
    assert r.to_dict() == without(cli, "world")
    assert r.world == tiltlab.load(tmp_path / "w.tilt")
    assert r.world.designated == tuple(r.designated)


def test_reduce_with_an_assignment_gives_a_validated_delivering_plan(tmp_path):
    cnf = HARD / "chain4_sat.cnf"
    v = tiltlab.verify(str(cnf))
    assert v.verdict == "satisfiable" and v.agree and v.verified
    assignment = v.decoded_assignment
    r = tiltlab.reduce(str(cnf), assignment=assignment)
    cli = run_program("reduce", cnf, "-o", tmp_path / "w.tilt", "--assignment", assignment)
    assert r.to_dict() == without(cli, "world")
    assert r.satisfied and r.verified
    # Clauses as lists give the same reduction as the file.
    clauses = [[int(t) for t in line.split()[:-1]] for line in cnf.read_text().splitlines()
               if line.strip() and line.split()[0] not in ("c", "p", "%", "0")]
    same = tiltlab.reduce(clauses, variables=r.variables)
    assert same.world == r.world


@pytest.mark.parametrize("name", ["chain4_sat", "chain4_unsat", "php2_2_sat"])
def test_verify_matches_the_program(name):
    cnf = HARD / f"{name}.cnf"
    r = tiltlab.verify(str(cnf))
    cli = run_program("reduce", cnf, "--verify")
    assert without(r.to_dict()) == without(cli)


def test_check_bounds_matches_the_program():
    kw = dict(checkers=["theorem4_sticky", "theorem1_pair"], sizes=(5, 6), seeds=1)
    r = tiltlab.check_bounds(**kw)
    cli = run_program("check", "bounds", "--checker", "theorem4_sticky,theorem1_pair", "--sizes", "5..6", "--seeds", "1")
    assert r.to_dict() == cli
    assert r.holds
    assert set(tiltlab.checker_names()) >= {"theorem1_pair", "theorem4_sticky"}


def test_check_worst_matches_the_program():
    r = tiltlab.check_worst(sizes=(3, 4), iterations=30, seed=2)
    cli = run_program("check", "worst", "--sizes", "3..4", "--iterations", "30", "--seed", "2")
    assert r.to_dict() == cli
    assert [w.shape for w in r.worlds] == [(3, 3), (4, 4)]
    for w, row in zip(r.worlds, r.worlds and r.to_dict()["worlds"]):
        assert w.free_cells == row["free_cells"]


@pytest.mark.parametrize("kw,args", [
    (dict(), []),
    (dict(algorithm="exact"), ["--algorithm", "exact"]),
    (dict(algorithm="bfs", max_nodes=2000), ["--algorithm", "bfs", "--max-nodes", "2000"]),
    (dict(algorithm="greedy"), ["--algorithm", "greedy"]),
    (dict(algorithm="greedy", strategy="eppstein"), ["--algorithm", "greedy", "--strategy", "eppstein"]),
    (dict(algorithm="beam", width=50), ["--algorithm", "beam", "--width", "50"]),
    (dict(algorithm="collect_ab", strategy="random", seed=3), ["--algorithm", "collect_ab", "--strategy", "random", "--seed", "3"]),
    (dict(algorithm="exact", cell=(1, 1)), ["--algorithm", "exact", "--cell", "1,1"]),
    (dict(algorithm="exact", max_horizon=10), ["--algorithm", "exact", "--max-horizon", "10"]),
    (dict(algorithm="exact", max_nodes=10), ["--algorithm", "exact", "--max-nodes", "10"]),
    (dict(model="maximal"), ["--model", "maximal"]),
    (dict(particles="large", max_seconds=5), ["--particles", "large", "--max-seconds", "5"]),
])
def test_collect_matches_the_program(kw, args):
    w = tiltlab.load(DEFAULT)
    r = tiltlab.collect(w, **kw)
    cli = run_program("collect", DEFAULT, *args)
    assert without(r.to_dict()) == without(cli)
    if r.plan is not None:
        assert r.verified
        sim = {k: kw[k] for k in ("model", "particles") if k in kw}
        assert tiltlab.simulate(w, r, **sim).collected


def test_collect_sticky_and_bad_requests():
    w = tiltlab.generate("filled_square", 5)
    r = tiltlab.collect(w, algorithm="sticky", particles="large")
    assert r.status == "found" and r.verified
    with pytest.raises(tiltlab.InputError):
        tiltlab.collect(w, algorithm="teleport")
    with pytest.raises(tiltlab.InputError):
        tiltlab.collect(w, algorithm="sticky")  # small particles
    with pytest.raises(tiltlab.InputError):
        tiltlab.collect(w, strategy="closest")  # a strategy needs collect_ab or greedy


def test_a_worlds_model_line_is_the_default_of_every_call(tmp_path):
    # One particle in a 3 x 2 room; "r" slides it to the wall under maximal moves only.
    text = "; model maximal small\n#####\n#o..#\n#...#\n#####\n"
    w = tiltlab.from_text(text)
    assert tiltlab.simulate(w, "r").final == [[3, 1]]
    assert tiltlab.simulate(w, "r", model="discrete").final == [[2, 1]]
    assert tiltlab.collect(w).model == "maximal"
    assert tiltlab.analyze(w).model == "maximal"
    assert tiltlab.smt(w, max_horizon=2).model == "maximal"
    # The same answers as the program, which reads the same line.
    path = tmp_path / "room.tilt"
    path.write_text(text)
    assert run_program("simulate", path, "--moves", "r")["final"] == [[3, 1]]
    big = tiltlab.from_text("; model discrete large non-sticky\n#####\n#oT.#\n#o..#\n#####\n")
    assert tiltlab.simulate(big, "r").to_dict()["sticky"] is False
    assert tiltlab.simulate(big, "r", sticky=True).to_dict()["sticky"] is True


EXITS = "#######\n#o...E#\n#.#X#.#\n#o..o.#\n#######\n"


@pytest.mark.parametrize("kw,args", [
    (dict(), []),
    (dict(allow_loss=1), ["--allow-loss", "1"]),
    (dict(allow_loss="all", ignore_sensitive=True), ["--allow-loss", "all", "--ignore-sensitive"]),
    (dict(algorithm="greedy", allow_loss="all"), ["--algorithm", "greedy", "--allow-loss", "all"]),
    (dict(algorithm="beam", evaluate_slip=0.1, trials=200, seed=3),
     ["--algorithm", "beam", "--evaluate-slip", "0.1", "--trials", "200", "--seed", "3"]),
])
def test_collect_goal_keywords_match_the_program(tmp_path, kw, args):
    path = tmp_path / "exits.tilt"
    path.write_text(EXITS)
    w = tiltlab.load(path)
    r = tiltlab.collect(w, **kw)
    assert without(r.to_dict()) == without(run_program("collect", path, *args))
    assert r.verified and r.lost is not None
    if "evaluate_slip" in kw:
        assert r.slip == tiltlab.simulate(w, r.plan, slip=0.1, trials=200, seed=3).slip


@pytest.mark.parametrize("kw,args", [
    (dict(), []),
    (dict(allow_loss=2), ["--allow-loss", "2"]),
    (dict(ignore_sensitive=True, particles="large"), ["--ignore-sensitive", "--particles", "large"]),
])
def test_analyze_and_smt_goal_keywords_match_the_program(tmp_path, kw, args):
    path = tmp_path / "exits.tilt"
    path.write_text(EXITS)
    w = tiltlab.load(path)
    assert without(tiltlab.analyze(w, **kw).to_dict()) == without(run_program("analyze", path, *args))
    s = tiltlab.smt(w, max_horizon=12, **kw)
    cli = run_program("smt", path, "--max-horizon", "12", *args)
    assert without(s.to_dict(), *SMT_DROP) == without(cli, *SMT_DROP)


def test_goal_keywords_are_checked():
    w = tiltlab.from_text(EXITS)
    plain = tiltlab.from_text("#####\n#...#\n#####\n")
    for bad in (-1, "some", 1.5, True):
        with pytest.raises(ValueError, match="allow_loss"):
            tiltlab.collect(w, allow_loss=bad)
    with pytest.raises(ValueError, match="no exit cells"):
        tiltlab.analyze(plain, allow_loss=1)
    with pytest.raises(ValueError, match="evaluate-slip|probability"):
        tiltlab.collect(w, evaluate_slip=2.0)


@pytest.mark.parametrize("path,kw,args", [
    (SOURCE / "instances" / "impossible" / "fig3b_bottles.tilt", dict(model="maximal", max_walls=2),
     ["--model", "maximal", "--max-walls", "2"]),
    (None, dict(), []),
    (None, dict(allow_loss=1, max_walls=2), ["--allow-loss", "1", "--max-walls", "2"]),
])
def test_repair_matches_the_program(tmp_path, path, kw, args):
    if path is None:  # a world with an exit: walls keep the particles from it
        path = tmp_path / "exits.tilt"
        path.write_text("#######\n#o...E#\n#.#X#.#\n#o..o.#\n#######\n")
    w = tiltlab.load(path)
    r = tiltlab.repair(w, **kw)
    assert without(r.to_dict()) == without(run_program("repair", path, *args))
    if r.answer == "yes":
        assert r.repaired is not None and r.verified
        assert r.repaired.free_cells == w.free_cells - len(r.walls)
    else:
        assert r.repaired is None
    with pytest.raises(ValueError, match="max_walls"):
        tiltlab.repair(w, max_walls=65)
