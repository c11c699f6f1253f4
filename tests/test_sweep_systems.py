"""The rule for bad input, swept over the n-dof, modal, discrete, identification and
Lagrange calls (the scalar closed forms are swept in test_sweep.py).

The rule is the same: a call returns numbers that are not NaN, or raises
ValueError/TypeError whose message names one of the call's parameters, or warns with
mechlti.MechltiWarning, and it never lets NumPy warn about an overflow or 0/0. Matrices
are drawn as valid ones (symmetric positive definite, scaled by 1e-300 to 1e300) with,
now and then, one entry spoiled (NaN, infinity, an extreme value, a sign) or the whole
argument replaced by a wrong shape or type; records as valid decays or FRFs with the same
spoils.
"""

import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mechlti import MechltiWarning, MultiDofSystem, discrete, frf, identify, modal, sdof

CALLS = {}

scales = st.sampled_from([1e-300, 1e-150, 1e-20, 1e-3, 1.0, 7.0, 1e3, 1e20, 1e150, 1e300])
spoils = st.sampled_from([np.nan, np.inf, -np.inf, 0.0, -1.0, 1e308, -1e308, 1e-308])
wrong = st.sampled_from([None, "M", [], [[1.0, 2.0], [3.0]], [1.0, 2.0], True, [[np.nan]]])


@st.composite
def spd(draw, n, *, spoil=True, semidefinite=False):
    """An n x n symmetric positive (semi)definite matrix, scaled; sometimes spoiled."""
    seed = draw(st.integers(0, 2**31 - 1))
    rng = np.random.default_rng(seed)
    A = rng.standard_normal((n, n))
    S = A @ A.T + (0.0 if semidefinite else 0.1 * n) * np.eye(n)
    S = S * draw(scales)
    if spoil and draw(st.integers(0, 4)) == 0:
        i, j = draw(st.integers(0, n - 1)), draw(st.integers(0, n - 1))
        S[i, j] = draw(spoils)
    if spoil and draw(st.integers(0, 9)) == 0:
        return draw(wrong)
    return S


def _numbers(result):
    """Every number in a result: arrays, floats, results' fields, a StateSpace's matrices."""
    if result is None or type(result).__name__ == "LagrangeModel":  # symbolic: no numbers
        return []
    if hasattr(result, "A") and hasattr(result, "B"):  # a StateSpace
        return [np.ravel(result.A), np.ravel(result.B), np.ravel(result.C), np.ravel(result.D)]
    if hasattr(result, "outputs") and hasattr(result, "time"):  # a TimeResponseData
        return [np.ravel(result.outputs), np.ravel(result.time)]
    if isinstance(result, MultiDofSystem):
        return [np.ravel(result.mass), np.ravel(result.stiffness), result.natural_frequencies]
    if isinstance(result, (tuple, list)):
        return [x for r in result for x in _numbers(r)]
    if type(result).__name__ == "NormalModes":
        # a rigid-body or unstable mode has no damping ratio: documented as NaN there,
        # and only there
        other = np.array([k != "elastic" for k in result.kinds])
        assert np.all(np.isnan(result.damping_ratios[other]))
        return [result.natural_frequencies, result.eigenvalues, np.ravel(result.shapes),
                result.modal_masses, result.modal_stiffnesses, result.modal_dampings,
                result.damping_ratios[~other]]
    if type(result).__name__ == "ComplexModes":
        # a zero eigenvalue (a rigid-body mode) has no damping ratio: NaN there only
        zero = result.eigenvalues == 0
        assert np.all(np.isnan(result.damping_ratios[zero]))
        return [np.abs(result.eigenvalues), result.natural_frequencies,
                result.damping_ratios[~zero], np.abs(result.right), np.abs(result.left)]
    if hasattr(result, "to_dict"):
        out = []
        for v in result.to_dict().values():
            if isinstance(v, dict) and set(v) == {"real", "imag"}:
                out += [np.ravel(np.asarray(v["real"], dtype=float)),
                        np.ravel(np.asarray(v["imag"], dtype=float))]
            elif isinstance(v, (int, float, list)) and not isinstance(v, bool):
                try:
                    out.append(np.ravel(np.asarray(v, dtype=float)))
                except (TypeError, ValueError):  # a list of strings (the kinds of modes)
                    pass
        return out
    a = np.asarray(result)
    return [np.ravel(a.real), np.ravel(a.imag)] if a.dtype.kind == "c" else [np.ravel(a)]


