"""mechlti.frf.estimate_frf: against scipy.signal, against the exact FRF of simulated
records, the bias of each estimator under noise, impact windows, and bad input."""

import warnings

import control as ct
import numpy as np
import pytest
from scipy import signal

from mechlti import MechltiWarning, MultiDofSystem, SecondOrderSystem, discrete, frf


def white(n, seed, channels=None):
    rng = np.random.default_rng(seed)
    return rng.standard_normal(n if channels is None else (channels, n))


def discrete_frf(system, T, w):
    """The exact FRF of the ZOH model, which the sampled records follow, at w (F, o, i)."""
    return np.moveaxis(ct.frequency_response(discrete.zoh_ss(system, T), w,
                                                squeeze=False).complex, -1, 0)


def test_default_spectra_equal_scipy_csd_and_welch():
    T = 0.01
    u = white(2**15, 0)
    x = discrete.simulate(SecondOrderSystem(1.0, 0.4, 100.0), T, u).outputs
    x = x + 1e-4 * white(x.size, 1)
    est = frf.estimate_frf(np.arange(u.size) * T, u, x, segment=1024)
    _, pxy = signal.csd(u, x, fs=1 / T, nperseg=1024)
    _, pxx = signal.welch(u, fs=1 / T, nperseg=1024)
    _, pyy = signal.welch(x, fs=1 / T, nperseg=1024)
    h1 = pxy / pxx
    assert np.max(np.abs(est.frf - h1)) <= 1e-12 * np.max(np.abs(h1))
    np.testing.assert_allclose(est.coherence, np.abs(pxy) ** 2 / (pxx * pyy), atol=1e-12)
    assert est.averages == 63 and est.segment == 1024
    np.testing.assert_allclose(est.frequency_hz[:3], [0.0, 100.0 / 1024, 200.0 / 1024])


