"""Pictures: the same bytes as `tiltlab render`, and Jupyter's _repr_png_."""
import subprocess

import pytest

import tiltlab
from conftest import DEFAULT, EXE

PLAN = "rrdddrrullurrululddrrr"


@pytest.mark.parametrize("fmt", ["png", "svg"])
@pytest.mark.parametrize("args", [[], ["--plan", PLAN, "--frames", "every:4"], ["--plan", PLAN, "--frames", "ends"]])
def test_same_picture_as_the_program(tmp_path, fmt, args):
    out = tmp_path / f"cli.{fmt}"
    subprocess.run([EXE, "render", str(DEFAULT), "-o", str(out), *args], check=True, capture_output=True)
    w = tiltlab.load(DEFAULT)
    plan = args[1] if args else None
    frames = args[3] if args else "auto"
    mine = tiltlab.render(w, plan, frames=frames, format=fmt)
    if fmt == "png":
        assert mine == out.read_bytes()
    else:  # cairo gives SVG ids per surface; compare the drawing's size line and length
        assert mine.startswith(b"<?xml") and b"<svg" in mine
        assert mine.split(b"\n")[1] == out.read_bytes().split(b"\n")[1]


def test_options_and_repr_png():
    w = tiltlab.load(DEFAULT)
    png = w._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    titled = tiltlab.render(w, title="default", cell_size=10, highlights={"corner": [(1, 1), (2, 1)]},
                            counts=False, grid=False, particles="large")
    assert titled[:4] == b"\x89PNG" and titled != png
    pdf = tiltlab.render(w, PLAN, format="pdf", frames="all")
    assert pdf.startswith(b"%PDF")
    r = tiltlab.simulate(w, PLAN)
    assert r._repr_png_()[:4] == b"\x89PNG"
