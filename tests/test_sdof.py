
"""mechlti.sdof: the closed forms against mpmath, python-control and the book's values.

Error scale. An entry is compared with its 50-digit value v on the scale |v| + E*u, where
E = exp(-(slowest modal rate) * wn * t) is the decay envelope of the response and u its
unit scale (1, 1/wn, 1/wn**2, ...): relative accuracy where the entry is not near one of
its own zeros, absolute accuracy on the envelope near a zero crossing.
"""

import warnings

import mpmath as mp
import mpref
import numpy as np
import pytest
from conftest import slow_rate
from hypothesis import given
from hypothesis import strategies as st
from scipy import integrate, linalg

from mechlti import first_order, sdof

TOL = 1e-12  # the accuracy target against 50-digit mpmath

UNIT = {"impulse": 1, "step": 2, "ramp": 3, "doublet": 0}
FUNC = {
    "impulse": sdof.impulse_response,
    "step": sdof.step_response,
    "ramp": sdof.ramp_response,
    "doublet": sdof.doublet_response,
}

ZETAS_EDGE = [0.0, 1e-8, 0.05, 0.4304, 0.7071, 0.999, 1 - 1e-10, 1 - 1e-14, 1.0, 1 + 1e-14,
              1 + 1e-10, 1 + 1e-6, 1.001, 1.2, 1.999, 2.0, 2.001, 5.0, 20.0, 100.0]
TAUS_EDGE = [0.0, 1e-9, 1e-4, 0.3, 0.999, 1.0, 1.999, 2.0, 2.001, 7.5, 50.0, 199.0, 200.0]
WNS_EDGE = [1e-3, 1.0, 1e4]


def _scaled_error(value, exact, envelope, unit):
    return abs(value - exact) / (abs(exact) + envelope * unit)


# ---------------------------------------------------------------------------------------
# against 50-digit mpmath
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("wn", WNS_EDGE)
@pytest.mark.parametrize("zeta", ZETAS_EDGE)
def test_transition_matrix_matches_mpmath(wn, zeta):
    taus = np.array(TAUS_EDGE)
    t = taus / wn
    got = sdof.transition_matrix(wn, zeta, t)
    env = np.exp(-slow_rate(zeta) * wn * t)
    units = np.array([[1, 1 / wn], [wn, 1]])
    for k, tk in enumerate(t):
        ref = mpref.expm(wn, zeta, tk)
        for i in range(2):
            for j in range(2):
                err = _scaled_error(got[k, i, j], float(ref[i][j]), env[k], units[i, j])
                assert err < TOL, (i, j, tk)


@pytest.mark.parametrize("kind", list(FUNC))
@pytest.mark.parametrize("wn", WNS_EDGE)
@pytest.mark.parametrize("zeta", ZETAS_EDGE)
def test_unit_responses_match_mpmath(kind, wn, zeta):
    t = np.array(TAUS_EDGE) / wn
    got = FUNC[kind](wn, zeta, t)
    env = np.exp(-slow_rate(zeta) * wn * t)
    for k, tk in enumerate(t):
        exact = float(mpref.unit_response(kind, wn, zeta, tk))
        assert _scaled_error(got[k], exact, env[k], wn ** -UNIT[kind]) < TOL, tk


@pytest.mark.parametrize("kind", ["impulse", "step", "ramp"])
@pytest.mark.parametrize("zeta", [0.0, 0.3, 1 - 1e-10, 1.0, 1 + 1e-10, 1.7, 2.5, 100.0])
def test_small_time_is_relatively_accurate(kind, zeta):
    # at small t the responses start as t, t^2/2, t^3/6: they must keep full relative
    # accuracy there (no 1 - cos cancellation), not only accuracy on the envelope
    wn = 3.0
    for tau in [1e-12, 1e-6, 1e-3, 0.05, 0.5]:
        exact = float(mpref.unit_response(kind, wn, zeta, tau / wn))
        assert abs(FUNC[kind](wn, zeta, tau / wn) / exact - 1) < 1e-13