def _check(name, call, names):
    """Run one call under the rule; ``names`` are the parameters a message may name."""
    CALLS[name] = CALLS.get(name, 0) + 1
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("error", RuntimeWarning)  # no silent overflow or 0/0
        warnings.simplefilter("always", MechltiWarning)
        try:
            result = call()
        except (ValueError, TypeError) as exc:
            text = str(exc)
            assert any(p in text for p in names), (name, text)
            return None
    if any(issubclass(w.category, MechltiWarning) for w in caught):
        return result  # warned: the rule is met
    for values in _numbers(result):
        values = np.asarray(values, dtype=float)
        assert not np.any(np.isnan(values)), (name, result)
    return result


SYSTEM_NAMES = ("mass", "damping", "stiffness", "M", "C", "K")
SETTINGS = settings(max_examples=60, suppress_health_check=[HealthCheck.too_slow],
                    deadline=None)


@SETTINGS
@given(data=st.data())
def test_multi_dof_systems(data):
    n = data.draw(st.integers(1, 3), label="n")
    M = data.draw(spd(n), label="M")
    K = data.draw(spd(n, semidefinite=data.draw(st.booleans())), label="K")
    C = data.draw(st.one_of(st.just(None), spd(n)), label="C")
    C = np.zeros((n, n)) if C is None else C
    system = _check("MultiDofSystem", lambda: MultiDofSystem(M, C, K), SYSTEM_NAMES)
    if system is None:
        return
    w = data.draw(st.one_of(scales, spoils).map(lambda s: np.array([s, 2 * s])), label="w")
    _check("MultiDofSystem.modes", system.modes, SYSTEM_NAMES)
    _check("MultiDofSystem.complex_modes", system.complex_modes, SYSTEM_NAMES)
    _check("MultiDofSystem.frf", lambda: system.frf(w), SYSTEM_NAMES + ("frequency",))
    _check("MultiDofSystem.ss", system.ss, SYSTEM_NAMES)
    T = data.draw(st.one_of(scales, spoils), label="T")
    _check("discrete.zoh", lambda: discrete.zoh(system, T),
           SYSTEM_NAMES + ("sampling_time", "system"))
    u = np.ones((n, 5)) * data.draw(st.one_of(scales, spoils), label="u")
    _check("discrete.simulate", lambda: discrete.simulate(system, T, u),
           SYSTEM_NAMES + ("sampling_time", "system", "u"))


@SETTINGS
@given(data=st.data())
def test_modal_helpers(data):
    n = data.draw(st.integers(1, 3), label="n")
    M, K = data.draw(spd(n), label="M"), data.draw(spd(n), label="K")
    ab = [data.draw(st.one_of(scales, spoils), label=s) for s in ("alpha", "beta")]
    _check("modal.rayleigh_damping", lambda: modal.rayleigh_damping(M, K, *ab),
           ("mass", "stiffness", "alpha", "beta"))
    z = data.draw(st.one_of(st.lists(st.one_of(scales, spoils), min_size=n, max_size=n),
                            wrong), label="damping_ratios")
    _check("modal.modal_damping", lambda: modal.modal_damping(M, K, z),
           ("mass", "stiffness", "damping_ratios"))
    f = data.draw(st.lists(st.one_of(scales, spoils), min_size=2, max_size=2), label="f")
    _check("modal.rayleigh_coefficients", lambda: modal.rayleigh_coefficients(f, [0.02, 0.05]),
           ("frequencies", "damping_ratios"))
    A = data.draw(st.one_of(spd(n), wrong), label="shapes_a")
    B = data.draw(st.one_of(spd(n), wrong), label="shapes_b")
    _check("modal.mac", lambda: modal.mac(A, B), ("shapes_a", "shapes_b"))


