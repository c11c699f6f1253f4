"""The benchmark cases still run and agree with their baselines (timings are not tested)."""

import importlib.util
import json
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
    results = BENCH.CASES[name]("smoke")
    assert results and all(r.name.startswith(name + "_") for r in results)
    for r in results:
        if r.name == "random_rms_trapezoid":  # the trapezoid's error, not an agreement
            assert r.max_difference < 1e-3
            continue
        assert r.max_difference < 1e-9, (r.name, r.max_difference)
        assert r.mechlti.median > 0 and r.baseline.median > 0
        assert r.mechlti.rounds >= 1 and r.mechlti.q1 <= r.mechlti.median <= r.mechlti.q3
    if name == "transition_matrix":
        assert results[0].extra["error_closed_form"] <= results[0].extra["error_expm"]


def test_interleaved_rounds_and_quartiles():
    calls = []
    t = BENCH.interleaved({"a": lambda: calls.append("a"), "b": lambda: calls.append("b")}, 4)
    assert calls == ["a", "b"] + ["a", "b", "b", "a", "a", "b", "b", "a"]  # warm-up, rotation
    assert t["a"].rounds == 4 and t["a"].iqr >= 0


def test_json_output_carries_the_environment(tmp_path):
    out = tmp_path / "b.json"
    assert BENCH.main(["--mode", "smoke", "--case", "transition_matrix", "--json", str(out)]) == 0
    data = json.loads(out.read_text())
    case = data["cases"][0]
    assert case["name"] == "transition_matrix_expm" and "ratio" in case
    assert case["mechlti"]["iqr"] >= 0 and data["environment"]["blas_threads"] == 1
    assert {"numpy", "scipy", "control", "cpu"} <= set(data["environment"])
