"""Bad input raises tiltlab.InputError (a ValueError) with file, line, column and the
program's message: every malformed file of tests/data/bad gives the line the program prints."""
import pathlib

import numpy as np
import pytest

import tiltlab
from conftest import DEFAULT, SOURCE

BAD = SOURCE / "tests" / "data" / "bad"


def file_cases():
    """(input, expected line, load keywords) for the cases that read one file."""
    out = []
    for e in sorted(BAD.glob("*.expect")):
        text = e.read_text().splitlines()
        args = next((l[6:] for l in text if l.startswith("args: ")), "info {file}")
        err = next(l[8:] for l in text if l.startswith("stderr: "))
        inp = BAD / e.stem
        if args == "info {file}":
            out.append((inp, err.replace("{file}", str(inp)), {}))
        elif args.startswith("convert {file} {tmp}/out.tilt --cell-size "):
            out.append((inp, err.replace("{file}", str(inp)), {"cell_size": float(args.split()[-1])}))
    return out


CASES = file_cases()


def test_there_are_many_cases():
    assert len(CASES) >= 40


@pytest.mark.parametrize("path,line,kw", CASES, ids=[c[0].name for c in CASES])
def test_bad_file_gives_the_programs_line(path, line, kw):
    with pytest.raises(tiltlab.InputError) as e:
        tiltlab.load(path, **kw)
    assert str(e.value) == line
    assert isinstance(e.value, ValueError)
    if line.startswith(str(path) + ":") and line[len(str(path)) + 1].isdigit():
        ln, col = line[len(str(path)) + 1:].split(":")[:2]
        assert (e.value.file, e.value.line, e.value.column) == (str(path), int(ln), int(col))
    assert e.value.message and e.value.message in line


def test_bad_text_and_plan_locations():
    with pytest.raises(tiltlab.InputError) as e:
        tiltlab.from_text("#..\n#.x\n", name="mine")
    assert (e.value.file, e.value.line, e.value.column) == ("mine", 2, 3)
    w = tiltlab.load(DEFAULT)
    with pytest.raises(tiltlab.InputError) as e:
        tiltlab.simulate(w, "uudxl")
    assert (e.value.file, e.value.line, e.value.column) == ("plan", 1, 4)
    with pytest.raises(tiltlab.InputError):
        tiltlab.simulate(w, "uf")  # f is a 3D command


@pytest.mark.parametrize("call", [
    lambda w: tiltlab.load("/nonexistent/world.tilt"),
    lambda w: tiltlab.load(DEFAULT, threshold=1.5),
    lambda w: tiltlab.load(DEFAULT, crop=(1, 2, 3)),
    lambda w: tiltlab.load(DEFAULT, format="jpeg"),
    lambda w: tiltlab.load(DEFAULT, cell_size=1.0),
    lambda w: tiltlab.simulate(w, "u", model="sideways"),
    lambda w: tiltlab.simulate(w, "u", particles="huge"),
    lambda w: tiltlab.simulate(w, "u", trace="all"),
    lambda w: tiltlab.render(w, format="gif"),
    lambda w: tiltlab.render(w, "u", frames="some"),
    lambda w: w.to_bytes("png"),
    lambda w: w.to_bytes("bmp"),
    lambda w: w.to_array("walls"),
    lambda w: w.with_particles([(0, 0)]),
    lambda w: w.with_particles([(99, 0)]),
    lambda w: tiltlab.World.from_array(np.zeros((2, 2), bool), particles=np.ones((2, 2), bool)),
    lambda w: tiltlab.World.from_array(np.ones((2, 2), bool), particles=np.ones((3, 2), bool)),
    lambda w: tiltlab.World.from_array(np.ones(5, bool)),
    lambda w: tiltlab.generate("blob", 5),
    lambda w: tiltlab.generate("vascular", 2),
    lambda w: tiltlab.smt(w, goal="escape"),
    lambda w: tiltlab.smt(w, goal="occupy"),
    lambda w: tiltlab.smt(w, goal="deliver"),
    lambda w: tiltlab.smt(w, goal="reach", target="world.tilt"),
    lambda w: tiltlab.reduce([[1, 0]]),
    lambda w: tiltlab.reduce("/nonexistent.cnf"),
    lambda w: tiltlab.reduce([[1, -2]], assignment="1 x"),
    lambda w: tiltlab.check_bounds(checkers=["theorem9"]),
    lambda w: tiltlab.check_worst(sizes=(3, 99)),
    lambda w: tiltlab.analyze(w, max_seconds=-1),
])
def test_bad_arguments_raise_input_error(call):
    w = tiltlab.load(DEFAULT)
    with pytest.raises(tiltlab.InputError) as e:
        call(w)
    assert str(e.value)


def test_limits_have_the_programs_ranges():
    # 2^44 + 1 MiB wrapped to 1 MiB once (issue 24); nan and inf meant "no limit".
    w = tiltlab.load(DEFAULT)
    with pytest.raises(tiltlab.InputError, match="max_memory_mb: expected an integer from 0 to 16777216"):
        tiltlab.collect(w, max_memory_mb=2**44 + 1)
    for bad in (float("nan"), float("inf"), 1e308, -1.0):
        with pytest.raises(tiltlab.InputError, match="max_seconds: expected a number from 0 to 1000000000"):
            tiltlab.analyze(w, max_seconds=bad)
