"""mechlti.identify: the logarithmic decrement (Eqs. 2.26 to 2.29)."""

import numpy as np
import pytest

# ---------------------------------------------------------------------------------------
# free-decay records
# ---------------------------------------------------------------------------------------
from mechlti import (
    identify,
    sdof,  # noqa: E402
)

RNG = np.random.default_rng(2024)


def decay_record(zeta, snr_db, *, wn=2 * np.pi, offset=0.2, samples_per_period=40, phase=0.3,
                 rng=RNG):
    """A free decay from x = 1 at rest, starting `phase` of a period into the motion
    (mid-cycle), with a static offset and white noise at the given SNR over the record,
    sampled at `samples_per_period` per undamped period, until the envelope is down to 1 %
    (at least two periods, at most 400)."""
    dt = 2 * np.pi / (samples_per_period * wn)
    slow = zeta if zeta < 1 else 1 / (zeta + np.sqrt(zeta**2 - 1))
    duration = np.clip(np.log(100) / (slow * wn), 2 * 2 * np.pi / wn, 400 * 2 * np.pi / wn)
    t = np.arange(0, duration, dt)
    x = sdof.free_response(wn, zeta, t + phase * 2 * np.pi / wn, 1.0, 0.0)
    noise = np.sqrt(np.mean(x**2)) * 10 ** (-snr_db / 20) if np.isfinite(snr_db) else 0.0
    return t, x + offset + noise * rng.standard_normal(t.size)


@pytest.mark.parametrize("zeta, snr, tol", [(z, 40, 0.02) for z in (0.001, 0.01, 0.05, 0.1, 0.2)]
                         + [(z, 20, 0.10) for z in (0.001, 0.01, 0.05, 0.1)])
def test_fit_decrement_round_trip(zeta, snr, tol):
    # the accuracy targets: zeta within 2 % (40 dB) and 10 % (20 dB), wn within 0.5 %.
    # At 20 dB a decay with zeta = 0.2 keeps only 4 half cycles above the noise, too few
    # for wn to 0.5 %: fit_free_decay is the method there (tested below)
    for _ in range(2):
        t, x = decay_record(zeta, snr)
        r = identify.fit_decrement(t, x)
        assert r.damping_ratio == pytest.approx(zeta, rel=tol)
        assert r.natural_frequency == pytest.approx(2 * np.pi, rel=0.005)
        assert r.offset == pytest.approx(0.2, abs=0.05)
        assert r.damping_ratio_std > 0


def test_fit_decrement_noise_free():
    # the window model e^(-sigma tau)(a cos + b sin) + c is then exact; period and decay
    # rate are refined by four fixed-point passes, which leaves about 1e-5. (At zeta = 0.5
    # a record down to 1 % holds two cycles: too few whole windows, a clear error instead)
    for zeta in (0.001, 0.05, 0.3):
        t, x = decay_record(zeta, np.inf)
        r = identify.fit_decrement(t, x)
        assert r.damping_ratio == pytest.approx(zeta, rel=1e-4)
        assert r.natural_frequency == pytest.approx(2 * np.pi, rel=1e-5)


def test_fit_decrement_coarse_sampling_and_cycles():
    t, x = decay_record(0.02, 40, samples_per_period=8)
    r = identify.fit_decrement(t, x)
    assert r.damping_ratio == pytest.approx(0.02, rel=0.02)
    # Eq. 2.29 with peaks N cycles apart, as the book does
    t, x = decay_record(0.05, np.inf)
    r = identify.fit_decrement(t, x, cycles=3)
    assert r.damping_ratio == pytest.approx(0.05, rel=1e-6) and "Eq. 2.29" in r.method
    assert "decrement" in str(r) and r.to_dict()["peaks_used"] == 2


def test_landing_gear_record():
    # Ex. 2.3.2: a decay at 1 Hz whose second peak is 5 % of the first -> zeta 0.4304
    from mechlti.tour import landing_gear_study

    s = landing_gear_study().system
    t = np.linspace(0, 3, 3001)
    x = s.free_response(t, -0.20246, 10.0)
    r = identify.fit_decrement(t, x, cycles=1)
    assert r.damping_ratio == pytest.approx(0.4304, abs=5e-5)
    assert r.damped_frequency == pytest.approx(2 * np.pi, rel=1e-6)


