"""mechlti.shock: pulses, shock response spectra and random vibration, against solve_ivp,
an independent matrix-exponential recursion, pyyeti and analytic results."""

import math
import warnings

import numpy as np
import pytest
from scipy import integrate, linalg

from mechlti import MechltiWarning, MultiDofSystem, SecondOrderSystem, shock

PULSES = [shock.HalfSine(9.81 * 50, 0.011), shock.Haversine(300.0, 0.02),
          shock.TerminalPeakSawtooth(200.0, 0.01), shock.InitialPeakSawtooth(200.0, 0.01),
          shock.Trapezoid(150.0, 0.02, 0.004), shock.Rectangular(100.0, 0.015)]


def _ivp(pulse, wn, zeta, t, excitation):
    """x'' + 2 zeta wn x' + wn^2 x = f, piece by piece (the pulse's kinks are break points)."""
    sign = -1.0 if excitation == "base" else 1.0

    def rhs(s, y):
        return [y[1], sign * float(pulse(s)) - 2 * zeta * wn * y[1] - wn * wn * y[0]]

    cuts = [0.0, pulse.duration, t[-1]]
    if isinstance(pulse, shock.Trapezoid):
        cuts = [0.0, pulse.rise, pulse.duration - pulse.rise, pulse.duration, t[-1]]
    y0, xs, vs = [0.0, 0.0], [], []
    for lo, hi in zip(cuts[:-1], cuts[1:], strict=True):
        sel = t[(t >= lo) & (t < hi)] if hi < t[-1] else t[(t >= lo) & (t <= hi)]
        sol = integrate.solve_ivp(rhs, (lo, hi), y0, t_eval=sel, method="DOP853", rtol=1e-12,
                                  atol=1e-14, dense_output=True)
        xs.append(sol.y[0])
        vs.append(sol.y[1])
        y0 = sol.sol(hi)
    return np.concatenate(xs), np.concatenate(vs)


@pytest.mark.parametrize("pulse", PULSES, ids=lambda p: type(p).__name__)
@pytest.mark.parametrize("zeta", [0.0, 0.05, 1.0, 2.5])
@pytest.mark.parametrize("excitation", ["base", "force"])
def test_pulse_responses_against_solve_ivp(pulse, zeta, excitation):
    wn = 2 * np.pi * 60.0
    t = np.linspace(0.0, 0.06, 1201)
    x, v = _ivp(pulse, wn, zeta, t, excitation)
    scale = np.abs(x).max()
    got = pulse.response(wn, zeta, t, output="displacement", excitation=excitation)
    np.testing.assert_allclose(got, x, rtol=0, atol=1e-9 * scale)
    got_v = pulse.response(wn, zeta, t, output="velocity", excitation=excitation)
    np.testing.assert_allclose(got_v, v, rtol=0, atol=1e-9 * np.abs(v).max())
    acc = pulse.response(wn, zeta, t, output="acceleration", excitation=excitation)
    if excitation == "base":  # absolute acceleration of the mass = -(2 zeta wn z' + wn^2 z)
        ref = -(2 * zeta * wn * v + wn * wn * x)
    else:
        ref = np.array([float(pulse(s)) for s in t]) - 2 * zeta * wn * v - wn * wn * x
    np.testing.assert_allclose(acc, ref, rtol=0, atol=1e-9 * np.abs(ref).max())


def test_pulse_shapes_and_bad_input():
    hs = shock.HalfSine(2.0, 0.5)
    assert hs(0.25) == pytest.approx(2.0) and hs(-0.1) == 0.0 and hs(0.6) == 0.0
    tr = shock.Trapezoid(1.0, 1.0, 0.25)
    np.testing.assert_allclose(tr([0.125, 0.5, 0.875]), [0.5, 1.0, 0.5], rtol=1e-15)
    assert shock.InitialPeakSawtooth(4.0, 1.0)(0.25) == pytest.approx(3.0)
    with pytest.raises(ValueError, match=r"duration must be finite and > 0; got 0.0"):
        shock.HalfSine(1.0, 0.0)
    with pytest.raises(ValueError, match=r"amplitude must be non-zero; got 0.0"):
        shock.Rectangular(0.0, 1.0)
    with pytest.raises(ValueError, match=r"rise must be at most duration / 2 = 0.5; got 0.6"):
        shock.Trapezoid(1.0, 1.0, 0.6)
    with pytest.raises(ValueError, match=r"output must be one of"):
        hs.response(10.0, 0.1, [0.0], output="jerk")
    with pytest.raises(ValueError, match=r"excitation must be 'base' or 'force'; got 'shaker'"):
        hs.response(10.0, 0.1, [0.0], excitation="shaker")