@given(
    zeta=st.one_of(st.floats(0, 100), st.floats(1 - 1e-9, 1 + 1e-9), st.sampled_from([1.0, 2.0])),
    log_wn=st.floats(-3, 4),
    tau=st.floats(0, 200),
)
def test_property_all_outputs_match_mpmath(zeta, log_wn, tau):
    wn = 10.0**log_wn
    t = tau / wn
    env = float(np.exp(-slow_rate(zeta) * wn * t))
    for kind, func in FUNC.items():
        exact = float(mpref.unit_response(kind, wn, zeta, t))
        assert _scaled_error(func(wn, zeta, t), exact, env, wn ** -UNIT[kind]) < TOL, kind
    ref = mpref.expm(wn, zeta, t)
    got = sdof.transition_matrix(wn, zeta, t)
    units = [[1, 1 / wn], [wn, 1]]
    for i in range(2):
        for j in range(2):
            assert _scaled_error(got[i, j], float(ref[i][j]), env, units[i][j]) < TOL


def test_transition_matrix_matches_mpmath_expm_directly():
    # a second, independent reference: mpmath's own matrix exponential
    for wn, zeta, t in [(2.0, 0.3, 1.7), (6.0, 1.0, 0.4), (0.5, 4.0, 9.0), (3.0, 0.0, 2.2)]:
        with mp.workdps(50):
            A = mp.matrix([[0, 1], [-mp.mpf(wn) ** 2, -2 * mp.mpf(zeta) * mp.mpf(wn)]])
            ref = mp.expm(A * mp.mpf(t))
        got = sdof.transition_matrix(wn, zeta, t)
        np.testing.assert_allclose(got, np.array(ref.tolist(), dtype=float), rtol=1e-13, atol=1e-15)


@pytest.mark.parametrize("zeta", [0.0, 0.2, 1.0, 3.0])
def test_transition_matrix_against_scipy_expm(zeta):
    wn = 2.0
    t = np.linspace(-1.5, 4.0, 23)  # e^{At} is defined for negative t too
    got = sdof.transition_matrix(wn, zeta, t)
    A = np.array([[0, 1], [-(wn**2), -2 * zeta * wn]])
    ref = np.array([linalg.expm(A * tk) for tk in t])
    np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-13)


def test_semigroup_property():
    # e^{A(t+s)} = e^{At} e^{As}
    for zeta in [0.0, 0.3, 1.0, 1 + 1e-9, 7.0]:
        a = sdof.transition_matrix(1.3, zeta, 0.7)
        b = sdof.transition_matrix(1.3, zeta, 1.9)
        ab = sdof.transition_matrix(1.3, zeta, 2.6)
        np.testing.assert_allclose(a @ b, ab, rtol=1e-13, atol=1e-15)


# ---------------------------------------------------------------------------------------
# against python-control's numerical responses of the matching StateSpace
# ---------------------------------------------------------------------------------------

ZETAS_CT = [0.0, 0.05, 0.5, 1 - 1e-10, 1.0, 1 + 1e-10, 1.5, 3.0, 20.0]


@pytest.fixture(scope="module")
def ct():
    import control

    return control


def _ss(ct, wn, zeta):
    from mechlti import SecondOrderSystem

    return SecondOrderSystem.from_natural_frequency(wn, zeta).ss(
        ["displacement", "velocity"], normalized=True
    )


