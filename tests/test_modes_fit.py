"""identify.fit_modes and stabilisation_diagram: several modes at once, on synthetic FRFs
with known modes, on records simulated from an n-dof system, and on the measured records
of vibration-toolbox (tests/data/vibration_toolbox, MIT licence), against sdypy-EMA."""

import os
import warnings

import numpy as np
import pytest
from conftest import REPO

from mechlti import MechltiWarning, MultiDofSystem, discrete, frf, identify, modal

DATA = os.path.join(REPO, "tests", "data", "vibration_toolbox")


def load(name):
    with np.load(os.path.join(DATA, name + ".npz")) as d:
        return {k: d[k] for k in d.files}


def ema_model(f, H, band, approx):
    """sdypy-EMA's LSCF on the same FRF and band, its poles picked nearest ``approx`` [Hz]."""
    ema = pytest.importorskip("sdypy.EMA")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        m = ema.Model(frf=H[None, :], freq=f, lower=band[0], upper=band[1], pol_order_high=40,
                      frf_type="receptance")
        m.get_poles(show_progress=False)
        m.select_closest_poles(approx, f_window=5)
    return m


def modal_sum(w, wn, zeta, A, lower=0.0, upper=0.0):
    """Receptances sum_r A_r / (wn_r^2 - w^2 + 2j zeta_r wn_r w) - L/w^2 + U, (F, p)."""
    den = wn[None, :] ** 2 - w[:, None] ** 2 + 2j * (zeta * wn)[None, :] * w[:, None]
    return (A[None, :, :] / den[:, None, :]).sum(axis=-1) - lower / w[:, None] ** 2 + upper


def test_two_close_modes_at_three_points_with_out_of_band_modes_and_noise():
    # modes 1 % apart, three response points; a mode below and one above the band that
    # the residual terms must absorb; 0.5 % complex noise
    rng = np.random.default_rng(8)
    wn = np.array([99.5, 100.5])
    zeta = np.array([0.004, 0.006])
    shapes = np.array([[1.0, 0.8], [0.6, -1.0], [-0.4, 0.5]])
    A = shapes * shapes[0]  # driving point at point 0: A_or = phi_o phi_ref
    w = np.linspace(90.0, 110.0, 1601)
    H = modal_sum(w, wn, zeta, A)
    H += modal_sum(w, np.array([20.0, 400.0]), np.array([0.01, 0.01]),
                   np.array([[0.5, 3.0], [0.2, -2.0], [0.1, 1.0]]) * 1.0)
    H *= 1 + 0.005 * (rng.standard_normal(H.shape) + 1j * rng.standard_normal(H.shape))
    fit = identify.fit_modes(w, H, 2)
    assert fit.quality == "ok"
    np.testing.assert_allclose(fit.natural_frequencies, wn, rtol=2e-5)
    np.testing.assert_allclose(fit.damping_ratios, zeta, rtol=0.02)
    np.testing.assert_allclose(fit.modal_constants.real, A, rtol=0.02, atol=0.01)
    assert np.all(np.diag(fit.mac(shapes)) > 0.999)
    assert fit.relative_residual < 0.01
    # the model reproduces the data; the single-mode fit on the same band says it cannot
    assert np.max(np.abs(fit.model(w) - H)) < 0.02 * np.max(np.abs(H))
    with pytest.warns(MechltiWarning, match="single mode leaves"):
        identify.fit_frf(w, H[:, 1])  # the point where the two modes have opposite signs


def test_the_stabilisation_diagram_separates_physical_and_noise_poles():
    rng = np.random.default_rng(9)
    w = np.linspace(50.0, 150.0, 1001)
    H = modal_sum(w, np.array([80.0, 120.0]), np.array([0.01, 0.02]), np.array([[1.0, 1.0]]))
    H *= 1 + 0.01 * (rng.standard_normal(H.shape) + 1j * rng.standard_normal(H.shape))
    d = identify.stabilisation_diagram(w, H, max_order=30)
    assert set(np.unique(d.orders)) == set(range(2, 31, 2))
    stable = d.stable
    for true in (80.0, 120.0):  # a stable pole at (nearly) every order from 8 on
        near = np.abs(d.natural_frequencies - true) < 0.2
        assert len(set(d.orders[near & stable])) >= 10
    # most stable poles are the physical ones, and a noise pole that happens to be stable
    # at one order does not stay so: none persists at three orders
    physical = np.min(np.abs(d.natural_frequencies[stable][:, None]
                             - np.array([80.0, 120.0])[None, :]), axis=1) < 0.5
    assert physical.mean() > 0.8
    noise = d.natural_frequencies[stable][~physical]
    assert all(np.sum(np.abs(noise - f) < 0.01 * f) < 3 for f in noise)


