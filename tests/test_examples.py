"""Every script in examples/ runs and writes its figure."""

import glob
import os
import subprocess
import sys

import pytest
from conftest import REPO

SCRIPTS = sorted(glob.glob(os.path.join(REPO, "examples", "*.py")))


def test_examples_exist():
    assert len(SCRIPTS) >= 4


@pytest.mark.parametrize("script", SCRIPTS, ids=os.path.basename)
def test_example_runs(script, tmp_path):
    out = tmp_path / "figure.png"
    r = subprocess.run([sys.executable, script, str(out)], capture_output=True, text=True,
                       cwd=tmp_path, timeout=300, env=dict(os.environ, MPLBACKEND="Agg"))
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip()
    assert out.read_bytes()[:4] == b"\x89PNG"