@pytest.mark.parametrize("zeta", ZETAS_CT)
def test_against_control_impulse_step_initial(ct, zeta):
    wn, t = 2.0, np.linspace(0.0, 10.0, 1001)
    sys = _ss(ct, wn, zeta)
    imp = ct.impulse_response(sys, t).outputs[:, 0]
    np.testing.assert_allclose(sdof.impulse_response(wn, zeta, t), imp[0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(sdof.doublet_response(wn, zeta, t), imp[1], rtol=0, atol=1e-12)
    stp = ct.step_response(sys, t).outputs[:, 0]
    np.testing.assert_allclose(sdof.step_response(wn, zeta, t), stp[0], rtol=0, atol=1e-12)
    ini = ct.initial_response(sys, t, X0=[0.3, -1.2]).outputs
    np.testing.assert_allclose(sdof.free_response(wn, zeta, t, 0.3, -1.2), ini[0], atol=1e-12)
    np.testing.assert_allclose(
        sdof.free_response(wn, zeta, t, 0.3, -1.2, derivative=1), ini[1], atol=1e-12
    )


@pytest.mark.parametrize("zeta", ZETAS_CT)
def test_against_control_forced(ct, zeta):
    # python-control interpolates the input linearly between samples, as mechlti's
    # sampled convolution does, so both are exact for a ramp and agree for any samples
    wn, t = 2.0, np.linspace(0.0, 10.0, 1001)
    sys = _ss(ct, wn, zeta)
    ramp = ct.forced_response(sys, t, U=t).outputs[0]
    np.testing.assert_allclose(sdof.ramp_response(wn, zeta, t), ramp, rtol=0, atol=1e-12)
    f = np.sin(3 * t) + 0.5
    res = ct.forced_response(sys, t, U=f, X0=[0.3, -1.2]).outputs
    np.testing.assert_allclose(sdof.total_response(wn, zeta, t, f, 0.3, -1.2), res[0], atol=1e-12)
    np.testing.assert_allclose(
        sdof.total_response(wn, zeta, t, f, 0.3, -1.2, derivative=1), res[1], atol=1e-12
    )
    np.testing.assert_allclose(sdof.zero_state_response(wn, zeta, t, f), ct.forced_response(
        sys, t, U=f).outputs[0], atol=1e-12)


# ---------------------------------------------------------------------------------------
# golden values (the closed forms evaluated with 50-digit mpmath and checked against
# scipy.linalg.expm and python-control; 10 decimals -> atol 5e-11)
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "zeta, expected",
    [
        (0.0, [[-0.4161468365, 0.4546487134], [-1.8185948537, -0.4161468365]]),
        (0.5, [[0.1505743651, 0.2096398148], [-0.8385592593, -0.2687052645]]),
        (1.0, [[0.4060058497, 0.1353352832], [-0.5413411329, -0.1353352832]]),
        (2.0, [[0.6303600223, 0.0843754218], [-0.3375016873, -0.0446433524]]),
    ],
)
def test_golden_transition_matrix(zeta, expected):
    np.testing.assert_allclose(sdof.transition_matrix(2.0, zeta, 1.0), expected, atol=5e-11)


def test_golden_unit_responses_underdamped():
    t = np.array([0.5, 1.0, 2.0])
    np.testing.assert_allclose(sdof.impulse_response(2, 0.5, t),
                               [0.2667535976, 0.2096398148, -0.0247649399], atol=5e-11)
    np.testing.assert_allclose(sdof.step_response(2, 0.5, t),
                               [0.0850749617, 0.2123564087, 0.2882806921], atol=5e-11)
    np.testing.assert_allclose(sdof.ramp_response(2, 0.5, t),
                               [0.0157741198, 0.0914118419, 0.3620508889], atol=5e-11)
    np.testing.assert_allclose(sdof.doublet_response(2, 0.5, t),
                               [0.1261929583, -0.2687052645, -0.1035928887], atol=5e-11)


def test_doublet_is_not_the_book_form():
    # Eq. 2.76a as printed equals [e^{At}]_11 (0.6597 at t = 0.5); the corrected doublet
    # response is the derivative of the impulse response (docs/errata.md, Eq. 2.76a)
    wn, zeta, t = 2.0, 0.5, 0.5
    printed = sdof.transition_matrix(wn, zeta, t)[0, 0]
    assert printed == pytest.approx(0.6597, abs=5e-5)
    assert abs(sdof.doublet_response(wn, zeta, t) - printed) > 0.5
    # xdot(0+) = -2 zeta wn, from integrating Eq. 2.73 over [0-, 0+]
    h = 1e-7
    slope = (sdof.doublet_response(wn, zeta, h) - 1.0) / h
    assert slope == pytest.approx(-2 * zeta * wn, rel=1e-5)


def test_golden_critical_overdamped_undamped():
    assert sdof.impulse_response(2, 1, 1) == pytest.approx(0.1353352832, abs=5e-11)
    assert sdof.step_response(2, 1, 1) == pytest.approx(0.1484985376, abs=5e-11)
    # Eq. 2.82 as printed gives 0 here (docs/errata.md); the corrected form gives 0.0677
    assert sdof.ramp_response(2, 1, 1) == pytest.approx(0.0676676416, abs=5e-11)
    assert sdof.ramp_response(2, 1, 2) == pytest.approx(0.2637367292, abs=5e-11)
    assert sdof.doublet_response(2, 1, 1) == pytest.approx(-0.1353352832, abs=5e-11)
    assert sdof.impulse_response(2, 2, 1) == pytest.approx(0.0843754218, abs=5e-11)
    assert sdof.step_response(2, 2, 1) == pytest.approx(0.0924099944, abs=5e-11)
    assert sdof.ramp_response(2, 2, 1) == pytest.approx(0.0440861557, abs=5e-11)
    assert sdof.doublet_response(2, 2, 1) == pytest.approx(-0.0446433524, abs=5e-11)
    assert sdof.impulse_response(2.5, 0, 1) == pytest.approx(0.2393888576, abs=5e-11)
    assert sdof.step_response(2.5, 0, 1) == pytest.approx(0.2881829785, abs=5e-11)
    assert sdof.ramp_response(2.5, 0, 1) == pytest.approx(0.1216977828, abs=5e-11)
    assert sdof.doublet_response(2.5, 0, 1) == pytest.approx(-0.8011436155, abs=5e-11)


@pytest.mark.parametrize("zeta, expected", [(0.2, 0.2527647), (1.0, 0.1457732), (2.5, 0.1457166)])
def test_golden_total_response_callable(zeta, expected):
    # f = sin 3t + 0.5, x0 = 0.3, v0 = -1.2, wn = 2, at t = 3.7 (7 decimals)
    x = sdof.total_response(2.0, zeta, 3.7, lambda s: np.sin(3 * s) + 0.5, 0.3, -1.2)
    assert x == pytest.approx(expected, abs=5e-8)


def test_callable_total_response_matches_exact_solution():
    # f = sin(3t): the exact response by the 50-digit Laplace route (partial fractions
    # of 3/((s^2 + 9)(s^2 + 2 zeta wn s + wn^2)) through mpmath.invertlaplace)
    wn, zeta, t = 2.0, 0.2, 2.9
    with mp.workdps(30):
        ref = mp.invertlaplace(
            lambda s: 3 / ((s * s + 9) * (s * s + 2 * zeta * wn * s + wn * wn)), t, method="talbot"
        )
    x = sdof.zero_state_response(wn, zeta, t, lambda s: np.sin(3 * s))
    assert x == pytest.approx(float(ref), abs=1e-11)
    v = sdof.zero_state_response(wn, zeta, t, lambda s: np.sin(3 * s), derivative=1)
    with mp.workdps(30):
        vref = mp.invertlaplace(
            lambda s: 3 * s / ((s * s + 9) * (s * s + 2 * zeta * wn * s + wn * wn)), t,
            method="talbot")
    assert v == pytest.approx(float(vref), abs=1e-11)


# ---------------------------------------------------------------------------------------
# identities (Eqs. 2.2, 2.3) and structure
# ---------------------------------------------------------------------------------------


@given(zeta=st.floats(0, 6), t=st.floats(0.01, 8))
def test_step_is_integral_of_impulse_and_ramp_of_step(zeta, t):
    wn = 1.7
    si, _ = integrate.quad(lambda s: sdof.impulse_response(wn, zeta, s), 0, t, epsabs=1e-13,
                           epsrel=1e-11, limit=200)
    assert sdof.step_response(wn, zeta, t) == pytest.approx(si, rel=1e-10, abs=1e-12)
    ri, _ = integrate.quad(lambda s: sdof.step_response(wn, zeta, s), 0, t, epsabs=1e-13,
                           epsrel=1e-11, limit=200)
    assert sdof.ramp_response(wn, zeta, t) == pytest.approx(ri, rel=1e-10, abs=1e-12)


@given(zeta=st.floats(0, 6), t=st.floats(0.01, 8))
def test_doublet_is_derivative_of_impulse(zeta, t):
    wn, h = 1.7, 1e-5
    d = (sdof.impulse_response(wn, zeta, t + h) - sdof.impulse_response(wn, zeta, t - h)) / (2 * h)
    assert sdof.doublet_response(wn, zeta, t) == pytest.approx(d, abs=1e-8)


def test_transition_matrix_structure():
    # [e^{At}]_12 = impulse, [e^{At}]_22 = doublet, [e^{At}]_21 = -wn^2 impulse
    wn, t = 3.0, np.linspace(0, 4, 9)
    for zeta in [0.0, 0.4, 1.0, 2.0, 30.0]:
        phi = sdof.transition_matrix(wn, zeta, t)
        np.testing.assert_array_equal(phi[:, 0, 1], sdof.impulse_response(wn, zeta, t))
        np.testing.assert_allclose(phi[:, 1, 1], sdof.doublet_response(wn, zeta, t), rtol=0,
                                   atol=1e-15)
        np.testing.assert_allclose(phi[:, 1, 0], -(wn**2) * phi[:, 0, 1], rtol=1e-15)


def test_continuous_across_critical_damping():
    wn, t = 2.0, np.linspace(0, 20, 201)
    for func in FUNC.values():
        at1 = func(wn, 1.0, t)
        for dz in (1e-10, -1e-10, 1e-14, -1e-14):
            # the responses are smooth in zeta: a change dz moves them by O(dz)
            np.testing.assert_allclose(func(wn, 1.0 + dz, t), at1, rtol=0, atol=10 * abs(dz))


def test_causal_and_initial_values():
    t = np.array([-2.0, -1e-300, 0.0])
    for zeta in [0.0, 0.5, 1.0, 3.0]:
        np.testing.assert_array_equal(sdof.impulse_response(2, zeta, t), [0, 0, 0])
        np.testing.assert_array_equal(sdof.step_response(2, zeta, t), [0, 0, 0])
        np.testing.assert_array_equal(sdof.ramp_response(2, zeta, t), [0, 0, 0])
        # the modal form (zeta >= 2) reaches 1 at t = 0 to one rounding unit
        np.testing.assert_allclose(sdof.doublet_response(2, zeta, t), [0, 0, 1], rtol=0,
                                   atol=2.3e-16)
        np.testing.assert_array_equal(sdof.free_response(2, zeta, t, 0.5, 1.0), [0, 0, 0.5])
        np.testing.assert_allclose(sdof.free_response(2, zeta, t, 0.5, 1.0, derivative=1),
                                   [0, 0, 1.0], rtol=0, atol=2.3e-16)
    np.testing.assert_array_equal(first_order.impulse_response(0.5, t), [0, 0, 1])
    np.testing.assert_array_equal(first_order.step_response(0.5, t), [0, 0, 0])
    np.testing.assert_array_equal(sdof.transition_matrix(2.0, 0.3, 0.0), np.eye(2))


def test_no_overflow_for_heavy_damping_and_long_times():
    # zeta = 1e3, tau = 1e5: cosh(rho tau) alone would overflow
    wn, zeta, t = 1.0, 1e3, 1e5
    phi = sdof.transition_matrix(wn, zeta, t)
    assert np.all(np.isfinite(phi))
    slow = 1 / (zeta + np.sqrt(zeta**2 - 1))
    # only the slow mode survives: x -> e^{-slow t} (fast/(2 rho)) x0
    assert phi[0, 0] == pytest.approx(np.exp(-slow * t) * (zeta + np.sqrt(zeta**2 - 1)) /
                                      (2 * np.sqrt(zeta**2 - 1)), rel=1e-12)
    for func in FUNC.values():
        assert np.isfinite(func(wn, zeta, t))


def test_first_order_edge_rates():
    t = np.array([0.0, 1e-8, 1.0, 5.0])
    np.testing.assert_allclose(first_order.step_response(0.0, t), t, rtol=1e-15)
    np.testing.assert_allclose(first_order.ramp_response(0.0, t), t * t / 2, rtol=1e-15)
    # tiny a t keeps full relative accuracy
    a = 1e-9
    assert first_order.step_response(a, 2.0) == pytest.approx(
        float(-mp.expm1(-mp.mpf(a) * 2) / a), rel=1e-15)
    with mp.workdps(40):
        ref = (mp.mpf(2) * a - 1 + mp.exp(-mp.mpf(a) * 2)) / mp.mpf(a) ** 2
    assert first_order.ramp_response(a, 2.0) == pytest.approx(float(ref), rel=1e-14)
    # unstable: grows
    assert first_order.free_response(-0.5, 2.0, 1.0) == pytest.approx(np.e, rel=1e-15)


# ---------------------------------------------------------------------------------------
# broadcasting and return types
# ---------------------------------------------------------------------------------------


def test_scalar_in_float_out():
    for func in FUNC.values():
        assert type(func(2.0, 0.5, 1.0)) is float
    assert type(sdof.free_response(2, 0.5, 1, 1, 0)) is float
    assert type(first_order.step_response(1, 1)) is float
    assert type(first_order.free_response(1, 1, 1)) is float
    assert type(sdof.pulse_response(2, 0.5, 1.0, 0.3)) is float
    assert sdof.transition_matrix(2, 0.5, 1).shape == (2, 2)


def test_broadcasting_shapes():
    wn = np.array([1.0, 2.0, 3.0])[:, None]
    zeta = np.array([0.0, 0.5, 1.0, 2.0])
    out = sdof.step_response(wn, zeta, 0.7)
    assert out.shape == (3, 4)
    for i in range(3):
        for j in range(4):
            assert out[i, j] == sdof.step_response(float(wn[i, 0]), float(zeta[j]), 0.7)
    assert sdof.transition_matrix(wn, zeta, np.ones((5, 1, 1))).shape == (5, 3, 4, 2, 2)
    assert sdof.free_response(2.0, zeta, 1.0, [[1.0], [2.0]], 0.0).shape == (2, 4)


# ---------------------------------------------------------------------------------------
# pulses, shifted steps, sampled convolution
# ---------------------------------------------------------------------------------------


def test_thruster_pulse_golden():
    # Ex. 2.5.1 with the parameters (zeta 0.1, wn 2 pi, T 0.3 s, F0/m 1):
    # peak displacement 0.0353613 (7 digits)
    t = np.linspace(0, 3, 30001)
    x = sdof.pulse_response(2 * np.pi, 0.1, t, 0.3)
    assert x.max() == pytest.approx(0.0353613, abs=5e-8)


@pytest.mark.parametrize("zeta", [0.0, 0.1, 1.0, 2.5])
def test_pulse_equals_shifted_steps_and_mpmath(zeta):
    wn, T, F = 2 * np.pi, 0.3, 2.5
    t = np.array([-0.1, 0.0, 0.1, 0.3, 0.31, 1.0, 2.7])
    x = sdof.pulse_response(wn, zeta, t, T, F)
    y = sdof.shifted_steps_response(wn, zeta, t, [0.0, T], [F, -F])
    np.testing.assert_allclose(x, y, rtol=1e-13, atol=1e-16)
    for tk, xk in zip(t, x, strict=True):
        exact = F * (mpref.unit_response("step", wn, zeta, tk) -
                     mpref.unit_response("step", wn, zeta, tk - T))
        assert xk == pytest.approx(float(exact), rel=1e-12, abs=1e-17)


def test_pulse_late_time_keeps_relative_accuracy():
    # long after the pulse the response decays like e^{-zeta wn t}; the difference of two
    # step responses would lose it all, the propagated state does not
    wn, zeta, T, t = 2.0, 0.5, 0.3, 30.0
    exact = float(mpref.unit_response("step", wn, zeta, t) -
                  mpref.unit_response("step", wn, zeta, t - T))
    assert abs(exact) < 1e-12
    assert sdof.pulse_response(wn, zeta, t, T) == pytest.approx(exact, rel=1e-11)


def test_sampled_inputs_are_exact_for_piecewise_linear():
    t = np.linspace(0, 6, 601)
    for zeta in [0.0, 0.3, 1.0, 4.0]:
        np.testing.assert_allclose(sdof.zero_state_response(2, zeta, t, np.ones_like(t)),
                                   sdof.step_response(2, zeta, t), rtol=0, atol=1e-14)
        np.testing.assert_allclose(sdof.zero_state_response(2, zeta, t, 3 * t),
                                   3 * sdof.ramp_response(2, zeta, t), rtol=0, atol=1e-13)
        np.testing.assert_allclose(
            sdof.zero_state_response(2, zeta, t, np.ones_like(t), derivative=1),
            sdof.impulse_response(2, zeta, t), rtol=0, atol=1e-14)
        np.testing.assert_allclose(sdof.total_response(2, zeta, t, np.zeros_like(t), 0.4, -0.2),
                                   sdof.free_response(2, zeta, t, 0.4, -0.2), atol=1e-14)
    # non-uniform grid
    tn = np.sort(np.concatenate([[0.0], np.random.default_rng(0).uniform(0, 6, 300)]))
    np.testing.assert_allclose(sdof.zero_state_response(2, 0.3, tn, tn),
                               sdof.ramp_response(2, 0.3, tn), rtol=0, atol=1e-13)
    np.testing.assert_allclose(first_order.zero_state_response(0.4, tn, np.ones_like(tn)),
                               first_order.step_response(0.4, tn), rtol=1e-13)


def test_sampled_convolution_converges_to_callable():
    f = lambda s: np.exp(-s) * np.sin(4 * s)  # noqa: E731
    exact = sdof.zero_state_response(2.0, 0.1, 3.0, f)
    errs = []
    for n in (101, 201, 401):
        t = np.linspace(0, 3, n)
        errs.append(abs(sdof.zero_state_response(2.0, 0.1, t, f(t))[-1] - exact))
    # linear interpolation of the input: second-order convergence
    assert errs[0] / errs[1] == pytest.approx(4, rel=0.1)
    assert errs[1] / errs[2] == pytest.approx(4, rel=0.1)


# ---------------------------------------------------------------------------------------
# step metrics
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("zeta", [0.1, 0.4304, 0.7, 1.0, 2.0])
def test_step_metrics_against_control_step_info(ct, zeta):
    wn = 3.0
    m = sdof.step_metrics(wn, zeta)
    T = np.linspace(0, 40, 400001)
    info = ct.step_info(ct.tf([1], [1, 2 * zeta * wn, wn**2]), T=T)
    dt = T[1]
    assert m.rise_time == pytest.approx(info["RiseTime"], abs=2 * dt)
    assert m.settling_time == pytest.approx(info["SettlingTime"], abs=2 * dt)
    assert m.overshoot == pytest.approx(info["Overshoot"], abs=1e-6)
    if zeta < 1:
        assert m.peak_time == pytest.approx(info["PeakTime"], abs=2 * dt)
        beta = np.sqrt(1 - zeta**2)
        assert m.overshoot == pytest.approx(100 * np.exp(-zeta * np.pi / beta), rel=1e-14)
    else:
        assert m.peak_time == np.inf
    assert m.final_value == pytest.approx(1 / wn**2)


def test_step_metrics_undamped():
    m = sdof.step_metrics(1.0, 0.0)
    assert m.overshoot == pytest.approx(100.0)
    assert m.settling_time == np.inf
    assert m.peak_time == pytest.approx(np.pi)


# ---------------------------------------------------------------------------------------
# bad input
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "args, exc, match",
    [
        ((-1.0, 0.5, 1.0), ValueError, r"natural_frequency must be finite and > 0; got -1.0"),
        ((0.0, 0.5, 1.0), ValueError, r"natural_frequency must be finite and > 0; got 0.0"),
        ((1.0, -0.2, 1.0), ValueError, r"damping_ratio must be finite and >= 0; got -0.2"),
        ((1.0, np.nan, 1.0), ValueError, r"damping_ratio must be finite and >= 0; got nan"),
        ((1.0, 0.5, np.inf), ValueError, r"t must be finite; got inf"),
        ((1.0, 0.5, [0.0, np.nan]), ValueError, r"t must be finite; got nan at index 1"),
        ((1.0, 0.5, "soon"), TypeError, r"t must be a real number or array of real numbers"),
        ((1.0, 0.5, 1j), TypeError, r"t must be real; got complex value 1j"),
        (([1.0, 2.0], 0.5, [1.0, 2.0, 3.0]), ValueError,
         r"arguments cannot be broadcast together: natural_frequency \(2,\), damping_ratio "
         r"\(\), t \(3,\)"),
    ],
)
def test_bad_input_messages(args, exc, match):
    for func in (sdof.step_response, sdof.transition_matrix):
        with pytest.raises(exc, match=match):
            func(*args)