@pytest.mark.parametrize("segment, bound", [(256, 0.6), (1024, 0.2), (4096, 0.05)])
def test_two_inputs_give_the_frf_matrix(segment, bound):
    # noise-free records: the error is the leakage of the resonances, which falls as the
    # segment (the frequency resolution) grows against the half-power bandwidth
    system = MultiDofSystem(np.eye(2), 0.3 * np.eye(2) + 0.1 * np.array([[1, -1], [-1, 1]]),
                            [[20.0, -10.0], [-10.0, 20.0]])
    T, N = 0.05, 64 * segment
    u = white(N, 3, channels=2)
    y = discrete.simulate(system, T, u).outputs
    est = frf.estimate_frf(np.arange(N) * T, u, y, segment=segment)
    assert est.frf.shape == (segment // 2 + 1, 2, 2) and est.coherence.shape[1] == 2
    w = est.frequency[1:-1]
    exact = discrete_frf(system, T, w)
    err = np.max(np.abs(est.frf[1:-1] - exact), axis=(1, 2)) / np.max(np.abs(exact))
    assert np.max(err) < bound
    assert np.median(err) < 1e-5  # away from the resonances: rounding and leakage only
    # the multiple coherence is 1 where leakage does not matter
    assert np.median(est.coherence) > 0.999


def test_the_bias_of_each_estimator():
    # a single dof under white force, N = 2^18 samples: away from the resonance the leakage
    # is negligible and the noise decides. Noise on the response: H1 unbiased, H2 high by
    # 1/gamma^2. Noise on the force channel (the system still driven by the clean force):
    # H1 low by Sxx/(Sxx + Snn) = 1/(1 + 0.5^2) = 0.8, H2 unbiased.
    T, N = 0.01, 2**18
    system = SecondOrderSystem(1.0, 0.8, 100.0)
    u = white(N, 4)
    x = discrete.simulate(system, T, u).outputs
    t = np.arange(N) * T
    probe = slice(30, 120)  # 2.9 to 11.6 Hz, past the 1.6 Hz resonance: |H| small
    noisy_x = x + 0.3 * np.std(x) * white(N, 5)
    noisy_u = u + 0.5 * white(N, 6)
    est = {(e, n): frf.estimate_frf(t, uu, xx, estimator=e, segment=2048)
           for e in ("H1", "H2", "Hv") for n, (uu, xx) in
           {"out": (u, noisy_x), "in": (noisy_u, x)}.items()}
    w = est["H1", "out"].frequency[probe]
    exact = np.asarray(discrete_frf(system, T, w))[:, 0, 0]

    def ratio(key):
        return np.median(np.abs(est[key].frf[probe]) / np.abs(exact))

    coh = np.median(est["H1", "out"].coherence[probe])
    assert ratio(("H1", "out")) == pytest.approx(1.0, abs=0.02)
    assert ratio(("H2", "out")) == pytest.approx(1 / coh, rel=0.03) and 1 / coh > 1.2
    assert ratio(("H1", "in")) == pytest.approx(0.8, abs=0.02)
    assert ratio(("H2", "in")) == pytest.approx(1.0, abs=0.02)
    # Hv sits between them, at their geometric mean, frequency by frequency
    for n in ("out", "in"):
        h1, h2, hv = (np.abs(est[e, n].frf[probe]) for e in ("H1", "H2", "Hv"))
        np.testing.assert_allclose(hv, np.sqrt(h1 * h2), rtol=1e-12)
        assert np.all((hv >= np.minimum(h1, h2)) & (hv <= np.maximum(h1, h2)))


def test_impact_windows_and_the_added_damping():
    # an impact: a 2 ms half-sine force, then noise on the force channel; a lightly damped
    # mode that rings past the record's end. The force window removes the channel's
    # noise after the impact; the exponential window makes the ring decay within the
    # record and adds 1/tau to zeta wn, which true_damping_ratio takes off again.
    from mechlti import identify

    wn, zeta, T, N = 2 * np.pi * 20.0, 0.002, 1e-3, 4096
    system = SecondOrderSystem.from_natural_frequency(wn, zeta)
    t = np.arange(N) * T
    force = np.where(t <= 0.002, 100.0 * np.sin(np.pi * t / 0.002), 0.0)  # a hammer's tap
    x = discrete.simulate(system, T, force).outputs
    noisy_force = force + 0.5 * white(N, 7)
    tau = 0.5
    est = frf.estimate_frf(t, noisy_force, x, window="boxcar", force_window=0.01,
                           exponential=tau)
    assert est.added_decay_rate == pytest.approx(1 / tau) and est.averages == 1
    band = (est.frequency > 0.5 * wn) & (est.frequency < 1.5 * wn)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", MechltiWarning)
        fit = identify.fit_frf(est.frequency[band], est.frf[band])
    apparent = zeta + (1 / tau) / wn
    assert fit.damping_ratio == pytest.approx(apparent, rel=0.02)
    assert est.true_damping_ratio(fit.natural_frequency, fit.damping_ratio) == \
        pytest.approx(zeta, abs=0.02 * apparent)


@pytest.mark.parametrize("kwargs, exc, match", [
    (dict(t=np.arange(100.0), force=np.ones(100), response=np.ones(100)), ValueError,
     "force channel 0 is constant"),
    (dict(t=np.arange(100.0), force=white(100, 0), response=np.ones(99)), ValueError,
     "response must hold one sample per time"),
    (dict(t=np.r_[0.0, np.cumsum(np.r_[np.ones(50), 2 * np.ones(49)])], force=white(100, 0),
          response=white(100, 1)), ValueError, "t must be uniformly sampled"),
    (dict(t=np.arange(100.0), force=white(100, 0), response=white(100, 1), segment=500),
     ValueError, "segment must be a whole number of samples in \\[16, 100\\]"),
    (dict(t=np.arange(100.0), force=white(100, 0), response=white(100, 1), overlap=1.0),
     ValueError, "overlap must be in \\[0, 1\\)"),
    (dict(t=np.arange(100.0), force=white(100, 0, 2), response=white(100, 1),
          estimator="H2"), ValueError, "estimator 'H2' takes one input"),
    (dict(t=np.arange(100.0), force=white(100, 0), response=white(100, 1), window="flat"),
     ValueError, "window must be one of"),
    (dict(t=np.arange(100.0), force=white(100, 0, 3), response=white(100, 1), segment=64),
     ValueError, "3 inputs need at least 3 segments"),
    (dict(t=np.arange(100.0), force=white(100, 0), response=white(100, 1), exponential=-1.0),
     ValueError, "exponential must be"),
    (dict(t=np.arange(100.0), force="f", response=white(100, 1)), TypeError, "force must be"),
])
def test_bad_input_is_named(kwargs, exc, match):
    with pytest.raises(exc, match=match):
        frf.estimate_frf(**kwargs)


def test_a_force_without_power_at_some_frequencies_warns():
    # a rectangular force of exactly 8 samples in 64 has spectral zeros at multiples of 8 bins
    t = np.arange(64.0)
    force = np.r_[np.ones(8), np.zeros(56)]
    response = np.convolve(force, np.exp(-np.arange(64) / 5.0))[:64]
    with pytest.warns(MechltiWarning, match="no power at"):
        est = frf.estimate_frf(t, force, response, window="boxcar")
    assert np.isnan(est.frf[8]) and np.isfinite(est.frf[7])
