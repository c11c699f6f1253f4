"""mechlti.harmonic: magnification, phase, transmissibility and total harmonic responses.

Reference values are the closed forms of Section 2.7 (Eqs. 2.160, 2.168, 2.178) evaluated
by hand to 7 or 8 significant digits and checked against an ODE solution, hence the
tolerances below.
"""

import warnings

import control as ct
import mpmath as mp
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from mechlti import SecondOrderSystem, harmonic, instruments, sdof

DEG = np.pi / 180


@pytest.mark.parametrize(
    "zeta, r, mu, phi, muF, psi, muV, phiV, muY, phiY",
    [
        (0.1, 0.5, 1.3216372, -7.59464, 1.3282289, -1.88405, 0.6608186, 82.40536, 0.3304093,
         172.40536),
        (0.1, 1.0, 5.0, -90.0, 5.0990195, -78.69007, 5.0, 0.0, 5.0, 90.0),
        (0.1, 2.0, 0.3304093, -172.40536, 0.3558617, -150.60395, 0.6608186, -82.40536,
         1.3216372, 7.59464),
        (0.5, 1.0, 1.0, -90.0, 1.4142136, -45.0, 1.0, 0.0, 1.0, 90.0),
        (0.5, 2.0, 0.2773501, -146.30993, 0.6201737, -82.87498, 0.5547002, -56.30993, 1.1094004,
         33.69007),
    ],
)
def test_reference_table(zeta, r, mu, phi, muF, psi, muV, phiV, muY, phiY):
    assert harmonic.magnification_factor(r, zeta) == pytest.approx(mu, abs=5e-8)
    assert harmonic.phase_angle(r, zeta) / DEG == pytest.approx(phi, abs=5e-6)
    assert harmonic.transmissibility(r, zeta) == pytest.approx(muF, abs=5e-8)
    assert harmonic.transmissibility_phase(r, zeta) / DEG == pytest.approx(psi, abs=5e-6)
    vm = instruments.VelocityMeter(3.0, zeta)
    assert vm.magnification(r) == pytest.approx(muV, abs=5e-8)
    assert vm.phase(r) / DEG == pytest.approx(phiV, abs=5e-6)
    sg = instruments.Seismograph(3.0, zeta)
    assert sg.magnification(r) == pytest.approx(muY, abs=5e-8)
    assert sg.phase(r) / DEG == pytest.approx(phiY, abs=5e-6)
    assert instruments.Accelerometer(3.0, zeta).magnification(r) == pytest.approx(mu, abs=5e-8)


