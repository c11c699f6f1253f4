"""The benchmark cases still run and agree with their baselines (timings are not tested)."""

import importlib.util
import os
import sys

import pytest
from conftest import REPO


def _bench():
    spec = importlib.util.spec_from_file_location("mechlti_bench", os.path.join(REPO, "bench",
                                                                                "run.py"))
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


BENCH = _bench()


@pytest.mark.parametrize("name", sorted(BENCH.CASES))
def test_case_runs_and_agrees(name):
    result = BENCH.CASES[name]("smoke")
    assert result.max_difference < 1e-9
    assert result.mechlti_seconds > 0 and result.baseline_seconds > 0
    if name == "transition_matrix":
        assert result.extra["error_closed_form"] <= result.extra["error_expm"]


def test_json_output(tmp_path):
    out = tmp_path / "b.json"
    BENCH.CASES["smoke_only"] = lambda mode: BENCH.CASES["transition_matrix"]("smoke")
    try:
        assert BENCH.main(["--case", "smoke_only", "--json", str(out)]) == 0
    finally:
        del BENCH.CASES["smoke_only"]
    import json

    data = json.loads(out.read_text())
    assert data["cases"][0]["name"] == "transition_matrix" and "ratio" in data["cases"][0]