@st.composite
def decay(draw):
    """A free-decay record (t, x): scaled in time and amplitude, with an offset and noise,
    sometimes spoiled."""
    n = draw(st.integers(8, 400))
    wn = draw(st.sampled_from([1e-3, 1.0, 2 * np.pi, 1e3]))
    zeta = draw(st.sampled_from([0.0, 1e-4, 0.02, 0.3, 1.0, 3.0, -0.05]))
    t = np.linspace(0.0, 12 * np.pi / wn, n) + draw(st.sampled_from([0.0, 1.7e9, -5.0]))
    x = draw(scales) * sdof.free_response(wn, max(zeta, 0.0), t - t[0], 1.0, 0.0)
    if zeta < 0:  # a growing oscillation
        x = x * np.exp(-zeta * wn * (t - t[0]))
    x = x + draw(st.sampled_from([0.0, 1.0, 1e9]))
    x = x + draw(st.sampled_from([0.0, 1e-3, 1.0])) * np.random.default_rng(
        draw(st.integers(0, 2**31 - 1))).standard_normal(n) * np.ptp(x)
    kind = draw(st.integers(0, 7))
    if kind == 0:
        x[draw(st.integers(0, n - 1))] = draw(spoils)
    elif kind == 1:
        t = t[::-1].copy()
    elif kind == 2:
        x = np.zeros(n)
    elif kind == 3:
        return draw(wrong), x
    return t, x


@SETTINGS
@given(record=decay())
def test_free_decay_fits(record):
    t, x = record
    _check("identify.fit_free_decay", lambda: identify.fit_free_decay(t, x), ("t", "x"))
    _check("identify.fit_decrement", lambda: identify.fit_decrement(t, x), ("t", "x"))


@st.composite
def frf_records(draw):
    """A single-mode receptance (w, H) over a band, with noise, sometimes spoiled."""
    n = draw(st.integers(8, 300))
    wn = draw(st.sampled_from([1e-3, 1.0, 2 * np.pi, 1e4]))
    zeta = draw(st.sampled_from([0.0, 1e-4, 0.02, 0.3, 1.5]))
    w = wn * np.linspace(draw(st.sampled_from([0.0, 0.2, 0.9])), 2.0, n)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # inf at a resonance
        H = draw(scales) / (wn**2 - w**2 + 2j * zeta * wn * w)
        H = H * (1 + draw(st.sampled_from([0.0, 0.01, 1.0])) * np.random.default_rng(
            draw(st.integers(0, 2**31 - 1))).standard_normal(n))
    kind = draw(st.integers(0, 6))
    if kind == 0:
        H[draw(st.integers(0, n - 1))] = draw(spoils)
    elif kind == 1:
        H = np.zeros(n, dtype=complex)
    elif kind == 2:
        return draw(wrong), H
    elif kind == 3:
        H = np.abs(H)
    return w, H


@SETTINGS
@given(data=frf_records())
def test_frf_fits(data):
    w, H = data
    names = ("frequency", "frf")
    _check("identify.half_power", lambda: identify.half_power(w, H), names)
    _check("identify.fit_frf", lambda: identify.fit_frf(w, H), names)
    _check("identify.fit_frf(residuals=True)", lambda: identify.fit_frf(w, H, residuals=True),
           names)
    _check("identify.fit_modes", lambda: identify.fit_modes(w, H, 1), names + ("modes",))


@SETTINGS
@given(record=decay(), noise=st.sampled_from([0.0, 1e-3, 1.0]))
def test_frf_estimates(record, noise):
    # a decay record as the response to an impulse-like force at its first sample
    t, x = record
    force = np.zeros(np.shape(x))
    if force.size:
        force[0] = 1.0
    force = force + noise * np.random.default_rng(0).standard_normal(force.shape)
    _check("frf.estimate_frf", lambda: frf.estimate_frf(t, force, x, window="boxcar"),
           ("t", "force", "response", "segment"))