# ---------------------------------------------------------------------------------------
# shock response spectra
# ---------------------------------------------------------------------------------------


def _foh_expm(a, h, wn, zeta, C):
    """Independent exact response to the linearly interpolated input: the first-order-hold
    matrices from one 4 x 4 matrix exponential (scipy.linalg.expm)."""
    A = np.array([[0.0, 1.0], [-wn * wn, -2 * zeta * wn]])
    B = np.array([0.0, 1.0])
    M = np.zeros((4, 4))
    M[:2, :2] = A * h
    M[:2, 2] = B * h
    M[2, 3] = 1.0
    E = linalg.expm(M)
    Phi, G1, G2 = E[:2, :2], E[:2, 2], E[:2, 3]  # G2 multiplies the slope times h
    f = np.concatenate([[0.0], -a])  # at rest, the input rising from 0 one interval before
    x = np.zeros(2)
    out = np.empty(f.size)
    for k in range(f.size):
        out[k] = C @ x
        nxt = f[k + 1] if k + 1 < f.size else 0.0
        x = Phi @ x + G1 * f[k] + G2 * (nxt - f[k])
    return out[1:]


def _record(seed=0, n=4000, sr=4000.0):
    rng = np.random.default_rng(seed)
    t = np.arange(n) / sr
    return t, rng.standard_normal(n) * np.exp(-4 * t) * 9.81, sr


@pytest.mark.parametrize("output", ["acceleration", "displacement", "pseudo_velocity"])
def test_srs_primary_against_an_independent_recursion(output):
    t, a, sr = _record()
    freq = np.array([3.0, 40.0, 300.0])
    zeta = 0.05
    s = shock.shock_response_spectrum(t, a, freq, zeta, output=output)
    for i, f in enumerate(freq):
        wn = 2 * np.pi * f
        C = {"acceleration": np.array([-wn * wn, -2 * zeta * wn]),
             "displacement": np.array([1.0, 0.0]),
             "pseudo_velocity": np.array([wn, 0.0])}[output]
        ref = np.abs(_foh_expm(a, 1 / sr, wn, zeta, C)).max()
        assert s.primary[i] == pytest.approx(ref, rel=1e-11)


def test_srs_against_pyyeti():
    pytest.importorskip("pyyeti")
    from pyyeti import srs

    t, a, sr = _record(seed=3, n=20000, sr=10000.0)
    freq = np.logspace(0, 3, 40)
    zeta = 0.05
    for output, stype, tol in (("acceleration", "absacce", 1e-9),
                               ("displacement", "reldisp", 1e-6)):
        ours = shock.shock_response_spectrum(t, a, freq, zeta, output=output)
        kw = dict(ic="zero", stype=stype, peak="abs", rolloff="none", parallel="no")
        primary = srs.srs(a, sr, freq, 1 / (2 * zeta), time="primary", **kw)
        residual = srs.srs(a, sr, freq, 1 / (2 * zeta), time="residual", **kw)
        # pyyeti's relative-displacement coefficients cancel at small wn T (4e-8 at 1 Hz
        # here); mechlti's come from the book's closed forms and agree with expm to 1e-11
        np.testing.assert_allclose(ours.primary, primary, rtol=tol)
        # where wn T is not small pyyeti's formulas keep their digits: 1e-10 there
        fast = 2 * np.pi * freq / sr > 0.05
        np.testing.assert_allclose(ours.primary[fast], primary[fast], rtol=1e-10)
        # pyyeti samples the free decay after the record; mechlti's residual is its exact
        # largest magnitude: never smaller, and larger by at most the sampling of a peak
        assert np.all(ours.residual >= residual * (1 - tol))
        bound = 1.0 / np.cos(np.pi * freq / sr) * (1 + tol)
        assert np.all(ours.residual <= residual * bound)