def test_bad_sampled_inputs():
    t = np.linspace(0, 1, 5)
    with pytest.raises(ValueError, match=r"f must have one sample per time in t: expected "
                                         r"shape \(5,\), got \(4,\)"):
        sdof.zero_state_response(1.0, 0.1, t, np.ones(4))
    with pytest.raises(ValueError, match=r"t must start at 0 for a sampled input .* got "
                                         r"t\[0\] = 0.5"):
        sdof.zero_state_response(1.0, 0.1, t + 0.5, np.ones(5))
    with pytest.raises(ValueError, match=r"t must be strictly increasing; got t\[2\] = 0.5 "
                                         r"and t\[3\] = 0.5"):
        sdof.zero_state_response(1.0, 0.1, [0, 0.25, 0.5, 0.5, 1.0], np.ones(5))
    with pytest.raises(ValueError, match=r"f must be finite; got nan at index 2"):
        sdof.total_response(1.0, 0.1, t, [0, 1, np.nan, 1, 1], 0, 0)
    with pytest.raises(ValueError, match=r"natural_frequency must be a scalar; got array"):
        sdof.zero_state_response([1.0, 2.0], 0.1, t, np.ones(5))
    with pytest.raises(ValueError, match=r"derivative must be 0 \(displacement\) or 1 "
                                         r"\(velocity\); got 2"):
        sdof.free_response(1.0, 0.1, t, 1, 0, derivative=2)
    with pytest.raises(ValueError, match=r"duration must be finite and > 0; got 0.0"):
        sdof.pulse_response(1.0, 0.1, t, 0.0)
    with pytest.raises(ValueError, match=r"step_times and step_heights must be 1-D and of one "
                                         r"length; got shapes \(2,\) and \(1,\)"):
        sdof.shifted_steps_response(1.0, 0.1, t, [0, 1], [1])
    with pytest.raises(ValueError, match=r"settling_band must be in \(0, 1\); got 1.5"):
        sdof.step_metrics(1.0, 0.1, settling_band=1.5)
    with pytest.raises(ValueError, match=r"f must return finite values; got nan at t = 0.5"):
        sdof.zero_state_response(1.0, 0.1, 1.0, lambda s: np.nan)