@settings(max_examples=25, suppress_health_check=[HealthCheck.too_slow], deadline=None)
@given(m=st.one_of(scales, spoils), k=st.one_of(scales, spoils), c=st.one_of(scales, spoils),
       q0=st.one_of(st.just(0.0), spoils))
def test_lagrange_models(m, k, c, q0):
    import sympy as sp

    from mechlti.lagrange import LagrangeModel

    x = sp.Function("x")(sp.Symbol("t"))
    v = x.diff(sp.Symbol("t"))
    names = ("kinetic", "potential", "dissipation", "coordinates", "equilibrium", "mass",
             "stiffness", "x")
    model = _check("LagrangeModel", lambda: LagrangeModel(
        [x], sp.Rational(1, 2) * sp.Float(m) * v**2, sp.Rational(1, 2) * sp.Float(k) * x**2,
        sp.Rational(1, 2) * sp.Float(c) * v**2, time=sp.Symbol("t")), names)
    if model is not None:
        _check("LagrangeModel.linearize", lambda: model.linearize({x: q0}), names)


# ---------------------------------------------------------------------------------------
# what the sweep found, pinned deterministically (each fails on the code before its fix)
# ---------------------------------------------------------------------------------------


def test_complex_modes_of_a_state_matrix_with_huge_entries():
    # scipy.linalg.eig returns -1.49e138 for the fast eigenvalue of [[0, 1], [-1, -1e150]]
    modes = modal.complex_modes([[0.0, 1.0], [-1.0, -1e150]])
    assert modes.eigenvalues[-1].real == pytest.approx(-1e150, rel=1e-15)
    # on a system, the slow eigenvalue (-1e-150) is below the solver's resolution: warned
    system = MultiDofSystem([[1e-301]], [[1e-151]], [[1e-301]])
    with pytest.warns(MechltiWarning, match="below the eigensolver's resolution"):
        system.complex_modes()


def test_extreme_but_representable_systems():
    M, K = np.array([[2.0, 0.5], [0.5, 3.0]]), np.array([[4.0, -1.0], [-1.0, 5.0]])
    reference = MultiDofSystem(M, np.zeros((2, 2)), K).natural_frequencies
    for scale in (1e-301, 1e300):
        tiny = MultiDofSystem(M * scale, np.zeros((2, 2)), K * scale)
        np.testing.assert_allclose(tiny.natural_frequencies, reference, rtol=1e-14)
        with np.errstate(all="raise"):
            modes = tiny.modes()
        np.testing.assert_allclose(modes.natural_frequencies, reference, rtol=1e-14)
    with pytest.raises(ValueError, match="stiffness/mass ratio"):
        MultiDofSystem([[1e-301]], [[0.0]], [[1e19]])  # omega^2 = 1e320
    with pytest.raises(ValueError, match="damping/mass ratio"):
        MultiDofSystem([[1e-301]], [[1e308]], [[1e-301]])
    # a symmetric matrix with entries near the float64 limit is symmetric
    big = MultiDofSystem([[1e308, 1e307], [1e307, 1e308]], np.zeros((2, 2)),
                         [[1e308, -1e307], [-1e307, 1e308]])
    assert big.mass[0, 0] == 1e308 and big.natural_frequencies[0] == pytest.approx(1.0, rel=0.2)
    # and the state matrix keeps headroom: M^-1 C past 1e300 is refused by name
    with pytest.raises(ValueError, match="damping/mass ratio 1e\\+308/1.0 is past 1e\\+300"):
        MultiDofSystem([[1.0]], [[1e308]], [[1.0]])