def test_srs_of_a_half_sine_against_its_exact_response():
    pulse = shock.HalfSine(9.81 * 50, 0.011)
    sr = 200_000.0
    t = np.arange(0.0, 0.011 + 1e-12, 1 / sr)
    a = pulse(t)
    freq = np.array([20.0, 90.0, 400.0])
    for zeta in (1e-6, 0.05):
        s = shock.shock_response_spectrum(t, a, freq, zeta)
        for i, f in enumerate(freq):
            wn = 2 * np.pi * f
            dense = np.linspace(0.0, t[-1], 200001)
            y = pulse.response(wn, zeta, dense, output="acceleration")
            assert s.primary[i] == pytest.approx(np.abs(y).max(), rel=1e-6)
            after = np.linspace(t[-1], t[-1] + 2.0 / f, 400001)
            r = pulse.response(wn, zeta, after, output="acceleration")
            assert s.residual[i] == pytest.approx(np.abs(r).max(), rel=1e-6)
    # the undamped residual spectrum of a half-sine, in closed form (d the duration):
    # 4 A (fn d) |cos(pi fn d)| / |1 - 4 (fn d)^2| for fn d != 1/2; as fn d -> 0 it is
    # wn times the velocity step 2 A d / pi of the impulse limit
    s = shock.shock_response_spectrum(t, a, freq, 1e-9)
    fd = freq * 0.011
    closed = 4 * 9.81 * 50 * fd * np.abs(np.cos(np.pi * fd)) / np.abs(1 - 4 * fd**2)
    np.testing.assert_allclose(s.residual, closed, rtol=1e-5)


def test_srs_bad_input():
    t, a, _ = _record(n=100)
    with pytest.raises(ValueError, match=r"damping_ratio must be in \(0, 1\)"):
        shock.shock_response_spectrum(t, a, [10.0], 0.0)
    with pytest.raises(ValueError, match=r"damping_ratio must be in \(0, 1\)"):
        shock.shock_response_spectrum(t, a, [10.0], 1.0)
    bad = t.copy()
    bad[50] += 1e-4
    with pytest.raises(ValueError, match=r"t must be uniformly sampled \(the recursion holds one "
                                         r"step length\); got steps from .* s \(worst at index "
                                         r"(49|50)\)"):
        shock.shock_response_spectrum(bad, a, [10.0])
    with pytest.raises(ValueError, match=r"frequencies must be finite and > 0"):
        shock.shock_response_spectrum(t, a, [-1.0])
    with pytest.raises(ValueError, match=r"output must be 'acceleration', 'displacement' or"):
        shock.shock_response_spectrum(t, a, [10.0], output="velocity")
    with pytest.warns(MechltiWarning, match=r"above the Nyquist frequency 2000 Hz"):
        shock.shock_response_spectrum(t, a, [3000.0])


# ---------------------------------------------------------------------------------------
# random vibration
# ---------------------------------------------------------------------------------------


G2 = 9.81**2
SPEC = shock.PSDSpec.from_slopes([20, 80, 350, 2000], [3.0, 0.0, -3.0], (80, 0.04 * G2))


def test_psd_spec_levels_and_exact_mean_square():
    np.testing.assert_allclose(SPEC.levels[1:3], 0.04 * G2, rtol=1e-15)
    # +3 dB/octave over two octaves: a factor 10^(6/10)
    assert SPEC.levels[0] == pytest.approx(0.04 * G2 / 10 ** (6 * math.log10(20 / 80)
                                                              / math.log10(0.25) / 10),
                                           rel=1e-12)
    val, _ = integrate.quad(lambda f: float(SPEC(f)), 20, 2000, points=[80, 350], limit=200,
                            epsrel=1e-13)
    assert SPEC.mean_square == pytest.approx(val, rel=1e-12)
    flat = shock.PSDSpec([10.0, 100.0], [2.0, 2.0])
    assert flat.mean_square == pytest.approx(180.0, rel=1e-15)
    minus_one = shock.PSDSpec([10.0, 100.0], [1.0, 0.1])  # S ~ 1/f: the log case
    assert minus_one.mean_square == pytest.approx(10 * math.log(10), rel=1e-14)
    assert SPEC(10.0) == 0.0 and SPEC(3000.0) == 0.0


def test_psd_spec_against_pyyeti_area():
    pytest.importorskip("pyyeti")
    from pyyeti import psd

    area = psd.area((SPEC.frequencies, SPEC.levels))
    assert SPEC.mean_square == pytest.approx(float(np.ravel(area)[0]), rel=1e-12)


def test_random_response_of_an_oscillator():
    fn, zeta = 150.0, 0.05
    s = SecondOrderSystem.from_natural_frequency(2 * np.pi * fn, zeta)
    r = shock.random_response(s, SPEC)
    # independent: the trapezoid of |H|^2 S on a very fine grid
    f = np.linspace(20, 2000, 2_000_001)
    w = 2 * np.pi * f
    H = (s.stiffness + 1j * s.damping * w) / (s.stiffness - s.mass * w * w + 1j * s.damping * w)
    trap = np.trapezoid(np.abs(H) ** 2 * SPEC(f), f)
    assert r.rms == pytest.approx(math.sqrt(trap), rel=1e-8)
    # Miles on the flat part: within a few per cent of the exact value
    miles = float(shock.miles_rms(fn, zeta, 0.04 * G2))
    assert abs(miles / r.rms - 1) < 0.05
    # a narrow-band response crosses zero near its natural frequency
    assert r.zero_crossing_rate == pytest.approx(fn, rel=0.05)