def test_end_to_end_from_simulated_records_of_a_three_dof_chain():
    # random force at dof 0 of a 3-dof chain with Rayleigh damping; H1 from the simulated
    # records at every dof; the modes against the system's own (normal_modes)
    M = np.diag([2.0, 1.5, 1.0])
    K = 1e4 * np.array([[2.0, -1.0, 0.0], [-1.0, 2.0, -1.0], [0.0, -1.0, 1.0]])
    a, b = modal.rayleigh_coefficients([40.0, 160.0], [0.02, 0.02])
    system = MultiDofSystem(M, modal.rayleigh_damping(M, K, a, b), K, input_matrix=[1, 0, 0])
    truth = system.modes()
    T, N = 2e-3, 2**18
    u = np.random.default_rng(10).standard_normal(N)
    y = discrete.simulate(system, T, u).outputs
    est = frf.estimate_frf(np.arange(N) * T, u, y, segment=8192)
    fit = identify.fit_modes(est.frequency, est.frf[:, :, 0], 3, band=(20.0, 200.0))
    assert fit.quality == "ok"
    np.testing.assert_allclose(fit.natural_frequencies, truth.natural_frequencies, rtol=2e-3)
    np.testing.assert_allclose(fit.damping_ratios, truth.damping_ratios, rtol=0.1)
    assert np.all(np.diag(fit.mac(truth.shapes)) > 0.99)


def test_case1_one_mode_near_212_hz_agrees_with_fit_frf_and_sdypy_ema():
    d = load("case1")
    f, H = d["frequency_hz"].astype(float), d["frf"]
    fit = identify.fit_modes(f, H, 1, band=(150.0, 300.0), hz=True)
    single = identify.fit_frf(f, H, band=(150.0, 300.0), hz=True)
    assert fit.quality == "ok" and single.quality == "ok"
    fn = fit.natural_frequencies[0] / (2 * np.pi)
    assert fn == pytest.approx(212.09, abs=0.01)
    # the FRF's step is 0.3125 Hz: the two fits agree far inside it, and in zeta to 1 %
    assert fn == pytest.approx(single.natural_frequency / (2 * np.pi), abs=0.005)
    assert fit.damping_ratios[0] == pytest.approx(single.damping_ratio, rel=0.01)
    m = ema_model(f, H, (150, 300), [212.0])
    # sdypy-EMA's LSCF pole: 212.082 Hz, zeta 0.000828 (the unrefined pole; mechlti's is
    # refined by least squares): within a tenth of the frequency step, and 6 % in zeta
    assert m.nat_freq[0] == pytest.approx(fn, abs=0.03)
    assert m.nat_xi[0] == pytest.approx(fit.damping_ratios[0], rel=0.06)
    # and its LSFD residue R of R/(jw - lambda) + conj: |R| to 1 %, the imaginary part
    # (the one classical damping leaves) to 0.1 %
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        _, residue = m.get_constants(whose_poles="own", FRF_ind="all")
    assert abs(fit.residues[0, 0]) == pytest.approx(abs(residue[0, 0]), rel=0.01)
    assert fit.residues[0, 0].imag == pytest.approx(residue[0, 0].imag, rel=1e-3)


def test_case2_two_modes_093_hz_apart_are_not_resolved_and_it_says_why():
    # the modes near 192.5 and 193.4 Hz have half-power bandwidths (about 0.15 Hz) below
    # the FRF's 0.3125 Hz step, and the coherence there is 0.1 to 0.5: no fit can separate
    # them from this FRF. fit_modes warns, naming the resolution; sdypy-EMA's LSCF returns
    # one pole for both.
    d = load("case2")
    f, H = d["frequency_hz"].astype(float), d["frf"]
    with pytest.warns(MechltiWarning, match="does not resolve them") as caught:
        fit = identify.fit_modes(f, H, 2, band=(180.0, 205.0), hz=True)
    assert fit.quality != "ok" and "relative residual" in str(caught[0].message)
    with pytest.warns(MechltiWarning, match="ended at its bound 0.*single mode leaves"):
        identify.fit_frf(f, H, band=(180.0, 205.0), hz=True)
    m = ema_model(f, H, (180, 205), [192.5, 193.4])
    assert m.nat_freq[0] == pytest.approx(m.nat_freq[1], abs=1e-9)


