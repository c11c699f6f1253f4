"""mechlti.damping: decrement, damping ratio, energy per cycle and equivalent dashpots."""

import inspect

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mechlti import damping


@pytest.mark.parametrize(
    "zeta, delta",  # Eq. 2.26 evaluated to 10 decimals with mpmath
    [(0.01, 0.0628349949), (0.05, 0.3145527023), (0.1, 0.6314838834), (0.2, 1.2825498302),
     (0.5, 3.6275987285)],
)
def test_golden_decrements(zeta, delta):
    assert damping.decrement_from_damping_ratio(zeta) == pytest.approx(delta, abs=5e-11)
    assert damping.damping_ratio_from_decrement(delta) == pytest.approx(zeta, abs=1e-10)


def test_decrement_book_examples():
    # Ex. 2.3.2: second peak 5 % of the first -> delta = 2.9957, zeta = 0.4304
    assert damping.damping_ratio_from_decrement(np.log(20)) == pytest.approx(0.4304, abs=5e-5)
    # Ex. 2.4.2: delta = ln(4.4)/5 -> exact 0.04711, approximate delta/(2 pi) 0.04716 (docs/errata.md)
    d = np.log(4.4) / 5
    assert damping.damping_ratio_from_decrement(d) == pytest.approx(0.04711, abs=5e-6)
    assert damping.damping_ratio_from_decrement(d, approximate=True) == pytest.approx(
        0.04716, abs=5e-6)
    assert damping.decrement_from_damping_ratio(0.1, approximate=True) == pytest.approx(
        0.2 * np.pi, rel=1e-15)


@given(st.floats(0, 1 - 1e-9))
def test_round_trip(zeta):
    back = damping.damping_ratio_from_decrement(damping.decrement_from_damping_ratio(zeta))
    assert back == pytest.approx(zeta, rel=1e-13, abs=1e-300)


def test_broadcasting_and_types():
    z = np.array([[0.0, 0.1], [0.2, 0.3]])
    d = damping.decrement_from_damping_ratio(z)
    assert d.shape == (2, 2)
    assert type(damping.decrement_from_damping_ratio(0.1)) is float
    np.testing.assert_allclose(damping.damping_ratio_from_decrement(d), z, rtol=1e-14)


def test_decrement_bad_input():
    with pytest.raises(ValueError, match=r"damping_ratio must be < 1 for a logarithmic "
                                         r"decrement .* got 1.0"):
        damping.decrement_from_damping_ratio(1.0)
    with pytest.raises(ValueError, match=r"got 1.5"):
        damping.decrement_from_damping_ratio([0.2, 1.5])
    with pytest.raises(ValueError, match=r"decrement must be finite and >= 0; got -0.1"):
        damping.damping_ratio_from_decrement(-0.1)
    with pytest.raises(ValueError, match=r"damping_ratio must be finite and >= 0; got nan"):
        damping.decrement_from_damping_ratio(np.nan)


def test_energy_methods():
    # c = E / (pi w A^2): frequency before amplitude, as everywhere in mechlti.damping
    assert damping.damping_from_energy(np.pi * 2 * 3 * 0.01, 3.0, 0.1) == pytest.approx(2.0)
    alpha = damping.hysteretic_coefficient(0.5, 0.1)
    assert alpha == pytest.approx(50.0, rel=1e-15)
    assert damping.hysteretic_equivalent_damping(alpha, 2.0) == pytest.approx(50 / (2 * np.pi))


def test_energy_per_cycle_round_trip():
    e = damping.energy_per_cycle(2.0, 3.0, 0.1)
    assert e == pytest.approx(0.1884956, abs=5e-8)
    assert damping.damping_from_energy(e, 3.0, 0.1) == pytest.approx(2.0, rel=1e-15)
    # energy per cycle equals the integral of c xdot^2 over one period
    from scipy import integrate

    c, w, m = 2.0, 3.0, 0.1
    val, _ = integrate.quad(lambda t: c * (w * m * np.sin(w * t + 0.3)) ** 2, 0, 2 * np.pi / w)
    assert e == pytest.approx(val, rel=1e-12)
    # hysteretic: E = alpha A^2 -> c = alpha / (pi w)
    assert damping.hysteretic_equivalent_damping(0.6, 3.0) == pytest.approx(0.6 / (3 * np.pi))


def test_coulomb_equivalent_damping():
    # the dashpot with c_eq dissipates 4 mu N A per cycle, like the friction
    c = damping.coulomb_equivalent_damping(2.0, 10.0, 0.05)
    assert damping.energy_per_cycle(c, 10.0, 0.05) == pytest.approx(4 * 2.0 * 0.05, rel=1e-14)


def test_hysteretic_equivalent_damping_value():
    # Section 1.7, Eq. 1.41: c = alpha / (pi w) for alpha = 1000 N/m at 10 rad/s
    assert damping.hysteretic_equivalent_damping(1000.0, 10.0) == pytest.approx(31.830989,
                                                                                abs=5e-7)


def test_frequency_before_amplitude_everywhere():
    for name in damping.__all__:
        obj = getattr(damping, name)
        if not callable(obj) or name == "Regime":
            continue
        params = list(inspect.signature(obj).parameters)
        if "frequency" in params and "amplitude" in params:
            assert params.index("frequency") < params.index("amplitude"), name


@pytest.mark.parametrize("zeta, expected", [
    (0.0, "undamped"), (1e-300, "underdamped"), (0.5, "underdamped"),
    (1.0 - 1e-15, "underdamped"), (1.0 - 2e-16, "critically damped"), (1.0, "critically damped"),
    (1.0 + 4e-16, "critically damped"), (1.0 + 1e-14, "overdamped"), (3.0, "overdamped"),
])
def test_regime(zeta, expected):
    assert damping.regime(zeta) == expected


def test_regime_bad_input():
    with pytest.raises(ValueError, match=r"damping_ratio must be finite and >= 0; got -0.1"):
        damping.regime(-0.1)
    with pytest.raises(ValueError, match=r"damping_ratio must be a scalar"):
        damping.regime([0.1, 0.2])


def test_damping_from_energy_bad_input():
    with pytest.raises(ValueError, match=r"amplitude must be finite and > 0; got 0.0"):
        damping.damping_from_energy(1.0, 1.0, 0.0)