def test_random_response_white_noise_limit_and_miles_error():
    # a flat spectrum over six decades approaches white noise: the exact mean square of
    # the absolute acceleration is (pi/2) fn S (1 + 4 zeta^2) / (2 zeta)
    fn, zeta, S = 10.0, 0.1, 2.0
    s = SecondOrderSystem.from_natural_frequency(2 * np.pi * fn, zeta)
    r = shock.random_response(s, shock.PSDSpec([1e-3, 1e3], [S, S]))
    exact = math.sqrt(math.pi / 2 * fn * S * (1 + 4 * zeta**2) / (2 * zeta))
    assert r.rms == pytest.approx(exact, rel=2e-3)
    assert float(shock.miles_rms(fn, zeta, S)) == pytest.approx(
        exact / math.sqrt(1 + 4 * zeta**2), rel=1e-15)


def test_random_response_n_dof_equals_the_oscillator():
    s = SecondOrderSystem(2.0, 30.0, 8.0e5)
    one = MultiDofSystem([[2.0]], [[30.0]], [[8.0e5]])
    spec = shock.PSDSpec([10.0, 500.0], [1.0, 4.0])
    for output in ("displacement", "velocity", "acceleration"):
        a = shock.random_response(s, spec, output=output, excitation="force")
        b = shock.random_response(one, spec, output=output, excitation="force")
        assert a.rms == pytest.approx(b.rms, rel=1e-10)


def test_response_psd_integrates_to_the_rms_and_sums_uncorrelated_inputs():
    s = SecondOrderSystem.from_natural_frequency(2 * np.pi * 150.0, 0.05)
    f = np.linspace(20.0, 2000.0, 400_001)
    psd = shock.response_psd(s, SPEC, f)
    assert math.sqrt(np.trapezoid(psd, f)) == pytest.approx(shock.random_response(s, SPEC).rms,
                                                            rel=1e-7)
    # two uncorrelated forces on a 3-dof chain: the diagonal is the sum of the two |H|^2 S
    K = 1e4 * (2 * np.eye(3) - np.eye(3, k=1) - np.eye(3, k=-1))
    chain = MultiDofSystem(np.eye(3), 0.002 * K, K, np.eye(3)[:, [0, 2]])
    sa = shock.PSDSpec([5.0, 50.0], [1.0, 1.0])
    sb = shock.PSDSpec([5.0, 50.0], [2.0, 0.5])
    fq = np.linspace(5.0, 50.0, 301)
    Sy = shock.response_psd(chain, [sa, sb], fq, output="displacement", excitation="force")
    H = chain.frf(2 * np.pi * fq)
    ref = np.abs(H[:, :, 0]) ** 2 * sa(fq)[:, None] + np.abs(H[:, :, 1]) ** 2 * sb(fq)[:, None]
    np.testing.assert_allclose(np.einsum("foo->fo", Sy).real, ref, rtol=1e-12)
    np.testing.assert_allclose(Sy, np.conj(np.swapaxes(Sy, 1, 2)), rtol=1e-13)  # Hermitian
    with pytest.raises(ValueError, match=r"specs must hold one PSDSpec per input column \(2\)"):
        shock.response_psd(chain, [sa], fq, excitation="force")


def test_peak_factor():
    # nu0 T = 1000 cycles: sqrt(2 ln 1000) = 3.717, plus 0.5772 / 3.717
    assert float(shock.peak_factor(100.0, 10.0)) == pytest.approx(
        math.sqrt(2 * math.log(1000)) + 0.5772156649 / math.sqrt(2 * math.log(1000)), rel=1e-9)
    with pytest.raises(ValueError, match=r"zero_crossing_rate \* duration must be > 1"):
        shock.peak_factor(1.0, 0.5)