@pytest.mark.parametrize("zeta", [0.001, 0.01, 0.1, 0.3, 0.6, 0.9])
def test_fit_free_decay_round_trip_40db(zeta):
    # at zeta = 0.9 (400 samples per period) the Cramer-Rao bound on wn is 0.73 %: wn is
    # held to 4 bound-sigmas there, 0.5 % elsewhere
    spp = 400 if zeta > 0.6 else 40
    t, clean = decay_record(zeta, np.inf, samples_per_period=spp)
    wn_tol = 4 * cramer_rao_wn(t, clean, zeta, 40) if zeta > 0.6 else 0.005
    for _ in range(2):
        t, x = decay_record(zeta, 40, samples_per_period=spp)
        f = identify.fit_free_decay(t, x)
        assert f.damping_ratio == pytest.approx(zeta, rel=0.02)
        assert f.natural_frequency == pytest.approx(2 * np.pi, rel=wn_tol)
        assert f.offset == pytest.approx(0.2, abs=0.01)


def cramer_rao_wn(t, x, zeta, snr_db, wn=2 * np.pi, phase=0.3):
    """Cramer-Rao bound on the relative standard deviation of wn for a decay_record: the
    Fisher information of (wn, zeta, x0, v0, offset) under white noise, the model built
    independently of mechlti from scipy's matrix exponential."""
    from scipy.linalg import expm

    def model(p):
        w, z, x0, v0, c = p
        A = np.array([[0.0, 1.0], [-w * w, -2 * z * w]])
        return c + np.array([(expm(A * tk) @ [x0, v0])[0] for tk in t])

    A = np.array([[0.0, 1.0], [-wn * wn, -2 * zeta * wn]])
    x0, v0 = expm(A * phase * 2 * np.pi / wn) @ [1.0, 0.0]  # the state where the record starts
    p = np.array([wn, zeta, x0, v0, 0.2])
    J = np.empty((t.size, 5))
    for i in range(5):
        d = np.zeros(5)
        d[i] = 1e-6 * max(abs(p[i]), 1e-3)
        J[:, i] = (model(p + d) - model(p - d)) / (2 * d[i])
    sigma = np.sqrt(np.mean((x - 0.2) ** 2)) * 10 ** (-snr_db / 20)  # x: the clean record
    return float(np.sqrt(sigma**2 * np.linalg.inv(J.T @ J)[0, 0])) / wn


@pytest.mark.parametrize("zeta", [0.001, 0.01, 0.1, 0.3, 0.6, 0.9])
def test_fit_free_decay_round_trip_20db(zeta):
    # zeta within 10 %; wn within 0.5 % where the record holds that much information. The
    # Cramer-Rao bound of these records (an unbiased estimator can do no better) is a
    # relative std of wn of 0.004 % at zeta = 0.01, 0.12 % at 0.1, 0.56 % at 0.3, 0.35 % at
    # 0.6 (400 samples per period) and 7.3 % at 0.9: a 0.5 % target cannot be met there
    # by any method. The fit is held to max(0.5 %, 4 bound-sigmas) and to its own reported
    # standard deviation, which matches the bound
    spp = 40 if zeta <= 0.3 else 400
    t, clean = decay_record(zeta, np.inf, samples_per_period=spp)
    crb = cramer_rao_wn(t, clean, zeta, 20) if zeta >= 0.3 else 0.0
    for _ in range(2):
        t, x = decay_record(zeta, 20, samples_per_period=spp)
        f = identify.fit_free_decay(t, x)
        assert f.damping_ratio == pytest.approx(zeta, rel=0.10)
        assert f.natural_frequency == pytest.approx(2 * np.pi, rel=max(0.005, 4 * crb))
        if zeta >= 0.3:
            assert 0.7 < f.natural_frequency_std / (2 * np.pi) / crb < 1.4


@pytest.mark.parametrize("zeta, runs", [(0.3, 40), (0.9, 20)])
def test_fit_free_decay_reaches_the_cramer_rao_bound(zeta, runs):
    # Monte Carlo at 20 dB: the spread of the fitted wn is the bound's, so nothing better
    # is to be had from these records. (Before the grid of starts was used for heavily
    # damped records, one zeta = 0.9 record in five landed on a local minimum at 30 wn.)
    rng = np.random.default_rng(7)
    errors = []
    for _ in range(runs):
        t, x = decay_record(zeta, 20, samples_per_period=40 if zeta <= 0.3 else 400, rng=rng)
        errors.append(identify.fit_free_decay(t, x).natural_frequency / (2 * np.pi) - 1)
    t, x = decay_record(zeta, np.inf, samples_per_period=40 if zeta <= 0.3 else 400)
    crb = cramer_rao_wn(t, x, zeta, 20)
    rms = float(np.sqrt(np.mean(np.square(errors))))
    # the rms of n draws is within about +-sqrt(2/n) of sigma: 0.5 to 1.6 is 3 such widths
    assert 0.5 * crb < rms < 1.6 * crb, (rms, crb)


