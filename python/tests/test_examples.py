"""Every script in examples/ runs (its own assertions check its results)."""
import os
import subprocess
import sys

import pytest

from conftest import SOURCE

EXAMPLES = sorted((SOURCE / "examples").glob("*.py"))


def test_there_are_examples():
    assert len(EXAMPLES) >= 3


@pytest.mark.parametrize("script", EXAMPLES, ids=[e.name for e in EXAMPLES])
def test_example_runs(tmp_path, script):
    env = dict(os.environ, MPLBACKEND="Agg", MPLCONFIGDIR=str(tmp_path))
    r = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=env, capture_output=True, text=True,
                       timeout=600)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip()
    made = list(tmp_path.glob("*.png")) + list(tmp_path.glob("*.svg"))
    if script.name != "algorithms_table.py":
        assert made and all(p.stat().st_size > 1000 for p in made)