def test_overflowing_outputs_are_refused_by_name():
    system = MultiDofSystem([[1e-301]], [[0.0]], [[1e-301]])  # wn = 1, input gain 1e301
    T = 1e-3
    phi, gamma = discrete.zoh(system, T)  # B enters the exponential scaled: no overflow
    np.testing.assert_allclose(gamma.ravel(), [2 * np.sin(T / 2) ** 2 / 1e-301, np.sin(T) / 1e-301],
                               rtol=1e-12)
    with pytest.raises(ValueError, match="sampling_time 1e\\+20 s spans 1e\\+20 radians"):
        discrete.zoh(system, 1e20)
    with pytest.raises(ValueError, match="sampling_time 1e\\+20 s .* A T or B T overflows"):
        discrete.zoh(MultiDofSystem([[1.0]], [[0.0]], [[1e300]]), 1e20)
    with pytest.raises(ValueError, match="the response is outside the float64 range.*scale u"):
        discrete.simulate(system, 1e-3, np.full(5, 1e308))
    M = np.array([[2.33e-301, 6.67e-302], [6.67e-302, 6.21e-301]])
    with pytest.raises(ValueError, match="the FRF is outside the float64 range.*frequency"):
        MultiDofSystem(M, np.zeros((2, 2)), M).frf(np.array([1.0 + 1e-9, 2.0]))  # near wn = 1
    # the modal route at an undamped natural frequency says what the direct route says
    two = MultiDofSystem(np.eye(2), np.zeros((2, 2)), [[2.0, -1.0], [-1.0, 2.0]])
    for method in ("direct", "modal"):
        with pytest.raises(ValueError, match="dynamic stiffness is singular"):
            two.frf(np.array([0.5, 1.0]), method=method)


def test_modal_helpers_are_scale_free():
    shapes = np.array([[1.0, 1.0], [1.0, -1.0]])
    expected = modal.mac(shapes, shapes)
    for a, b in ((1e200, 1e200), (1e-200, 1e200), (1e-300, 1.0)):
        np.testing.assert_allclose(modal.mac(a * shapes, b * shapes), expected, atol=1e-15)
    with pytest.raises(ValueError, match="shapes_a must be a non-empty"):
        modal.mac([[1.0, 2.0], [3.0]], shapes)
    alpha, beta = modal.rayleigh_coefficients([1e-300, 1e308], [0.02, 0.05])
    assert alpha == pytest.approx(2 * 1e-300 * 0.02, rel=1e-12)
    assert beta == pytest.approx(2 * 0.05 / 1e308, rel=1e-12)
    a2, b2 = modal.rayleigh_coefficients([10.0, 100.0], [0.02, 0.02])  # the docstring's case
    assert (a2, b2) == pytest.approx((0.3636363636363636, 0.00036363636363636), rel=1e-13)
    with pytest.raises(ValueError, match="the damping matrix is outside.*damping_ratios"):
        modal.modal_damping([[1e-301]], [[1e-301]], [1e308])


@pytest.mark.parametrize("scale", [1e-294, 1e-150, 1.0, 1e156])
def test_frf_methods_do_not_depend_on_the_scale_of_the_data(scale):
    w = np.linspace(5.0, 15.0, 400)
    H = 1.0 / (100.0 - w**2 + 2j * 0.03 * 10.0 * w)
    with np.errstate(all="raise"):
        hp = identify.half_power(w, scale * H)
        fit = identify.fit_frf(w, scale * H)
    assert hp.damping_ratio == pytest.approx(0.03, rel=1e-3)
    assert hp.peak_magnitude == pytest.approx(scale * np.max(np.abs(H)), rel=1e-3)
    assert fit.damping_ratio == pytest.approx(0.03, rel=1e-9)
    assert fit.modal_constant == pytest.approx(scale, rel=1e-9)


