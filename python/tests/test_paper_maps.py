"""Side by side on the paper's 21 maps: tiltlab.collect(algorithm="exact") gives the
program's lengths (and its whole JSON, timings aside)."""
import pytest

import tiltlab
from conftest import BECKER, needs_becker, run_program, without



@needs_becker
def test_all_21_maps_are_there():
    assert len(BECKER) == 21


@needs_becker
@pytest.mark.parametrize("path", BECKER, ids=[p.stem for p in BECKER])
def test_exact_length_matches_the_program(path):
    world = tiltlab.load(path)
    mine = tiltlab.collect(world, algorithm="exact")
    cli = run_program("collect", path, "--algorithm", "exact")
    assert mine.length == cli["length"]
    assert mine.optimal and mine.verified
    assert without(mine.to_dict()) == without(cli)
    assert tiltlab.simulate(world, mine.plan).collected