def test_psd_bad_input():
    with pytest.raises(ValueError, match=r"frequencies must be increasing; got 80.0 then 20.0"):
        shock.PSDSpec([20, 80, 20], [1, 1, 1])
    with pytest.raises(ValueError, match=r"levels must be finite and > 0; got 0.0"):
        shock.PSDSpec([20, 80], [1, 0])
    with pytest.raises(ValueError, match=r"slopes must hold one slope per segment \(2\)"):
        shock.PSDSpec.from_slopes([20, 80, 350], [3.0], (80, 1.0))
    with pytest.raises(ValueError, match=r"anchor frequency must be one of the breakpoints"):
        shock.PSDSpec.from_slopes([20, 80], [3.0], (50, 1.0))
    with pytest.raises(TypeError, match=r"spec must be a PSDSpec; got list"):
        shock.random_response(SecondOrderSystem(1, 1, 1), [1, 2])
    with pytest.raises(ValueError, match=r"excitation='base' needs a SecondOrderSystem"):
        shock.random_response(MultiDofSystem([[1.0]], [[1.0]], [[1.0]]), SPEC)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        shock.random_response(SecondOrderSystem(1, 1, 1e4), SPEC)  # no warning on good input


# ---------------------------------------------------------------------------------------
# design checks and isolators against shock and random environments
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("zeta", [0.0, 0.1, 1.3])
@pytest.mark.parametrize("output", ["displacement", "acceleration"])
def test_peak_response_against_a_dense_evaluation(zeta, output):
    pulse = shock.HalfSine(490.5, 0.011)
    for wn in (2 * np.pi * 20.0, 2 * np.pi * 90.0):
        peak = pulse.peak_response(wn, zeta, output=output)
        t = np.linspace(0.0, 0.011 + 30.0 / wn, 400_001)
        dense = np.abs(pulse.response(wn, zeta, t, output=output)).max()
        assert peak >= dense * (1 - 1e-12) and peak == pytest.approx(dense, rel=1e-7)


def test_isolator_designed_against_a_shock_meets_its_limit():
    from mechlti import instruments

    pulse = shock.HalfSine(9.81 * 50, 0.011)
    d = instruments.design_isolator_for(pulse, 9.81 * 10, 20.0, damping_ratio=0.1)
    w = d.natural_frequency
    t = np.linspace(0.0, 0.011 + 30.0 / w, 400_001)
    peak = np.abs(pulse.response(w, 0.1, t, output="acceleration")).max()
    assert peak == pytest.approx(9.81 * 10, rel=1e-7)
    # a slightly stiffer mount transmits more: the design is the stiffest that passes
    assert pulse.peak_response(1.01 * w, 0.1, output="acceleration") > 9.81 * 10
    assert d.stiffness == pytest.approx(20.0 * w * w, rel=1e-14)
    check = instruments.IsolatorDesign(1.0, 0.1, 20.0, 0.1, w, d.stiffness, d.damping, 0.0, 1.0,
                                       0.1, 1.0).check(pulse, 9.81 * 10 * 1.001)
    assert check.passes and check.margin == pytest.approx(1.001, rel=1e-6)


def test_isolator_designed_against_a_psd_meets_its_rms():
    from mechlti import instruments

    d = instruments.design_isolator_for(SPEC, 9.81, 5.0, damping_ratio=0.05)
    s = SecondOrderSystem.from_natural_frequency(d.natural_frequency, 0.05, mass=5.0)
    assert shock.random_response(s, SPEC).rms == pytest.approx(9.81, rel=1e-8)
    assert d.travel == pytest.approx(shock.random_response(s, SPEC, output="displacement").rms,
                                     rel=1e-10)
    with pytest.raises(ValueError, match=r"limit must be below the input's own level"):
        instruments.design_isolator_for(SPEC, 2 * SPEC.rms, 5.0)
    with pytest.raises(TypeError, match=r"environment must be a mechlti.shock pulse or PSDSpec"):
        instruments.design_isolator_for(100.0, 1.0, 5.0)


def test_accelerometer_design_checked_against_shock_and_random():
    from mechlti import instruments

    acc = instruments.design_accelerometer(2 * np.pi * 1000, 0.02, mass=0.005)
    pulse = shock.HalfSine(9.81 * 50, 0.011)
    c = acc.check(pulse, 1e-4)
    # the 11 ms pulse is quasi-static for a 1.4 kHz sensor: z ~ a / wn^2
    assert c.value == pytest.approx(9.81 * 50 / acc.natural_frequency**2, rel=0.02)
    assert c.passes and c.quantity == "peak relative displacement"
    r = acc.check(SPEC, 1e-5)
    assert r.quantity == "rms relative displacement" and r.passes
    p = acc.check(SPEC, 1e-5, duration=60.0)
    assert p.value > r.value and "Davenport" in p.method