def test_free_decay_search_stays_in_the_range_the_record_can_determine():
    # eight samples over 37,700 s of a 1e-3 rad/s mode: the search used to run ln(wn) past
    # 709 and stop with an OverflowError
    t = np.linspace(0.0, 12 * np.pi / 1e-3, 8)
    x = sdof.free_response(1e-3, 0.3, t, 1.0, 0.0)
    noisy = x + np.ptp(x) * np.random.default_rng(0).standard_normal(8)  # an SVD failed here
    for record in (x, noisy):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", MechltiWarning)
            fit = identify.fit_free_decay(t, record)
        assert np.isfinite(fit.natural_frequency) and np.isfinite(fit.damping_ratio)


def test_a_huge_mass_linearises():
    import sympy as sp

    from mechlti.lagrange import LagrangeModel

    t = sp.Symbol("t")
    x = sp.Function("x")(t)
    model = LagrangeModel([x], sp.Float(1e308) / 2 * x.diff(t) ** 2, x**2 / 2, time=t)
    with np.errstate(all="raise"):
        lin = model.linearize({x: 0.0})
    assert lin.mass[0, 0] == 1e308


def test_the_sweeps_ran():
    # every swept call was reached, many times (pytest keeps file order)
    expected = {"MultiDofSystem", "MultiDofSystem.modes", "MultiDofSystem.frf", "discrete.zoh",
                "discrete.simulate", "modal.mac", "modal.modal_damping",
                "identify.fit_free_decay", "identify.fit_decrement", "identify.fit_frf",
                "identify.half_power", "LagrangeModel.linearize", "identify.fit_modes",
                "frf.estimate_frf"}
    assert expected <= set(CALLS), expected - set(CALLS)
    assert all(CALLS[name] >= 10 for name in expected), CALLS


if __name__ == "__main__":  # pragma: no cover
    pytest.main([__file__, "-q"])


def test_what_randomised_sweeps_found():
    # found by running the sweeps under random hypothesis seeds; each pinned here
    from mechlti import sdof, shock

    with pytest.raises(ValueError, match="transition matrix .* grows for t < 0.*t=-1.0"):
        sdof.transition_matrix(697.0, 1.0, -1.0)  # e^(697): past float64
    assert np.isfinite(sdof.transition_matrix(2.0, 0.5, -1.0)).all()  # a modest t < 0 works
    # the ramp's late limit t/wn^2 - 2 zeta/wn^3 past float64: refused, not inf - inf
    with pytest.raises(ValueError, match="unit ramp response is outside the float64 range"):
        sdof.ramp_response(1.821755850743627e-220, 1.0, 5.489209762064481e+222)
    # Miles: f S = 1e308 and 1/zeta = 4.5e310 overflowed on the way to a representable rms
    assert shock.miles_rms(1e154, 1.0, 1e154) == pytest.approx(1e154 * np.sqrt(np.pi / 4))
    assert shock.miles_rms(1.0, 2.2250738585e-311, 1.0) == pytest.approx(
        np.sqrt(np.pi / 4) / np.sqrt(2.2250738585e-311), rel=1e-9)
    # a defective state matrix (a rigid-body mode of a free mass): warned, not inf
    with pytest.warns(MechltiWarning, match="defective"):
        modes = MultiDofSystem([[1.0]], [[0.0]], [[0.0]]).complex_modes()
    assert np.all(np.isfinite(modes.left))
    with pytest.raises(ValueError, match="frequency squared times mass overflows"):
        MultiDofSystem([[1.0]], [[0.0]], [[-1.0]]).frf(np.array([1e300, 2e300]),
                                                       method="direct")
    # a noise-free decay near 1e308: the decrement's noise floor is rounding, not zero
    t = np.linspace(0.0, 12 * np.pi, 400)
    d = identify.fit_decrement(t, 1e300 * sdof.free_response(1.0, 0.01, t, 1.0, 0.0))
    assert d.damping_ratio == pytest.approx(0.01, rel=1e-3)
    # a spike is not a resonance
    w = np.linspace(0.0, 0.002, 8)
    with pytest.raises(ValueError, match="frf has a spike"):
        identify.half_power(w, np.r_[1e-144, -1.0, 1e-144 * np.ones(6)] + 0j)