@pytest.mark.parametrize("zeta", [0.0, 0.4, 1.0, 1.0 + 1e-9, 1.7, 6.0])
def test_fit_free_decay_every_regime(zeta):
    # noise-free (and 60 dB) records from an initial state that excites both modes
    t = np.linspace(0, 4, 800)
    x = 0.05 + sdof.free_response(3.0, zeta, t, 0.5, -4.0)
    f = identify.fit_free_decay(t, x)
    assert f.damping_ratio == pytest.approx(zeta, rel=1e-6, abs=1e-9)
    assert f.natural_frequency == pytest.approx(3.0, rel=1e-6)
    assert (f.x0, f.v0, f.offset) == pytest.approx((0.5, -4.0, 0.05), rel=1e-6, abs=1e-9)
    assert f.r_squared == pytest.approx(1.0)
    np.testing.assert_allclose(f.model(t), x, atol=1e-8)
    if zeta > 1:
        noisy = x + 1e-3 * np.std(x) * RNG.standard_normal(t.size)
        g = identify.fit_free_decay(t, noisy)
        assert g.damping_ratio == pytest.approx(zeta, rel=0.02)
        if zeta > 1.5:
            assert g.regime == "overdamped"


def test_decay_errors_name_the_problem():
    t = np.linspace(0, 1, 200)
    with pytest.raises(ValueError, match=r"does not oscillate .* fit_free_decay"):
        identify.fit_decrement(t, sdof.free_response(10.0, 3.0, t, 1.0, 0.0))
    with pytest.raises(ValueError, match=r"shorter than one cycle"):
        identify.fit_decrement(t, np.cos(2 * np.pi * 0.3 * t) * np.exp(-0.1 * t))
    with pytest.raises(ValueError, match=r"t must be strictly increasing; got t\[2\] = 0.2 and "
                                         r"t\[3\] = 0.1"):
        identify.fit_decrement([0, 0.1, 0.2, 0.1, 0.4, 0.5, 0.6, 0.7], np.ones(8))
    with pytest.raises(ValueError, match=r"x must be finite; got nan at index 3"):
        identify.fit_free_decay(t, np.where(np.arange(200) == 3, np.nan, 1.0))
    with pytest.raises(ValueError, match=r"the record is too short: got 5 samples"):
        identify.fit_free_decay(np.arange(5.0), np.ones(5))
    with pytest.raises(ValueError, match=r"cycles must be a whole number >= 1; got 0"):
        identify.fit_decrement(t, np.cos(40 * t), cycles=0)


# ---------------------------------------------------------------------------------------
# FRFs
# ---------------------------------------------------------------------------------------


def frf(w, wn, zeta, power, A=0.5):
    return A * (1j * w) ** power / (wn**2 - w**2 + 2j * zeta * wn * w)


@pytest.mark.parametrize("kind, power", [("receptance", 0), ("mobility", 1), ("accelerance", 2)])
@pytest.mark.parametrize("zeta", [0.005, 0.05, 0.2])
def test_half_power_exact_relations(kind, power, zeta):
    w = np.linspace(2, 30, 20001)
    r = identify.half_power(w, frf(w, 10.0, zeta, power), kind=kind)
    assert r.natural_frequency == pytest.approx(10.0, rel=1e-6)
    assert r.damping_ratio == pytest.approx(zeta, rel=1e-4)
    # the textbook (w2 - w1) / (2 w_peak) is biased by about zeta^2 for a receptance
    if kind == "receptance" and zeta == 0.2:
        assert r.damping_ratio_approximate / zeta - 1 > 0.02


def test_half_power_coarse_grid_and_hz():
    # a handful of points across the peak; the frequency in Hz
    f = np.linspace(1.0, 2.2, 61)
    H = frf(2 * np.pi * f, 2 * np.pi * 1.6, 0.02, 0)
    r = identify.half_power(f, H, hz=True)
    assert r.natural_frequency == pytest.approx(2 * np.pi * 1.6, rel=2e-4)
    assert r.damping_ratio == pytest.approx(0.02, rel=0.02)