@pytest.mark.parametrize("zeta", [0.5, 2.0, 1e3])
def test_ramp_long_after_the_start_is_its_asymptote(zeta):
    """Past e^-1000 of the slowest mode the ramp response is t/wn^2 - 2 zeta/wn^3 (Eq. 2.83a's
    limit) in every digit, and a time whose square overflows still gives that number."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for t in (1e7, 5e154, 1e300):
            assert sdof.ramp_response(1.0, zeta, t) == t - 2.0 * zeta
            assert sdof.step_response(1.0, zeta, t) == 1.0


@pytest.mark.parametrize("zeta, tau", [(1e10, 3e10), (1e150, 2e150), (1e300, 1e300)])
def test_ramp_of_a_heavily_overdamped_system(zeta, tau):
    """Eq. 2.83a's modal form at huge zeta and t, where t^2 alone overflows: against the
    residues of 1/(s^2 (s - l1)(s - l2)) in 50 digits, l1 l2 = 1."""
    mp.mp.dps = 50
    z, t = mp.mpf(zeta), mp.mpf(tau)
    rho = mp.sqrt(z * z - 1)
    l1, l2 = -1 / (z + rho), -z - rho
    ref = t + (l1 + l2) + mp.exp(l1 * t) / (l1**2 * (l1 - l2)) + mp.exp(l2 * t) / (l2**2 * (l2 - l1))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        got = sdof.ramp_response(1.0, zeta, tau)
    assert abs(got - ref) <= 1e-13 * abs(ref)
