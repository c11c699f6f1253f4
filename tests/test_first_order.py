"""mechlti.first_order: the first-order system's closed forms (Sections 2.2, 2.4 to 2.7)."""

import control as ct
import numpy as np
import pytest

from mechlti import first_order

DEG = np.pi / 180


def test_golden_unit_responses():
    # Eqs. 2.42b, 2.60c, 2.62 (corrected) evaluated to 10 decimals with mpmath
    assert first_order.impulse_response(0.4, 1) == pytest.approx(0.6703200460, abs=5e-11)
    assert first_order.step_response(0.4, 1) == pytest.approx(0.8241998849, abs=5e-11)
    assert first_order.ramp_response(0.4, 1) == pytest.approx(0.4395002877, abs=5e-11)
    assert first_order.step_response(0.4, 5) == pytest.approx(2.1616617919, abs=5e-11)
    # Eq. 2.62 as extracted, r/a - (1 - e^{-at})/a, would give 10.34 here (docs/errata.md)
    assert first_order.ramp_response(0.4, 5) == pytest.approx(7.0958455202, abs=5e-11)


@pytest.mark.parametrize("a", [0.4, 2.0, -0.3])
def test_against_control(a):
    t = np.linspace(0.0, 6.0, 601)
    G = ct.ss([[-a]], [[1.0]], [[1.0]], [[0.0]])
    np.testing.assert_allclose(first_order.impulse_response(a, t),
                               ct.impulse_response(G, t).outputs, rtol=1e-12, atol=1e-13)
    np.testing.assert_allclose(first_order.step_response(a, t),
                               ct.step_response(G, t).outputs, rtol=1e-12, atol=1e-13)
    np.testing.assert_allclose(first_order.ramp_response(a, t),
                               ct.forced_response(G, t, U=t).outputs, rtol=1e-12, atol=1e-13)
    f = np.cos(2 * t)
    np.testing.assert_allclose(first_order.total_response(a, t, f, 2.0),
                               ct.forced_response(G, t, U=f, X0=2.0).outputs, rtol=1e-12,
                               atol=1e-13)


def test_golden_first_order_total_response():
    x = first_order.total_response(0.7, 3.7, lambda s: np.sin(3 * s) + 0.5, 2.0)
    assert x == pytest.approx(0.7281442, abs=5e-8)


def test_first_order_factors():
    assert first_order.magnification_factor(1.0) == pytest.approx(0.7071068, abs=5e-8)
    assert 20 * np.log10(first_order.magnification_factor(1.0)) == pytest.approx(-3.0103, abs=5e-5)
    assert first_order.magnification_factor(10.0) == pytest.approx(0.0995037, abs=5e-8)
    assert first_order.phase_angle(10.0) / DEG == pytest.approx(-84.2894, abs=5e-5)
    assert first_order.phase_angle(0.1) / DEG == pytest.approx(-5.7106, abs=5e-5)


def test_first_order_harmonic_responses():
    a, w = 0.7, 2.0
    t = np.linspace(0, 8, 801)
    sys = ct.ss([[-a, 0, 0], [0, 0, -w], [0, w, 0]], np.zeros((3, 1)), [[1, 0, 0]], [[0]])
    # x' = -a x + cos(w t): the cascade with an oscillator, as above
    sys_c = ct.ss([[-a, 1, 0], [0, 0, -w], [0, w, 0]], np.zeros((3, 1)), [[1, 0, 0]], [[0]])
    sys_s = ct.ss([[-a, 0, 1], [0, 0, -w], [0, w, 0]], np.zeros((3, 1)), [[1, 0, 0]], [[0]])
    del sys
    xc = ct.initial_response(sys_c, t, X0=[0, 1, 0]).outputs
    xs = ct.initial_response(sys_s, t, X0=[0, 1, 0]).outputs
    np.testing.assert_allclose(first_order.cosine_response(a, w, t), xc, atol=1e-13)
    np.testing.assert_allclose(first_order.sine_response(a, w, t), xs, atol=1e-13)
    steady = first_order.cosine_response(a, w, t, part="steady")
    M = 1 / np.hypot(a, w)
    np.testing.assert_allclose(steady, M * np.cos(w * t - np.arctan(w / a)), atol=1e-15)
    np.testing.assert_allclose(first_order.sine_response(a, w, t, part="transient"),
                               w * np.exp(-a * t) / (a * a + w * w), atol=1e-15)


def test_growing_response_past_the_float_range_is_refused():
    with pytest.raises(ValueError, match=r"the ramp response is outside the float64 range "
                                         r"\(about 1.8e308\) for rate=-2.0, t=1000.0"):
        first_order.ramp_response(-2.0, [1.0, 1000.0])
    with pytest.raises(ValueError, match=r"the impulse response is outside the float64 range"):
        first_order.impulse_response(-1.0, 800.0)
    # a decaying ramp whose t^2 alone would overflow is still t/a - 1/a^2
    assert first_order.ramp_response(2.0, 1e300) == 0.5e300