def arx_modes(x, f, dt):
    """An independent check: ARX(2, 2) least squares x[k] = a1 x[k-1] + a2 x[k-2] + b0 f[k]
    + b1 f[k-1] + b2 f[k-2] on the time record, and its discrete poles mapped by ln z / dt."""
    rows = np.column_stack([x[1:-1], x[:-2], f[2:], f[1:-1], f[:-2]])
    theta, *_ = np.linalg.lstsq(rows, x[2:], rcond=None)
    resid = np.linalg.norm(rows @ theta - x[2:]) / np.linalg.norm(x[2:])
    z = np.roots([1.0, -theta[0], -theta[1]]).astype(complex)
    lam = np.log(z[z.imag > 0][0]) / dt
    return abs(lam), -lam.real / abs(lam), resid


def test_frf_data1_estimate_then_fit_against_a_parametric_model_of_the_time_record():
    d = load("frf_data1")
    x, force, dt = d["x"], d["f"], float(d["dt"][0])
    wn, zeta, resid = arx_modes(x, force, dt)
    assert resid < 1e-12  # the record is noise-free: the ARX(2, 2) model is exact
    assert wn == pytest.approx(4.99899, abs=1e-5) and zeta == pytest.approx(0.048768, abs=1e-6)
    t = np.arange(x.size) * dt
    # one block (no averaging): the leakage of a random record dominates; the fit says
    # so (zeta 19 % off here, and the single-mode fit_frf 95 % off)
    one = frf.estimate_frf(t, force, x, window="boxcar")
    with pytest.warns(MechltiWarning, match="relative residual"):
        bad = identify.fit_modes(one.frequency, one.frf, 1)
    assert abs(bad.damping_ratios[0] / zeta - 1) > 0.1
    # Welch H1, three 512-sample Hann segments: 1.5 % in zeta, 0.2 % in wn
    est = frf.estimate_frf(t, force, x, segment=512)
    fit = identify.fit_modes(est.frequency, est.frf, 1)
    assert fit.natural_frequencies[0] == pytest.approx(wn, rel=2e-3)
    assert fit.damping_ratios[0] == pytest.approx(zeta, rel=0.02)


@pytest.mark.parametrize("args, kwargs, match", [
    ((np.linspace(1, 10, 50), np.ones(50) + 0j, 20), {}, "modes 20 is more than"),
    ((np.linspace(1, 10, 50), np.ones(50) + 0j, 1), {"band": (20.0, 30.0)},
     "band \\(20.0, 30.0\\) lies outside the data"),
    ((np.linspace(1, 10, 50), np.ones(50), 1), {}, "frf must be complex"),
    ((np.linspace(1, 10, 50), np.ones(49) + 0j, 1), {}, "frf must be \\(F,\\) or"),
    ((np.linspace(1, 10, 50), np.ones(50) + 0j, 0), {}, "modes must be a whole number"),
    ((np.linspace(1, 10, 50), np.zeros(50) + 0j, 1), {}, "frf is zero everywhere"),
    ((np.linspace(1, 10, 50), np.ones(50) + 0j, 1), {"max_order": 100}, "max_order 100 needs"),
])
def test_bad_input_is_named(args, kwargs, match):
    with pytest.raises(ValueError, match=match):
        identify.fit_modes(*args, **kwargs)


@pytest.mark.parametrize("kind, p", [("receptance", 0), ("mobility", 1), ("accelerance", 2)])
def test_single_mode_fit_with_residual_terms(kind, p):
    # one mode in the band, one below and one above: without residual terms the fit is
    # biased; with them it recovers the in-band mode and the terms' values
    w = np.linspace(80.0, 120.0, 801)
    jw = (1j * w) ** p
    inband = 2.0 / (100.0**2 - w**2 + 2j * 0.01 * 100.0 * w)
    L, U = 0.5 + 0.1j, 3e-5 - 1e-6j
    H = (inband - L / w**2 + U) * jw
    plain = identify.fit_frf(w, H, kind=kind)
    fit = identify.fit_frf(w, H, kind=kind, residuals=True)
    assert fit.natural_frequency == pytest.approx(100.0, rel=1e-10)
    assert fit.damping_ratio == pytest.approx(0.01, rel=1e-8)
    assert fit.modal_constant == pytest.approx(2.0, rel=1e-8)
    assert fit.lower_residual == pytest.approx(L, rel=1e-6)
    assert fit.upper_residual == pytest.approx(U, rel=1e-6)
    assert np.max(np.abs(fit.model(w) - H)) < 1e-9 * np.max(np.abs(H))
    # without them the out-of-band modes stay in the residual (about 1 %) and bias wn
    assert plain.relative_residual > 5e-3 and fit.relative_residual < 1e-9
    assert abs(plain.natural_frequency / 100.0 - 1) > 1e-5