@pytest.mark.parametrize("kind, power", [("receptance", 0), ("mobility", 1), ("accelerance", 2)])
def test_fit_frf_with_noise(kind, power):
    w = np.linspace(1, 40, 400)
    for zeta in (0.01, 0.1, 0.6):
        H = frf(w, 12.0, zeta, power)
        noisy = H + 0.01 * np.abs(H).max() * (RNG.standard_normal(w.size)
                                               + 1j * RNG.standard_normal(w.size))
        fit = identify.fit_frf(w, noisy, kind=kind)
        assert fit.natural_frequency == pytest.approx(12.0, rel=0.005)
        assert fit.damping_ratio == pytest.approx(zeta, rel=0.03)
        assert fit.modal_constant == pytest.approx(0.5, rel=0.03)
        exact = identify.fit_frf(w, H, kind=kind)
        assert exact.damping_ratio == pytest.approx(zeta, rel=1e-8)
        assert exact.relative_residual < 1e-10
    band = identify.fit_frf(w, frf(w, 12.0, 0.05, power), kind=kind, band=(8, 16))
    assert band.samples == int(np.sum((w >= 8) & (w <= 16)))


def test_frf_errors():
    w = np.linspace(1, 30, 300)
    with pytest.raises(ValueError, match=r"lower half-power point is not in the data .* fit_frf"):
        identify.half_power(w, frf(w, 10.0, 0.5, 0))
    with pytest.raises(ValueError, match=r"peak lies at the edge"):
        identify.half_power(w, frf(w, 50.0, 0.01, 0))
    with pytest.raises(ValueError, match=r"frf must be complex .*use half_power"):
        identify.fit_frf(w, np.abs(frf(w, 10.0, 0.1, 0)))
    with pytest.raises(ValueError, match=r"kind must be one of \('receptance', 'mobility', "
                                         r"'accelerance'\); got 'inertance'"):
        identify.fit_frf(w, frf(w, 10.0, 0.1, 0), kind="inertance")
    with pytest.raises(ValueError, match=r"band must be \(low, high\) with low < high"):
        identify.fit_frf(w, frf(w, 10.0, 0.1, 0), band=(20, 10))


def test_short_heavily_damped_record_says_use_the_fit():
    t, x = decay_record(0.5, np.inf)
    with pytest.raises(ValueError, match=r"too few for a decrement .*fit_free_decay"):
        identify.fit_decrement(t, x)


# ---------------------------------------------------------------------------------------
# fits of nothing warn and carry a quality flag
# ---------------------------------------------------------------------------------------


def _fits_of_nothing():
    rng = np.random.default_rng(0)
    t = np.linspace(0, 10, 2000)
    return t, {
        "white noise": (rng.standard_normal(t.size), "explains only"),
        "step": (np.where(t > 5, 1.0, 0.0) + 1e-3 * rng.standard_normal(t.size),
                 "does not determine the damping ratio"),
        "spike": (np.where(np.arange(t.size) == 700, 1.0, 0.0), "explains only"),
        "ramp": (t + 1e-3 * rng.standard_normal(t.size), "does not determine"),
        "growing": (np.exp(0.05 * t) * np.cos(2 * np.pi * t), "the record grows"),
    }


@pytest.mark.parametrize("case", ["white noise", "step", "spike", "ramp", "growing"])
def test_fit_free_decay_warns_on_records_that_are_not_decays(case):
    from mechlti import MechltiWarning

    t, cases = _fits_of_nothing()
    x, message = cases[case]
    with pytest.warns(MechltiWarning, match=message):
        fit = identify.fit_free_decay(t, x)
    assert message in fit.quality


def test_fit_frf_warns_on_two_modes_and_on_noise():
    from mechlti import MechltiWarning

    w = np.linspace(5, 15, 400)
    two = 1 / (81 - w**2 + 2j * 0.02 * 9 * w) + 1 / (100 - w**2 + 2j * 0.02 * 10 * w)
    with pytest.warns(MechltiWarning, match=r"relative residual of 0.5\d* \(another mode"):
        assert identify.fit_frf(w, two).quality != "ok"
    rng = np.random.default_rng(1)
    with pytest.warns(MechltiWarning, match=r"fit_frf: "):
        identify.fit_frf(w, rng.standard_normal(400) + 1j * rng.standard_normal(400))
    one = 1 / (81 - w**2 + 2j * 0.02 * 9 * w)
    assert identify.fit_frf(w, one).quality == "ok"  # no warning: the suite makes them errors


def test_fit_decrement_refuses_non_uniform_sampling():
    t = np.linspace(0.0, 10.0, 2001)
    x = sdof.free_response(2 * np.pi, 0.05, t, 1.0, 0.0)
    t[1000] += 0.002  # 40 % of a step
    with pytest.raises(ValueError, match=r"t must be uniformly sampled \(the decrement's period "
                                         r"estimate and windows count samples; fit_free_decay "
                                         r"takes any time stamps\); got steps from 0\.0030.* to "
                                         r"0\.00699.* s \(worst at index 999\)"):
        identify.fit_decrement(t, x)
    t[1000] -= 0.002 * (1 - 1e-4)  # 2e-5 of a step: uniform within the tolerance
    assert identify.fit_decrement(t, x).damping_ratio == pytest.approx(0.05, rel=1e-3)


