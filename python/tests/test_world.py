"""Worlds: reading every format, NumPy arrays both ways, writing every format, and the
facts `tiltlab info` reports (the package must give the program's answers)."""
import pathlib
import subprocess

import numpy as np
import pytest

import tiltlab
from conftest import BECKER, DEFAULT, EXE, SHARED, needs_becker, run_program


def test_default_world_attributes():
    w = tiltlab.load(DEFAULT)
    info = run_program("info", DEFAULT)
    assert w.shape == (info["height"], info["width"])
    assert (w.width, w.height, w.layers, w.dimensions) == (info["width"], info["height"], 1, 2)
    assert w.free_cells == info["free_cells"] == 49
    assert w.particles == info["particles"]
    assert w.targets == info["targets"]
    assert w.components == info["components"]
    assert w.diameter == info["diameter"]
    assert w.name == str(DEFAULT)


def test_info_is_the_programs_json():
    for path in [DEFAULT, *BECKER[:3]]:
        assert tiltlab.load(path).info() == run_program("info", path)


def test_from_array_round_trip_2d_and_3d():
    rng = np.random.default_rng(7)
    for shape in [(5, 7), (1, 1), (3, 4, 6), (2, 1, 9)]:
        free = rng.random(shape) < 0.7
        free.flat[0] = True
        parts = free & (rng.random(shape) < 0.5)
        targets = free & ~parts & (rng.random(shape) < 0.2)
        w = tiltlab.World.from_array(free, particles=parts, targets=targets)
        assert w.shape == shape
        assert w.dimensions == len(shape)
        assert np.array_equal(w.to_array(), free)
        assert np.array_equal(w.to_array("particles"), parts)
        assert np.array_equal(w.to_array("targets"), targets)
        assert w.free_cells == free.sum() and w.particles == parts.sum() and w.targets == targets.sum()
        again = tiltlab.World.from_array(w.to_array(), w.to_array("particles"), w.to_array("targets"))
        assert again == w
        # Through the text format and back.
        assert tiltlab.from_text(w.to_bytes("tilt")) == w


def test_from_array_fills_every_free_cell_without_particles():
    free = np.array([[True, True, False], [False, True, True]])
    w = tiltlab.World.from_array(free)
    assert np.array_equal(w.to_array("particles"), free)
    assert w.particle_cells == [(0, 0), (1, 0), (1, 1), (2, 1)]
    # Any array that NumPy can read as bool works (ints, lists).
    assert tiltlab.World.from_array(free.astype(int)) == w
    assert tiltlab.World.from_array(free.tolist()) == w


def test_array_layout_matches_the_text_format():
    w = tiltlab.from_text("#..\n.#o\n")
    a = w.to_array()
    assert a.shape == (2, 3)
    assert a[0, 0] == False and a[0, 1] and a[1, 1] == False  # [row y, column x]
    assert w.particle_cells == [(2, 1)]


@pytest.mark.parametrize("fmt", ["tilt", "map", "pbm", "pgm", "synchro"])
def test_every_output_format_matches_convert(tmp_path, fmt):
    w = tiltlab.load(DEFAULT)
    out = tmp_path / f"cli.{fmt}"
    subprocess.run([EXE, "convert", str(DEFAULT), str(out), "--format", fmt], check=True, capture_output=True)
    assert w.to_bytes(fmt) == out.read_bytes()
    mine = tmp_path / f"py.{fmt}"
    w.save(mine, format=fmt)
    assert mine.read_bytes() == out.read_bytes()
    if fmt != "synchro":
        back = tiltlab.from_text(w.to_bytes(fmt))
        assert np.array_equal(back.to_array(), w.to_array())


def test_synchro_maximal_matches_convert(tmp_path):
    out = tmp_path / "m.aut"
    subprocess.run([EXE, "convert", str(DEFAULT), str(out), "--model", "maximal"], check=True, capture_output=True)
    assert tiltlab.load(DEFAULT).to_bytes("synchro", move="maximal") == out.read_bytes()


def test_save_by_extension_and_load_back(tmp_path):
    w = tiltlab.load(DEFAULT)
    for ext in ["tilt", "map", "pgm", "pbm"]:
        p = tmp_path / f"w.{ext}"
        w.save(p)
        assert np.array_equal(tiltlab.load(p).to_array(), w.to_array())


def test_image_options_match_the_program(tmp_path):
    w = tiltlab.load(DEFAULT)
    pgm = tmp_path / "w.pgm"
    w.save(pgm)
    opts = dict(crop=(1, 1, 8, 6), resize=(4, 3), resample="average", threshold=0.4)
    mine = tiltlab.load(pgm, **opts)
    cli = run_program("info", pgm, "--crop", "1,1,8,6", "--resize", "4x3", "--resample", "average", "--threshold", "0.4")
    assert mine.info() == cli
    leaf = SHARED / "worlds" / "leaf" / "leafBW.png"
    if leaf.exists():
        big = tiltlab.load(leaf, resize=(60, 60), largest_component=True)
        assert big.info() == run_program("info", leaf, "--resize", "60x60", "--largest-component")


@needs_becker
def test_map_files_and_swamp_water():
    for path in BECKER:
        w = tiltlab.load(path)
        assert w.free_cells == run_program("info", path)["free_cells"]
    assert tiltlab.load(BECKER[0], swamp_water="blocked").free_cells <= tiltlab.load(BECKER[0]).free_cells


def test_with_particles_and_cells():
    w = tiltlab.load(DEFAULT)
    one = w.with_particles([(1, 1), (10, 7)])
    assert one.particles == 2 and one.particle_cells == [(1, 1), (10, 7)]
    assert one.free_cells == w.free_cells
    arr = np.zeros(w.shape, bool)
    arr[1, 1] = True
    assert w.with_particles(arr).particle_cells == [(1, 1)]


def test_generate_matches_the_program():
    for family, size, seed in [("polyomino", 30, 2), ("maze", 5, 1), ("comb", 4, 3), ("filled_square", 5, 1)]:
        w = tiltlab.generate(family, size, seed)
        cli = run_program("generate", family, "--size", size, "--seed", seed)
        assert w.to_bytes("tilt").decode() == cli["tilt"]
        assert (w.free_cells, w.particles, w.targets) == (cli["free_cells"], cli["particles"], cli["targets"])
    assert "maze" in tiltlab.family_names()
    t = tiltlab.generate("square", 6, 1, target="centre")
    assert t.targets == 1


def test_metadata_and_designated(tmp_path):
    p = tmp_path / "d.tilt"
    p.write_text("; deliver 1,1\n; note hello\n####\n#oT#\n####\n")
    w = tiltlab.load(p)
    assert w.designated == (1, 1)
    assert w.metadata == {"note": "hello"}
    assert "World" in repr(w)


def test_with_particles_keeps_the_designated_particle_when_it_stays(tmp_path):
    p = tmp_path / "d.tilt"
    p.write_text("; deliver 1,1\n#####\n#oo.#\n#####\n")
    w = tiltlab.load(p)
    assert w.with_particles([(1, 1), (3, 1)]).designated == (1, 1)
    assert w.with_particles([(2, 1)]).designated is None
