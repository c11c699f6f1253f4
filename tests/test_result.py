"""One result type: every public result is a frozen dataclass on mechlti's Result base."""

import dataclasses
import inspect
import json
import math

import numpy as np
import pytest

import mechlti
from mechlti import harmonic, identify, instruments, lagrange, models, sdof, tour
from mechlti._result import Result, format_value
from mechlti.cli import _json_safe

MODULES = [getattr(mechlti, n) for n in mechlti.__all__ if inspect.ismodule(getattr(mechlti, n))]
MODULES += [lagrange, models, mechlti.systems, tour]


def _public_dataclasses():
    out = set()
    for module in MODULES:
        for name in getattr(module, "__all__", []):
            obj = getattr(module, name)
            if inspect.isclass(obj) and dataclasses.is_dataclass(obj):
                out.add(obj)
    return sorted(out, key=lambda c: c.__qualname__)


@pytest.mark.parametrize("cls", _public_dataclasses(), ids=lambda c: c.__qualname__)
def test_every_public_result_is_a_frozen_result(cls):
    assert issubclass(cls, Result)
    assert cls.__dataclass_params__.frozen
    for name in cls._units:
        assert name in {f.name for f in dataclasses.fields(cls)}, f"{cls.__name__}: {name}"


def test_no_namedtuple_results_remain():
    # lagrange.Channel is a descriptor of an input channel, not a result
    for module in MODULES:
        for name in getattr(module, "__all__", []):
            obj = getattr(module, name)
            if obj is lagrange.Channel:
                continue
            assert not (inspect.isclass(obj) and issubclass(obj, tuple)), f"{module.__name__}.{name}"


def test_table_alignment_units_and_nesting():
    s = mechlti.SecondOrderSystem(1.0, 0.4, 4.0).summary()
    lines = str(s).splitlines()
    starts = {line.index(line.split("  ")[-1].strip()) for line in lines}
    assert len(starts) == 1  # one value column
    table = dict(line.split("  ", 1) for line in lines)
    table = {k.strip(): v.strip() for k, v in table.items()}
    assert table["natural frequency"] == "2 rad/s"
    assert table["step: final value"] == "0.25 m/N"  # the force-input unit, not s²
    assert str(sdof.step_metrics(2.0, 0.1)).splitlines()[0].endswith("0.25 s²")


def test_to_dict_is_plain_and_round_trips_through_json():
    w = np.linspace(5, 15, 401)
    H = 3.0 / (100 - w**2 + 2j * 0.1 * 10 * w)
    fit = identify.fit_frf(w, H)
    d = fit.to_dict()
    assert d["modal_constant"] == {"real": pytest.approx(3.0), "imag": pytest.approx(0.0, abs=1e-9)}
    design = instruments.design_seismograph(2.0, 0.05)
    data = json.loads(json.dumps(_json_safe(design.to_dict())))
    assert data["band"]["high"] == math.inf and data["kind"] == "seismograph"
    res = harmonic.resonance(np.array([0.1, 0.2]))
    assert res.to_dict()["frequency_ratio"] == pytest.approx([math.sqrt(0.98), math.sqrt(0.92)])
    assert "array of shape (2,)" in str(res)


@pytest.mark.parametrize("value, unit, text", [
    (None, "", "n/a"), (math.nan, "m", "n/a"), (math.inf, "s", "inf s"), (-math.inf, "", "-inf"),
    (3, "", "3"), (True, "", "True"), (1.23456789, "kg", "1.23457 kg"), (1 - 2j, "", "1-2j"),
    ("underdamped", "", "underdamped"), (np.float64(2.0), "m", "2 m"),
])
def test_format_value(value, unit, text):
    assert format_value(value, unit) == text


def test_results_compare_by_value_with_arrays():
    a = harmonic.resonance(np.array([0.1, 0.9]))
    b = harmonic.resonance(np.array([0.1, 0.9]))
    assert a == b  # nan entries (no peak at 0.9) compare equal
    assert a != harmonic.resonance(np.array([0.2, 0.9]))
    assert harmonic.resonance(0.1) == harmonic.resonance(0.1)
    assert a != harmonic.half_power_bandwidth(0.1)
    with pytest.raises(TypeError):
        hash(a)