@pytest.mark.parametrize("seed", range(4))
def test_long_records_start_from_sub_records(monkeypatch, seed):
    # A long, lightly damped, noisy decay whose end is mostly noise. Its starting values come
    # from fits to two short sub-records, so the search over the whole record is short:
    # the cost of a long record is a few dozen evaluations of its length, linear in it.
    from mechlti import sdof as sdof_module

    monkeypatch.setattr(identify, "START_SAMPLES", 2_000)
    rng = np.random.default_rng(seed)
    n, wn, zeta = 60_000, 10.0, 0.005
    t = np.arange(n) / 100.0  # 600 s, 95 cycles, the envelope down to e^-30
    x = 3.0 + sdof.free_response(wn, zeta, t, 1.0, 0.0) + 0.01 * rng.standard_normal(n)
    sizes = []
    real_kernel = sdof_module._Kernel

    def counting(z, wt):
        sizes.append(np.size(wt))
        return real_kernel(z, wt)

    monkeypatch.setattr(sdof_module, "_Kernel", counting)
    fit = identify.fit_free_decay(t, x)
    assert fit.quality == "ok"
    assert abs(fit.natural_frequency - wn) < 5 * fit.natural_frequency_std
    assert abs(fit.damping_ratio - zeta) < 5 * fit.damping_ratio_std
    assert fit.offset == pytest.approx(3.0, abs=1e-3)
    assert 0 < sum(s == n for s in sizes) <= 60


def test_a_long_record_of_noise_costs_a_bounded_search(monkeypatch):
    # Pure noise is the costly case: every start is tried, and each fits badly. Over the
    # whole record the search is bounded by the two sub-record starts (100 evaluations
    # each, Jacobian columns included); the full cascade of starts on the whole record
    # takes about 800 evaluations here.
    from mechlti import sdof as sdof_module

    monkeypatch.setattr(identify, "START_SAMPLES", 2_000)
    n = 60_000
    t = np.arange(n) / 1000.0
    x = np.random.default_rng(1).standard_normal(n)
    sizes = []
    real_kernel = sdof_module._Kernel
    monkeypatch.setattr(sdof_module, "_Kernel",
                        lambda z, wt: sizes.append(np.size(wt)) or real_kernel(z, wt))
    from mechlti import MechltiWarning

    with pytest.warns(MechltiWarning, match="explains only"):
        fit = identify.fit_free_decay(t, x)
    assert fit.quality != "ok"
    assert sum(s == n for s in sizes) <= 2 * 3 * 100


@pytest.mark.parametrize("zeta, long", [(0.03, True), (0.03, False), (0.2, True), (0.2, False)])
def test_decrement_on_noisy_records_with_offset_and_mid_cycle_start(zeta, long):
    # 3 % noise, a static offset, a start anywhere in the cycle; wn = 2 pi 7.3 rad/s at
    # 400 Hz; records of 30/(zeta wn) (mostly noise once the decay is over) or 4 s. The
    # period is estimated over the part of the record above the noise. Over 30 seeds each:
    # the decrement succeeds wherever fit_free_decay does, within a few of its own standard
    # deviations (the limits are the worst of 100 seeds, rounded up)
    import warnings

    from mechlti import MechltiWarning

    wn, fs = 2 * np.pi * 7.3, 400.0
    duration = 30 / (zeta * wn) if long else 4.0
    worst = {0.03: 0.04, 0.2: 0.12}[zeta]
    for seed in range(30):
        rng = np.random.default_rng(1000 + seed)
        t = np.arange(0.0, duration, 1 / fs)
        phase = rng.uniform(0.0, 2 * np.pi)
        x = sdof.free_response(wn, zeta, t + phase / wn, 1.0, 0.0)
        x = x / np.max(np.abs(x)) + 0.5 + 0.03 * rng.standard_normal(t.size)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", MechltiWarning)
            assert identify.fit_free_decay(t, x).quality == "ok"
        d = identify.fit_decrement(t, x)
        assert abs(d.damping_ratio - zeta) <= worst * zeta, (seed, d.damping_ratio)
        assert abs(d.damping_ratio - zeta) <= 5 * d.damping_ratio_std, seed
        assert d.natural_frequency == pytest.approx(wn, rel=0.03)
