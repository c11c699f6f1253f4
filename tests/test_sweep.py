"""The rule for bad input, swept with hypothesis over the argument spaces of public calls.

Each call either returns numbers that are not NaN (infinity only where the exact answer is
infinite, as at an undamped resonance), or raises ValueError/TypeError whose message names
one of the call's parameters, or warns with mechlti.MechltiWarning. The arguments range
over extreme magnitudes (1e-300 to 1e300, both signs, zero), NaN and infinity, None,
strings, and short lists of such numbers.

"""

import inspect
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mechlti import (
    FirstOrderSystem,
    MechltiWarning,
    SecondOrderSystem,
    damping,
    elements,
    first_order,
    harmonic,
    instruments,
    sdof,
    shock,
)

CALLS = 0

finite = st.one_of(st.floats(min_value=-1e300, max_value=1e300, allow_nan=False),
                   st.sampled_from([0.0, 1e-300, 1e300, -1e-300, 1.0, 0.5, 2.0]))
anything = st.one_of(
    finite,
    st.sampled_from([np.nan, np.inf, -np.inf, None, "1.0", "x", [], True]),
    st.lists(finite, min_size=1, max_size=3),
)

SWEPT = [
    sdof.transition_matrix, sdof.free_response, sdof.impulse_response, sdof.step_response,
    sdof.ramp_response, sdof.doublet_response, sdof.pulse_response,
    first_order.free_response, first_order.impulse_response, first_order.step_response,
    first_order.ramp_response, first_order.magnification_factor, first_order.phase_angle,
    harmonic.magnification_factor, harmonic.phase_angle, harmonic.transmissibility,
    harmonic.transmissibility_phase, harmonic.cosine_response, harmonic.sine_response,
    damping.decrement_from_damping_ratio, damping.damping_ratio_from_decrement,
    damping.energy_per_cycle, damping.damping_from_energy, damping.hysteretic_coefficient,
    damping.hysteretic_equivalent_damping, damping.coulomb_equivalent_damping, damping.regime,
    elements.axial_stiffness, elements.cantilever_stiffness, elements.torsional_stiffness,
    elements.circular_shaft_stiffness, elements.in_series, elements.in_parallel,
    shock.miles_rms, shock.peak_factor, SecondOrderSystem, FirstOrderSystem,
    SecondOrderSystem.from_natural_frequency, shock.HalfSine, shock.Rectangular,
    instruments.design_accelerometer, instruments.design_seismograph,
    instruments.design_isolator,
]


def _numbers(result):
    """The numeric content of a result: arrays, floats, or the properties of an object."""
    if isinstance(result, (SecondOrderSystem,)):
        return [result.natural_frequency, result.damping_ratio]
    if isinstance(result, FirstOrderSystem):
        return [result.rate, result.input_gain]
    if isinstance(result, shock.Pulse):
        return [result.amplitude, result.duration]
    if hasattr(result, "to_dict"):
        out = []
        for v in result.to_dict().values():
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                out.append(v)
            elif isinstance(v, dict):
                out += [x for x in v.values() if isinstance(x, (int, float))]
        return out
    if isinstance(result, str):
        return []
    return list(np.ravel(np.asarray(result, dtype=float)))


def _clean(value) -> bool:
    """A finite real number, or a list of them (the valid kind of input)."""
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return False
    if isinstance(value, list):
        return all(_clean(v) for v in value)  # an empty list broadcasts to an empty result
    return np.isfinite(value)


def _check(func, args):
    global CALLS
    CALLS += 1
    params = list(inspect.signature(func).parameters)
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)  # no silent overflow or 0/0
        warnings.simplefilter("ignore", MechltiWarning)  # warned: the rule is met
        try:
            result = func(*args)
        except (ValueError, TypeError) as exc:
            text = str(exc)
            assert any(p in text for p in params), (func.__qualname__, args, text)
            return
    assert all(_clean(a) for a in args), (func.__qualname__, args, "accepted bad input")
    values = np.asarray(_numbers(result), dtype=float)
    assert not np.any(np.isnan(values)), (func.__qualname__, args, result)


@pytest.mark.parametrize("func", SWEPT, ids=lambda f: f.__qualname__)
@settings(max_examples=80, suppress_health_check=[HealthCheck.too_slow], deadline=None)
@given(data=st.data())
def test_every_call_returns_numbers_or_says_why_not(func, data):
    n = len([p for p in inspect.signature(func).parameters.values()
             if p.default is inspect.Parameter.empty and p.kind in (p.POSITIONAL_ONLY,
                                                                    p.POSITIONAL_OR_KEYWORD)])
    args = [data.draw(anything, label=f"arg{i}") for i in range(n)]
    _check(func, args)


def test_the_sweep_ran():
    # the parametrised sweep above ran before this test (pytest keeps file order)
    assert CALLS >= 40 * len(SWEPT)
