"""simulate: the program's JSON, and the per-step traces checked against simulating every
prefix separately (a simple oracle)."""
import numpy as np
import pytest

import tiltlab
from conftest import DEFAULT, run_program

PLAN = "rrdddrrullurrululddrrr"
MODELS = [("discrete", "small"), ("maximal", "small"), ("discrete", "large"), ("maximal", "large")]


@pytest.mark.parametrize("move,size", MODELS)
def test_same_json_as_the_program(move, size):
    w = tiltlab.load(DEFAULT)
    r = tiltlab.simulate(w, PLAN, model=move, particles=size)
    cli = run_program("simulate", DEFAULT, "--moves", PLAN, "--model", move, "--particles", size, "--check")
    assert r.to_dict() == cli
    assert r.collected == cli["collected"] and r.unique == cli["unique"]


@pytest.mark.parametrize("move,size", MODELS)
def test_traces_agree_with_every_prefix(move, size):
    w = tiltlab.load(DEFAULT)
    m = tiltlab.Model(move, size)
    unique = tiltlab.simulate(w, PLAN, model=m).trace
    occ = tiltlab.simulate(w, PLAN, model=m, trace="occupancy").trace
    assert len(unique) == len(PLAN) + 1
    assert occ.shape == (len(PLAN) + 1,) + w.shape
    for k in range(len(PLAN) + 1):
        prefix = tiltlab.simulate(w, PLAN[:k], model=m, trace=None)
        assert prefix.trace is None
        assert unique[k] == prefix.unique
        assert np.array_equal(occ[k] > 0, prefix.final_array)
        # Particles keep their count (small ones merge, nothing is delivered here).
        assert occ[k].sum() == w.particles - prefix.delivered
    final = tiltlab.simulate(w, PLAN, model=m)
    cells = [tuple(c) for c in final.final]
    assert sorted(zip(*np.nonzero(final.final_array.T))) == sorted(cells)


def test_sticky_targets_and_model_values():
    w = tiltlab.from_text("######\n#oooT#\n######\n")
    large = tiltlab.simulate(w, "rrr", particles="large")
    assert large.sticky and large.delivered == 3 and large.collected
    assert not tiltlab.simulate(w, "rrr", particles="large", sticky=False).sticky
    assert tiltlab.Model("maximal", "large") == tiltlab.Model("maximal", "large", True)
    assert tiltlab.Model().particles == "small" and tiltlab.Model().move == "discrete"
    assert "sticky=True" in repr(tiltlab.Model("discrete", "large"))


def test_plan_from_a_result_and_3d():
    w = tiltlab.load(DEFAULT)
    first = tiltlab.simulate(w, PLAN)
    assert tiltlab.simulate(w, first).moves == PLAN
    cube = tiltlab.World.from_array(np.ones((2, 2, 2), bool))
    r = tiltlab.simulate(cube, "ulf")
    assert r.collected and r.final == [[0, 0, 0]]


def test_slip_matches_the_program(tmp_path):
    path = tmp_path / "exits.tilt"
    path.write_text("#######\n#o...E#\n#.#X#.#\n#o..o.#\n#######\n")
    w = tiltlab.load(path)
    r = tiltlab.simulate(w, "lu", slip=0.25, trials=300, seed=9)
    cli = run_program("simulate", path, "--moves", "lu", "--slip", "0.25", "--trials", "300", "--seed", "9")
    assert r.slip == cli["slip"]
    assert r.slip["trials"] == 300 and r.slip["seed"] == 9 and 0 <= r.slip["probability"] <= 1
    assert tiltlab.simulate(w, "lu").to_dict().get("slip") is None
    with pytest.raises(ValueError, match="slip"):
        tiltlab.simulate(w, "lu", slip=-0.5)