# ---------------------------------------------------------------------------------------
# against python-control's frequency response of the matching transfer functions
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("zeta", [0.0, 0.01, 0.2, 1 / np.sqrt(2), 1.0, 3.0])
def test_against_control_frequency_response(zeta):
    wn = 7.0
    r = np.logspace(-2, 2, 400)
    r = r[np.abs(r - 1) > 1e-9] if zeta == 0 else r  # undamped: skip the pole itself
    s = SecondOrderSystem.from_natural_frequency(wn, zeta, mass=2.0)
    g = ct.frequency_response(s.tf(normalized=True), r * wn)
    mag = np.abs(g.complex) * wn**2
    np.testing.assert_allclose(harmonic.magnification_factor(r, zeta), mag, rtol=1e-12)
    t = ct.frequency_response(s.transmissibility_tf(), r * wn)
    np.testing.assert_allclose(harmonic.transmissibility(r, zeta), np.abs(t.complex), rtol=1e-12)
    if zeta > 0:  # undamped phase is -pi above resonance, where angle() returns +pi
        np.testing.assert_allclose(harmonic.phase_angle(r, zeta), np.angle(g.complex),
                                   rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(harmonic.transmissibility_phase(r, zeta),
                                   np.angle(t.complex), rtol=1e-12, atol=1e-14)
    for inst in (instruments.Accelerometer(wn, zeta), instruments.Seismograph(wn, zeta)):
        resp = ct.frequency_response(inst.tf(), r * wn).complex
        scale = inst.nominal_gain
        np.testing.assert_allclose(inst.magnification(r), np.abs(resp) / scale, rtol=1e-12)
    if zeta > 0:
        vm = instruments.VelocityMeter(wn, zeta)
        resp = ct.frequency_response(vm.tf(), r * wn).complex
        np.testing.assert_allclose(vm.magnification(r) * 2 * zeta,
                                   np.abs(resp) / vm.nominal_gain, rtol=1e-12)
        np.testing.assert_allclose(vm.phase(r), np.angle(resp), rtol=1e-12, atol=1e-14)


def test_transmissibility_tf_names_and_bode():
    s = SecondOrderSystem(1.0, 0.6, 9.0)
    g = s.transmissibility_tf()
    assert g.input_labels == ["F"] and g.output_labels == ["F_T"]
    h = s.transmissibility_tf("motion")
    assert h.input_labels == ["y"] and h.output_labels == ["x"]
    resp = ct.frequency_response(g, [3.0 * np.sqrt(2)])
    assert abs(resp.complex[0]) == pytest.approx(1.0, rel=1e-14)
    assert s.transmissibility(np.sqrt(2)) == pytest.approx(1.0, rel=1e-14)
    assert s.magnification_factor(1.0) == pytest.approx(1 / (2 * s.damping_ratio), rel=1e-14)
    assert s.phase_angle(1.0) == pytest.approx(-np.pi / 2)
    assert s.frequency_ratio(6.0) == pytest.approx(2.0)
    with pytest.raises(ValueError, match=r"kind must be 'force' or 'motion'; got 'heat'"):
        s.transmissibility_tf("heat")


# ---------------------------------------------------------------------------------------
# identities (hypothesis), edges
# ---------------------------------------------------------------------------------------


@given(zeta=st.floats(0, 50))
def test_transmissibility_is_one_at_root_two(zeta):
    assert harmonic.transmissibility(np.sqrt(2.0), zeta) == pytest.approx(1.0, rel=1e-14)


@given(zeta=st.floats(1e-6, 50))
def test_magnification_at_resonance(zeta):
    assert harmonic.magnification_factor(1.0, zeta) == pytest.approx(1 / (2 * zeta), rel=1e-14)
    assert harmonic.phase_angle(1.0, zeta) == pytest.approx(-np.pi / 2, rel=1e-15)


@given(zeta=st.floats(0, 20), r=st.floats(1e-3, 1e3))
def test_seismograph_mirrors_accelerometer(zeta, r):
    a = instruments.Accelerometer(1.0, zeta)
    s = instruments.Seismograph(1.0, zeta)
    if zeta == 0 and abs(r - 1) < 1e-6:
        return
    assert s.magnification(r) == pytest.approx(a.magnification(1 / r), rel=1e-12)
    assert s.phase(r) == pytest.approx(-a.phase(1 / r), rel=1e-12, abs=1e-15)


def test_undamped_edges():
    assert harmonic.magnification_factor(1.0, 0.0) == np.inf
    assert harmonic.phase_angle(0.5, 0.0) == 0.0
    assert harmonic.phase_angle(2.0, 0.0) == pytest.approx(-np.pi)
    assert harmonic.phase_angle(1.0, 0.0) == pytest.approx(-np.pi / 2)
    assert harmonic.magnification_factor(2.0, 0.0) == pytest.approx(1 / 3)
    assert harmonic.transmissibility(0.0, 0.3) == 1.0
    # r near 1 keeps full accuracy: 1 - r^2 is formed as (1 - r)(1 + r)
    import mpmath as mp

    r = 1 + 1e-9
    with mp.workdps(50):  # the double r, squared exactly
        exact = 1 / (mp.mpf(r) ** 2 - 1)
    assert harmonic.magnification_factor(r, 0.0) == pytest.approx(float(exact), rel=1e-12)


def test_high_frequency_slope_of_transmissibility():
    # -20 dB/decade for zeta > 0 (the book's -40 holds for zeta = 0 only)
    for zeta, slope in [(0.2, -20.0), (0.0, -40.0)]:
        mu = harmonic.transmissibility(np.array([1e3, 1e4]), zeta)
        assert 20 * np.log10(mu[1] / mu[0]) == pytest.approx(slope, abs=0.01)


def test_broadcasting_and_types():
    out = harmonic.magnification_factor(np.array([0.5, 1.0, 2.0])[:, None], [0.1, 0.2])
    assert out.shape == (3, 2)
    assert type(harmonic.transmissibility(1.0, 0.1)) is float
    assert type(harmonic.phase_angle(1.0, 0.1)) is float


# ---------------------------------------------------------------------------------------
# resonance, half power, energy
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("zeta, r, mu", [(0.1, 0.989949, 5.025189), (0.05, None, 10.012523),
                                         (0.2, 0.959166, 2.551552), (0.5, 0.707107, 1.154701)])
def test_resonance(zeta, r, mu):
    res = harmonic.resonance(zeta)
    if r is not None:
        assert res.frequency_ratio == pytest.approx(r, abs=5e-7)
    assert res.magnification == pytest.approx(mu, abs=5e-7)
    # it is the maximum: check on a dense grid around it
    centre = np.sqrt(1 - 2 * zeta**2)
    grid = centre + np.linspace(-0.01, 0.01, 200001)
    best = harmonic.magnification_factor(grid, zeta).max()
    assert best <= res.magnification * (1 + 1e-15)
    assert best == pytest.approx(res.magnification, rel=1e-9)


def test_no_resonance_above_one_over_root_two():
    res = harmonic.resonance([0.71, 2.0])
    assert np.all(np.isnan(res.frequency_ratio)) and np.all(np.isnan(res.magnification))
    assert harmonic.resonance(0.0).magnification == np.inf


def test_truck_and_bus():
    # Section 2.7.7.1: zeta 0.1 (truck) against 0.5 (bus); the book's "about four times" is
    # 3.49 for the transmissibility peak
    grid = np.linspace(0, 3, 300001)
    truck = harmonic.transmissibility(grid, 0.1).max()
    bus = harmonic.transmissibility(grid, 0.5).max()
    assert truck == pytest.approx(5.12277, abs=5e-6) and bus == pytest.approx(1.46789, abs=5e-6)
    assert truck / bus == pytest.approx(3.490, abs=5e-4)


@pytest.mark.parametrize("zeta, width", [(0.01, 0.020002), (0.05, 0.100252), (0.1, 0.202073),
                                         (0.2, 0.418698)])
def test_half_power(zeta, width):
    hp = harmonic.half_power_bandwidth(zeta)
    assert hp.bandwidth == pytest.approx(width, abs=5e-7)
    assert hp.quality_factor == pytest.approx(1 / (2 * zeta))
    peak = harmonic.resonance(zeta).magnification
    for r in (hp.lower, hp.upper):
        assert harmonic.magnification_factor(r, zeta) == pytest.approx(peak / np.sqrt(2),
                                                                        rel=1e-12)


def test_half_power_missing_points():
    hp = harmonic.half_power_bandwidth([0.3, 0.5, 0.8])
    assert np.isfinite(hp.lower[0]) and np.isnan(hp.lower[1]) and np.isnan(hp.upper[2])
    assert np.isfinite(hp.upper[1]) and np.isnan(hp.bandwidth[1])


# ---------------------------------------------------------------------------------------
# total harmonic responses
# ---------------------------------------------------------------------------------------


def _exact_harmonic(wn, zeta, w, t, kind):
    """Zero-state response to cos/sin(w t) u(t), simulated exactly by python-control.

    The input comes from an oscillator w1' = -w w2, w2' = w w1 (w1 = cos, w2 = sin) in a
    4-state cascade, so initial_response integrates with matrix exponentials only, with no
    interpolation of the input.
    """
    A = np.array([[0, 1, 0, 0], [-wn**2, -2 * zeta * wn, kind == "cos", kind == "sin"],
                  [0, 0, 0, -w], [0, 0, w, 0]], dtype=float)
    sys = ct.ss(A, np.zeros((4, 1)), [[1, 0, 0, 0]], [[0]])
    return ct.initial_response(sys, t, X0=[0, 0, 1, 0]).outputs


@pytest.mark.parametrize("zeta", [0.0, 0.05, 0.5, 1.0, 2.5])
@pytest.mark.parametrize("r", [0.3, 1.0, 1 + 1e-7, 2.7])
def test_total_harmonic_response_against_exact_simulation(zeta, r):
    wn = 4.0
    w = r * wn
    t = np.linspace(0, 6, 601)
    for kind, func in (("cos", harmonic.cosine_response), ("sin", harmonic.sine_response)):
        exact = _exact_harmonic(wn, zeta, w, t, kind)
        scale = max(1.0, np.max(np.abs(exact))) / wn**2
        np.testing.assert_allclose(func(wn, zeta, w, t), exact, rtol=0, atol=1e-11 * scale)


def test_resonant_undamped_closed_form():
    # Fig. 2.36: wn = 2 pi, x_C = t sin(wn t) / (2 wn)
    wn = 2 * np.pi
    assert harmonic.cosine_response(wn, 0.0, wn, 0.25) == pytest.approx(0.0198944, abs=5e-8)
    assert harmonic.cosine_response(wn, 0.0, wn, 1.25) == pytest.approx(0.0994718, abs=5e-8)
    t = np.linspace(0, 4, 401)
    np.testing.assert_allclose(harmonic.cosine_response(wn, 0.0, wn, t),
                               t * np.sin(wn * t) / (2 * wn), atol=1e-16)
    np.testing.assert_allclose(harmonic.sine_response(wn, 0.0, wn, t),
                               (np.sin(wn * t) / wn - t * np.cos(wn * t)) / (2 * wn), atol=1e-16)
    # the limit is continuous: r = 1 +- 1e-9 moves the response by O(1e-9)
    for dr in (1e-9, -1e-9):
        np.testing.assert_allclose(harmonic.cosine_response(wn, 0.0, wn * (1 + dr), t),
                                   t * np.sin(wn * t) / (2 * wn), atol=1e-8)


def test_parts_and_identity_2_108():
    wn, zeta, w = 3.0, 0.2, 5.0
    t = np.linspace(0.01, 5, 50)
    for func in (harmonic.cosine_response, harmonic.sine_response):
        total = func(wn, zeta, w, t)
        np.testing.assert_allclose(func(wn, zeta, w, t, part="steady") +
                                   func(wn, zeta, w, t, part="transient"), total, atol=1e-15)
    # steady state is M cos(w t + phi)
    M = harmonic.magnification_factor(w / wn, zeta) / wn**2
    phi = harmonic.phase_angle(w / wn, zeta)
    np.testing.assert_allclose(harmonic.cosine_response(wn, zeta, w, t, part="steady"),
                               M * np.cos(w * t + phi), atol=1e-15)
    # x_S = -xdot_C / w + x_I / w (Eq. 2.108)
    h = 1e-6
    dxc = (harmonic.cosine_response(wn, zeta, w, t + h) -
           harmonic.cosine_response(wn, zeta, w, t - h)) / (2 * h)
    np.testing.assert_allclose(harmonic.sine_response(wn, zeta, w, t),
                               -dxc / w + sdof.impulse_response(wn, zeta, t) / w, atol=1e-9)
    assert np.isnan(harmonic.cosine_response(wn, 0.0, wn, 1.0, part="steady"))
    assert harmonic.cosine_response(wn, zeta, w, -1.0) == 0.0


def test_constant_and_linear_inputs_are_step_and_ramp():
    # Section 2.7.4: Eqs. 2.147 and 2.149 are A/wn^2 j_S and A j_R
    wn, zeta, A = 3.0, 0.3, 2.5
    t = np.linspace(0, 5, 51)
    wd = wn * np.sqrt(1 - zeta**2)
    e = np.exp(-zeta * wn * t)
    x_const = A / wn**2 * (1 - e / np.sqrt(1 - zeta**2) * (np.sqrt(1 - zeta**2) * np.cos(wd * t)
                                                            + zeta * np.sin(wd * t)))
    np.testing.assert_allclose(A * sdof.step_response(wn, zeta, t), x_const, atol=1e-15)
    x_lin = A / wn**3 * (wn * t - 2 * zeta + e * (2 * zeta * np.cos(wd * t) + (2 * zeta**2 - 1)
                                                  / np.sqrt(1 - zeta**2) * np.sin(wd * t)))
    np.testing.assert_allclose(A * sdof.ramp_response(wn, zeta, t), x_lin, atol=1e-14)


# ---------------------------------------------------------------------------------------
# the bump (Section 2.7.8)
# ---------------------------------------------------------------------------------------


def test_bump_undamped_half_resonance():
    # Ex. 2.7.1, Figs. 2.47/2.48: wn = 2 pi, T = 2 s (lambda = 2 m at 1 m/s), r = 0.5
    wn = 2 * np.pi
    z = lambda t: harmonic.bump_response(wn, 0.0, t, 2.0, 1.0)  # noqa: E731
    assert z(2 / 3) == pytest.approx(np.sqrt(3), abs=1e-12)
    assert z(0.5) == pytest.approx(4 / 3, abs=1e-12)
    assert z(1.0) == pytest.approx(0.0, abs=1e-12)
    assert z(1.25) == pytest.approx(-4 / 3, abs=1e-12)
    t = np.linspace(1, 4, 301)
    np.testing.assert_allclose(z(t), -4 / 3 * np.sin(2 * np.pi * t), atol=1e-12)


def test_bump_undamped_resonant():
    # Fig. 2.49: T = 1 s, r = 1: z = (sin wn t - wn t cos wn t)/2 on the bump, then
    # -(pi/2) cos wn t
    wn = 2 * np.pi
    z = lambda t: harmonic.bump_response(wn, 0.0, t, 1.0, 1.0)  # noqa: E731
    assert z(0.5) == pytest.approx(np.pi / 2, abs=1e-12)
    assert z(1.0) == pytest.approx(-np.pi / 2, abs=1e-12)
    assert z(0.25) == pytest.approx(0.5, abs=1e-12)
    t = np.linspace(0.5, 3, 101)
    np.testing.assert_allclose(z(t), -np.pi / 2 * np.cos(wn * t), atol=1e-12)


def test_bump_damped_example_2_7_2():
    wn, zeta = 2 * np.pi, 0.707
    z = lambda t: harmonic.bump_response(wn, zeta, t, 2.0, 1.0)  # noqa: E731
    for t, expected in [(0.25, 0.542175), (0.5, 1.108128), (1.0, 0.173407), (1.5, -0.068488),
                        (2.0, 0.006964)]:
        assert z(t) == pytest.approx(expected, abs=5e-7)
    t = np.linspace(0, 2.5, 250001)
    zz = z(t)
    assert zz.max() == pytest.approx(1.143434, abs=5e-7)
    assert t[np.argmax(zz)] == pytest.approx(0.57348, abs=2e-5)
    assert zz.min() == pytest.approx(-0.170662, abs=5e-7)
    # and against python-control on the sampled profile (linear interpolation: O(h^2))
    tt = np.linspace(0, 2.5, 25001)
    b = np.where(tt <= 1.0, np.sin(np.pi * tt), 0.0)
    g = ct.tf([2 * zeta * wn, wn**2], [1, 2 * zeta * wn, wn**2])
    np.testing.assert_allclose(z(tt), ct.forced_response(g, tt, U=b).outputs, atol=1e-6)


# ---------------------------------------------------------------------------------------
# bad input
# ---------------------------------------------------------------------------------------


def test_bad_input():
    with pytest.raises(ValueError, match=r"frequency_ratio must be finite and >= 0; got -1.0"):
        harmonic.magnification_factor(-1.0, 0.1)
    with pytest.raises(ValueError, match=r"damping_ratio must be finite and >= 0; got -0.1"):
        harmonic.transmissibility(1.0, -0.1)
    with pytest.raises(ValueError, match=r"frequency_ratio must be finite and >= 0; got nan"):
        harmonic.phase_angle(np.nan, 0.1)
    with pytest.raises(ValueError, match=r"frequency must be finite and > 0; got 0.0"):
        harmonic.cosine_response(1.0, 0.1, 0.0, 1.0)
    with pytest.raises(ValueError, match=r"part must be one of \('total', 'steady', "
                                         r"'transient'\); got 'all'"):
        harmonic.sine_response(1.0, 0.1, 1.0, 1.0, part="all")
    with pytest.raises(ValueError, match=r"wavelength must be finite and > 0; got -2.0"):
        harmonic.bump_response(1.0, 0.1, 1.0, -2.0, 1.0)


def test_large_sweeps_equal_small_ones_exactly():
    # a sweep above 65,536 points runs in cache-sized chunks: the same operations in the
    # same order, so the same bits
    z = np.linspace(0.0, 2.0, 301)[:, None]
    r = np.logspace(-2, 2, 401)[None, :]
    big = harmonic.magnification_factor(r, z)
    rows = np.vstack([harmonic.magnification_factor(r, z[i:i + 1]) for i in range(z.shape[0])])
    np.testing.assert_array_equal(big, rows)
    flat = harmonic.magnification_factor(np.logspace(-2, 2, 70001), 0.05)
    np.testing.assert_array_equal(flat[:100], harmonic.magnification_factor(
        np.logspace(-2, 2, 70001)[:100], 0.05))


@pytest.mark.parametrize("r", [1e40, 1e60, 1e120, 1e150])
@pytest.mark.parametrize("zeta", [0.0, 0.1, 0.5])
def test_huge_frequency_ratios_stay_finite_and_exact(r, zeta):
    import mpmath as mp

    with mp.workdps(50):
        R, Z = mp.mpf(r), mp.mpf(zeta)
        d = (1 - R**2) ** 2 + (2 * Z * R) ** 2
        mu, tr = 1 / mp.sqrt(d), mp.sqrt((1 + (2 * Z * R) ** 2) / d)
    assert harmonic.magnification_factor(r, zeta) == pytest.approx(float(mu), rel=1e-14)
    assert harmonic.transmissibility(r, zeta) == pytest.approx(float(tr), rel=1e-14)
    assert np.isfinite(harmonic.phase_angle(r, zeta))


def test_factors_and_phase_over_the_whole_float_range():
    """Magnification, transmissibility and phase against 60-digit mpmath for r and zeta
    log-uniform over 1e-300..1e300 (and zeta = 0): relative error below 1e-15, no overflow,
    no floating-point warning."""
    mp.mp.dps = 60
    rng = np.random.default_rng(20261215)
    r = 10 ** rng.uniform(-300, 300, 400)
    z = 10 ** rng.uniform(-300, 300, 400)
    z[::3] = 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        got = harmonic.transmissibility(r, z)
        phase = harmonic.phase_angle(r, z)
        mag = harmonic.magnification_factor(r, z)
    for ri, zi, g, p, mu in zip(r, z, got, phase, mag, strict=True):
        R, Z = mp.mpf(ri), mp.mpf(zi)
        den = (1 - R**2) ** 2 + (2 * Z * R) ** 2
        ref = mp.sqrt((1 + (2 * Z * R) ** 2) / den)
        if mp.mpf("1e-300") < ref < mp.mpf("1e300"):
            assert abs(g - ref) <= 1e-15 * ref, (ri, zi)
        ref_mu = 1 / mp.sqrt(den)
        if mp.mpf("1e-300") < ref_mu < mp.mpf("1e300"):
            assert abs(mu - ref_mu) <= 1e-15 * ref_mu, (ri, zi)
        ref_phase = -mp.atan2(2 * Z * R, 1 - R**2)
        assert abs(p - ref_phase) <= 1e-15 * abs(ref_phase) + 1e-300, (ri, zi)


def _mp_cosine_response(wn, zeta, w, t):
    """x_C = x_p - (free response from x_p(0), x_p'(0)) in 60 digits (Eqs. 2.131, 2.132)."""
    mp.mp.dps = 60
    wn, zeta, w, t = (mp.mpf(v) for v in (wn, zeta, w, t))
    d = (wn**2 - w**2) ** 2 + (2 * zeta * wn * w) ** 2
    mc, ms = (wn**2 - w**2) / d, -2 * zeta * wn * w / d
    steady = mc * mp.cos(w * t) - ms * mp.sin(w * t)
    p0, v0 = mc, -w * ms
    wd = wn * mp.sqrt(1 - zeta**2)
    free = mp.exp(-zeta * wn * t) * (p0 * mp.cos(wd * t) + (v0 + zeta * wn * p0) / wd
                                     * mp.sin(wd * t))
    return steady - free


@pytest.mark.parametrize("wn, zeta, w, t", [
    (1e-100, 0.5, 1e100, 1e-99),   # r = 1e200: r^2 overflowed
    (1e100, 0.5, 1e-100, 3e-100),  # r = 1e-200
    (1e150, 0.3, 2e150, 1e-150),   # the denominator D (~1e600) overflowed
    (2.0, 0.5, 3.0, 1.7),
])
def test_cosine_response_far_apart_frequencies(wn, zeta, w, t):
    got = harmonic.cosine_response(wn, zeta, w, t)
    ref = _mp_cosine_response(wn, zeta, w, t)
    scale = 1 / mp.mpf(max(wn, w)) ** 2  # the response's own scale, 1/max(wn, w)^2
    assert abs(got - ref) <= 1e-13 * scale, (got, ref)


def test_cosine_response_out_of_range_is_refused():
    with pytest.raises(ValueError, match=r"the steady-state amplitude M is outside the float64 "
                                         r"range \(about 1.8e308\) for natural_frequency=1e-300, "
                                         r"damping_ratio=1.0, frequency=1e-300"):
        harmonic.cosine_response(1e-300, 1.0, 1e-300, 0.0)
    with pytest.raises(ValueError, match=r"frequency \* t overflows float64, so the input's "
                                         r"phase is lost; got frequency=1e\+20, t=1e\+300"):
        harmonic.sine_response(1.0, 0.1, 1e20, [0.0, 1e300])
