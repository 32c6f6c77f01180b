"""Shared helpers of the pytest suites: where the program, the sources and the shared
worlds are (CTest sets TILTLAB_EXE, TILT_SOURCE_DIR and TILT_SHARED_DIR), and running the
program for the differential tests (the package must give the program's answers)."""
import json
import os
import re
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("TILT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SHARED = pathlib.Path(os.environ.get("TILT_SHARED_DIR", SOURCE.parent / "shared"))
EXE = os.environ.get("TILTLAB_EXE", str(SOURCE / "build" / "tiltlab"))
DEFAULT = SOURCE / "instances" / "default.tilt"
BECKER = sorted((SHARED / "worlds" / "becker").glob("becker_map*.map"))


def run_program(*args, expect_codes=(0, 10, 20, 30)):
    """Runs `tiltlab ARGS --json` and returns the JSON object it prints."""
    r = subprocess.run([EXE, *map(str, args), "--json"], capture_output=True, text=True, timeout=600)
    assert r.returncode in expect_codes, r.stderr
    return json.loads(r.stdout)


TIMINGS = ("seconds", "peak_memory_mb", "memory_mb")


def without(d, *keys):
    """A copy of a JSON object without `keys` and, at every depth, the timing fields that
    differ between runs (seconds, peak_memory_mb, memory_mb)."""
    if isinstance(d, dict):
        return {k: without(v, *keys) for k, v in d.items() if k not in keys and k not in TIMINGS}
    if isinstance(d, list):
        return [without(v, *keys) for v in d]
    if isinstance(d, str):  # notes quote times: "built in 0.000161 s"
        return re.sub(r"\b[0-9]+\.[0-9]+ s\b", "# s", d)
    return d


needs_becker = pytest.mark.skipif(not BECKER, reason="the shared becker maps are not beside the checkout")
