r"""Damping identification from measured records (Angeles, Sections 2.3.2.1, 1.7, 2.7.5).

The logarithmic decrement of a free decay is :math:`\delta = \ln(x_k/x_{k+1})`, the
logarithm of the ratio of two successive peaks one damped period apart (Eq. 2.26). This
module finds it in real records (noisy, offset, starting anywhere in a cycle, coarsely
sampled), fits the closed-form free response, and identifies natural frequency and damping
from frequency-response functions by half-power points or by a least-squares fit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple, get_args

import numpy as np

from . import _validation as _v
from ._result import Result
from .damping import damping_ratio_from_decrement
from .damping import regime as damping_regime
from .modal import FRFKind  # one definition, in modal

__all__ = [
    "fit_decrement",
    "DecrementFit",
    "fit_free_decay",
    "FreeDecayFit",
    "half_power",
    "HalfPowerResult",
    "fit_frf",
    "FRFFit",
    "fit_modes",
    "ModalFit",
    "stabilisation_diagram",
    "StabilisationDiagram",
    "FRFKind",
    "START_SAMPLES",
]


_TWO_PI = 2.0 * np.pi


# ----------------------------------------------------------------------------------------
# results
# ----------------------------------------------------------------------------------------


def _flag(where: str, doubts: list) -> str:
    """The quality flag of a fit: "ok", or its doubts, each warned (MechltiWarning)."""
    if not doubts:
        return "ok"
    import warnings

    from ._warnings import MechltiWarning

    text = "; ".join(doubts)
    warnings.warn(f"{where}: {text}", MechltiWarning, stacklevel=3)
    return text


@dataclass(frozen=True, eq=False)
class DecrementFit(Result):
    """Logarithmic decrement of a free-decay record, and what follows from it.

    ``*_std`` are one-standard-deviation uncertainties from the scatter of the peaks about
    the fitted exponential (``nan`` when only two peaks were used).
    """

    decrement: float
    decrement_std: float
    damping_ratio: float
    damping_ratio_std: float
    damped_frequency: float
    natural_frequency: float
    offset: float
    peaks_used: int
    method: str
    peak_times: np.ndarray
    peak_values: np.ndarray

    _units = {"damped_frequency": "rad/s", "natural_frequency": "rad/s"}


@dataclass(frozen=True, eq=False)
class FreeDecayFit(Result):
    """Least-squares fit of the closed-form free response (plus an offset) to a record."""

    natural_frequency: float
    natural_frequency_std: float
    damping_ratio: float
    damping_ratio_std: float
    x0: float
    v0: float
    offset: float
    regime: str
    residual_rms: float
    r_squared: float
    samples: int
    quality: str = "ok"

    _units = {"natural_frequency": "rad/s", "natural_frequency_std": "rad/s"}

    def model(self, t):
        """The fitted response at times t (measured from the record's first time) [s]

        Parameters
        ----------
        t : array_like
            Time since the start of the record [s]
        """
        from . import sdof

        return self.offset + sdof.free_response(self.natural_frequency, self.damping_ratio, t,
                                                self.x0, self.v0)


@dataclass(frozen=True, eq=False)
class HalfPowerResult(Result):
    """Natural frequency and damping ratio from the half-power points of an FRF."""

    natural_frequency: float
    damping_ratio: float
    damping_ratio_approximate: float
    peak_frequency: float
    peak_magnitude: float
    lower_frequency: float
    upper_frequency: float
    kind: str

    _units = {"natural_frequency": "rad/s", "peak_frequency": "rad/s",
              "lower_frequency": "rad/s", "upper_frequency": "rad/s"}


@dataclass(frozen=True, eq=False)
class FRFFit(Result):
    """Least-squares fit of a single-dof FRF to complex data."""

    natural_frequency: float
    damping_ratio: float
    modal_constant: complex
    kind: str
    relative_residual: float
    r_squared: float
    samples: int
    quality: str = "ok"
    lower_residual: complex = 0j
    upper_residual: complex = 0j

    _units = {"natural_frequency": "rad/s"}

    def model(self, frequency):
        """The fitted FRF at angular frequencies [rad/s]

        Parameters
        ----------
        frequency : array_like
            Angular frequency [rad/s]
        """
        w = np.asarray(frequency, dtype=float)
        p = _KIND_POWER[self.kind]
        out = self.modal_constant * _frf_shape(w, self.natural_frequency, self.damping_ratio, p)
        if self.lower_residual or self.upper_residual:
            out = out + (-self.lower_residual / w**2 + self.upper_residual) * (1j * w) ** p
        return out


# ----------------------------------------------------------------------------------------
# free decay
# ----------------------------------------------------------------------------------------


def _record(t, x):
    """A validated free-decay record (t, x / unit, unit): x in units of its largest
    magnitude, so that no square of it can overflow; the fits multiply their amplitudes back
    by unit."""
    t = _v.real(t, "t")
    x = _v.real(x, "x")
    if t.ndim != 1 or x.shape != t.shape:
        raise ValueError(f"t and x must be 1-D and of one length; got shapes {t.shape} and "
                         f"{x.shape}")
    if t.size < 8:
        raise ValueError(f"the record is too short: got {t.size} samples, need at least 8")
    bad = np.flatnonzero(np.diff(t) <= 0)
    if bad.size:
        i = int(bad[0])
        raise ValueError(f"t must be strictly increasing; got t[{i}] = {float(t[i])!r} and "
                         f"t[{i + 1}] = {float(t[i + 1])!r}")
    if np.ptp(x) == 0:
        raise ValueError("x is constant: there is no response to identify")
    unit = float(np.max(np.abs(x)))
    return t, x / unit, unit


def _dominant_period(t, x, differenced: bool):
    """Period of the strongest spectral line of x (zero-padded FFT, parabolic peak).

    ``differenced``: the spectrum of the first difference of x, which takes out the offset
    and the decay's slow envelope but raises the noise by the ratio of the sampling rate
    to the signal's frequency; otherwise that of x less its linear trend, which keeps the
    noise down but lets a fast decay's envelope dominate. Lines that do not fit 1.5 cycles
    into the record are passed over.
    """
    h = float(np.median(np.diff(t)))
    if differenced:
        y = np.diff(x)
    else:
        A = np.column_stack([np.ones_like(t), t - t[0]])
        coef, *_ = np.linalg.lstsq(A, x, rcond=None)
        y = x - A @ coef
    # zero padding to 8 times the record (2 times for long ones, whose bins are fine
    # already): the parabolic peak then errs by a small fraction of a bin
    n = 1 << int(np.ceil(np.log2((8 if y.size < 16384 else 2) * y.size)))
    spec = np.abs(np.fft.rfft(y * np.hanning(y.size), n))
    kmin = max(1, int(np.ceil(1.5 * n * h / max(t[-1] - t[0], h))))
    if kmin >= spec.size - 1:
        return None
    k = int(np.argmax(spec[kmin:])) + kmin
    if k >= spec.size - 1:
        return None
    a, b, c = np.log(spec[k - 1:k + 2] + 1e-300)
    shift = 0.5 * (a - c) / (a - 2 * b + c) if (a - 2 * b + c) != 0 else 0.0
    f = (k + shift) / (n * h)
    return 1.0 / f if f > 0 else None


def _prony(t, x, period=None):
    """Second-order linear prediction with a constant, at a lag of a quarter period:
    x[k] = a1 x[k - L] + a2 x[k - 2L] + c (Prony's method).

    A lag of about a quarter of the dominant period keeps the regression well conditioned
    under noise (at one sample it would mostly fit the noise). Without a period it starts
    from both spectral estimates of :func:`_dominant_period` and keeps the fit whose modes
    explain more of the record's variance. Returns the two continuous eigenvalues, the offset
    c / (1 - a1 - a2) and the noise level from the prediction residual, or None when the
    fit is degenerate.
    """
    if period is None:
        fits = [_prony_from(t, x, _dominant_period(t, x, d)) for d in (True, False)]
        fits = [f for f in fits if f is not None and np.all(np.isfinite(f[0]))]
        if not fits:
            return None
        return max(fits, key=lambda f: _explained(t, x, f[0]))
    return _prony_from(t, x, period)


def _explained(t, x, lam) -> float:
    """Fraction of the record's variance that the modes lam (plus a constant) explain."""
    tt = t - t[0]
    with np.errstate(over="ignore", invalid="ignore"):
        if abs(lam[0].imag) > 0:
            env = np.exp(lam[0].real * tt)
            basis = [env * np.cos(lam[0].imag * tt), env * np.sin(lam[0].imag * tt)]
        else:
            basis = [np.exp(lam[0].real * tt), np.exp(lam[1].real * tt)]
    M = np.column_stack([*basis, np.ones_like(tt)])
    if not np.all(np.isfinite(M)):
        return -np.inf
    coef, *_ = np.linalg.lstsq(M, x, rcond=None)
    r = x - M @ coef
    ss = float(np.sum((x - x.mean()) ** 2))
    return 1.0 - float(r @ r) / ss if ss > 0 else -np.inf


def _prony_from(t, x, period):
    h = float(np.median(np.diff(t)))
    out = None
    for _ in range(3):  # the lag follows the period found by the previous pass
        lag = 1 if period is None else int(min(max(round(0.25 * period / h), 1),
                                               (x.size - 3) // 2))
        X = np.column_stack([x[lag:-lag], x[:-2 * lag], np.ones(x.size - 2 * lag)])
        coef, *_ = np.linalg.lstsq(X, x[2 * lag:], rcond=None)
        a1, a2, c = coef
        resid = x[2 * lag:] - X @ coef
        noise = float(np.std(resid) / math.sqrt(1 + a1 * a1 + a2 * a2))
        roots = np.roots([1.0, -a1, -a2]).astype(complex)
        if np.any(roots == 0) or abs(1 - a1 - a2) < 1e-300:
            return out
        lam = np.log(roots) / (lag * h)
        out = lam, float(c / (1 - a1 - a2)), noise
        w = float(np.max(np.abs(lam.imag)))
        if w == 0 or (period is not None and abs(2 * np.pi / w - period) < 0.01 * period):
            break
        period = 2 * np.pi / w
    return out


def _window_fit(t, x, centre, w, half, sigma=0.0):
    """e^(-sigma tau) (a cos(w tau) + b sin(w tau)) + c over |tau| <= half, tau = t - centre.

    The window is a slice of the sorted times (found by bisection), not a mask over the
    whole record."""
    lo, hi = np.searchsorted(t, [centre - half, centre + half], side="left")
    while hi < t.size and t[hi] - centre <= half:  # side="right" for the upper end
        hi += 1
    tau = t[lo:hi] - centre
    env = np.exp(-sigma * tau)
    M = np.column_stack([env * np.cos(w * tau), env * np.sin(w * tau), np.ones_like(tau)])
    coef, *_ = np.linalg.lstsq(M, x[lo:hi], rcond=None)
    return coef, int(hi - lo)


def fit_decrement(t, x, *, cycles=None) -> DecrementFit:
    r"""Logarithmic decrement of a free-decay record, robust to noise and offset.

    Parameters
    ----------
    t : array_like
        Times, 1-D, strictly increasing (nearly uniform) [s]
    x : array_like
        The record, any units, one sample per time [unit of x]
    cycles : int, optional
        Use the first peak and the one ``cycles`` periods later (Eq. 2.29), as the book
        does; by default a least-squares fit of :math:`\ln|x_i|` over all peaks.

    Returns
    -------
    DecrementFit

    Notes
    -----
    1. A second-order linear predictor with a constant,
       :math:`x_k = a_1x_{k-1} + a_2x_{k-2} + c`, fitted by least squares (Prony's method),
       gives the period, the static offset :math:`c/(1-a_1-a_2)` and, from its residual,
       the noise level.
    2. The extremes of both signs are found, at least 0.35 period apart, refined by a
       parabola through the three samples around each, and numbered by half cycles; the
       damped period :math:`T_d` is twice the slope of their times against their numbers.
    3. Each extreme's amplitude is fitted, :math:`a\cos\omega_d\tau + b\sin\omega_d\tau + c`
       by least squares over the whole period centred on it: the noise averages out and
       the local constant takes the offset; amplitudes are used while they stand 5
       standard errors above the noise.
    4. The weighted least-squares slope of :math:`\ln r_n` against time is
       :math:`-\zeta\omega_n`, and :math:`\delta = \zeta\omega_nT_d` (Eq. 2.26). Both signs
       count, so each half cycle gives a point.
    5. :math:`\zeta = \delta/\sqrt{4\pi^2+\delta^2}` (Eq. 2.27), :math:`\omega_d = 2\pi/T_d`,
       :math:`\omega_n = \omega_d/\sqrt{1-\zeta^2}`.

    Raises
    ------
    ValueError
        For records with fewer than three extremes above the noise (too short, no
        oscillation, overdamped): the message suggests :func:`fit_free_decay`.

    References
    ----------
    Angeles (2011), Eqs. 2.26 to 2.29; Ex. 2.3.2 and 2.4.2.

    Examples
    --------
    >>> import numpy as np
    >>> from mechlti import sdof
    >>> t = np.linspace(0, 10, 2001)
    >>> x = 0.3 + sdof.free_response(2 * np.pi, 0.05, t, 1.0, 0.0)
    >>> r = fit_decrement(t, x)
    >>> round(r.damping_ratio, 6), round(r.natural_frequency, 5)
    (0.05, 6.28319)
    """
    t, x, unit = _record(t, x)
    if cycles is not None and (isinstance(cycles, bool) or not isinstance(cycles, (int, np.integer))
                               or cycles < 1):
        raise ValueError(f"cycles must be a whole number >= 1; got {cycles!r}")
    _v.uniform_step(t, "the decrement's period estimate and windows count samples; "
                    "fit_free_decay takes any time stamps", 1e-3)
    # times from the record's start and the record less its median: epoch time stamps and
    # large static offsets keep their digits
    t0, level = float(t[0]), float(np.median(x))
    t, x = t - t0, x - level
    period, offset, noise = _decay_period(t, x)
    offset += level
    # a noise-free record's prediction residual can be exactly 0: rounding is the floor
    noise = max(noise, 1e-15 * float(np.ptp(x)))
    ext = _extremes(t, x, period, noise)
    if cycles is None:
        delta, delta_std, method = _decrement_by_least_squares(ext)
    else:
        delta, delta_std, method = _decrement_between_peaks(ext, cycles)
    if delta <= 0:
        raise ValueError(f"the extremes do not decay (decrement {delta:.3g}): not a free decay "
                         "of a damped system" + _USE_THE_FIT)
    zeta = damping_ratio_from_decrement(delta)
    dz = float(4 * np.pi**2 / (4 * np.pi**2 + delta**2) ** 1.5 * delta_std)
    wd = 2 * np.pi / ext.period
    return DecrementFit(
        decrement=float(delta), decrement_std=float(delta_std), damping_ratio=float(zeta),
        damping_ratio_std=dz, damped_frequency=wd,
        natural_frequency=wd / math.sqrt((1 - zeta) * (1 + zeta)), offset=float(offset) * unit,
        peaks_used=int(ext.times.size if cycles is None else 2), method=method,
        peak_times=ext.times + t0,
        peak_values=ext.amplitudes * ext.first_sign * (-1.0) ** ext.index * unit)


_USE_THE_FIT = "; fit_free_decay fits the closed form and handles every regime"


class _Extremes(NamedTuple):
    """The half-cycle extremes of a decay: amplitudes, times, half-cycle numbers, standard
    errors, the sign of the first, and the damped period they fix."""

    amplitudes: np.ndarray
    times: np.ndarray
    index: np.ndarray
    std: np.ndarray
    first_sign: float
    period: float


def _signal_head(x) -> int:
    """How many leading samples of a decay stand above its noise: up to the last block (of
    N/64 samples, at least 16) whose rms about its mean exceeds four times the quietest
    block's. A lightly damped record that runs on long after its decay is mostly noise,
    and a period estimated over all of it follows the noise."""
    b = max(16, x.size // 64)
    nb = x.size // b
    if nb < 4:
        return x.size
    blocks = x[:nb * b].reshape(nb, b)
    rms = blocks.std(axis=1)
    floor = float(rms.min())
    loud = np.flatnonzero(rms > 4.0 * floor)
    if loud.size == 0:
        return x.size
    return int(min(x.size, (loud[-1] + 1) * b))


def _decay_period(t, x):
    """Step 1: the damped period, the offset and the noise level, by Prony's method over
    the part of the record that stands above the noise."""
    head = _signal_head(x)
    pr = _prony(t[:head], x[:head]) if head >= 24 else None
    if pr is None or not np.any(np.abs(pr[0].imag) > 0):
        pr = _prony(t, x)
    if pr is None:
        raise ValueError("no oscillation found in the record" + _USE_THE_FIT)
    lam, offset, noise = pr
    osc = lam[np.abs(lam.imag) > 0]
    if osc.size == 0:
        raise ValueError("the record does not oscillate (its dominant modes are real: "
                         "critically damped or overdamped)" + _USE_THE_FIT)
    period = 2 * np.pi / float(np.max(np.abs(osc.imag)))
    if t[-1] - t[0] < period:
        raise ValueError(f"the record is shorter than one cycle: it spans {t[-1] - t[0]:.4g} s, "
                         f"the period is about {period:.4g} s" + _USE_THE_FIT)
    return period, offset, noise


def _first_extreme(t, x, Td):
    r"""The time of the first extreme with a whole period of data around it.

    Extremes of :math:`e^{-\sigma t}\cos(\omega_d t + \phi)` are exactly Td/2 apart: the
    phase of a fit over the first cycle places them.
    """
    first, _ = _window_fit(t, x, t[0] + 0.5 * Td, 2 * np.pi / Td, 0.5 * Td)
    t_ref = t[0] + 0.5 * Td + math.atan2(first[1], first[0]) * Td / (2 * np.pi)
    while t_ref - 0.5 * Td >= t[0]:
        t_ref -= 0.5 * Td
    while t_ref - 0.5 * Td < t[0]:
        t_ref += 0.5 * Td
    return t_ref


def _half_cycles(t, x, t_ref, Td, sigma, noise):
    """Step 3: fit each half cycle's extreme over the period centred on it, while the
    amplitude stands 5 standard errors above the noise."""
    wd = 2 * np.pi / Td
    amps, times, index, sig = [], [], [], []
    first_sign = 1.0
    n = 0
    while t_ref + n * 0.5 * Td + 0.5 * Td <= t[-1]:
        centre = t_ref + n * 0.5 * Td
        coef, m = _window_fit(t, x, centre, wd, 0.5 * Td, sigma)
        if m < 4:
            raise ValueError(f"the record is sampled too coarsely: {m} samples per damped "
                             "period, at least 4 are needed" + _USE_THE_FIT)
        r = math.hypot(coef[0], coef[1])
        s_r = noise * math.sqrt(2.0 / m)
        if r < 5.0 * s_r:
            break  # the oscillation has sunk into the noise
        if n == 0:
            first_sign = math.copysign(1.0, coef[0])
        sign = first_sign * (-1.0) ** n
        tau_star = math.atan2(sign * coef[1], sign * coef[0]) / wd  # where r cos peaks
        amps.append(r)
        times.append(centre + tau_star)
        index.append(n)
        sig.append(s_r)
        n += 1
    if len(amps) < 3:
        raise ValueError(f"only {len(amps)} half cycle(s) stand above the noise, too few for "
                         "a decrement (at least 3 are needed)" + _USE_THE_FIT)
    return _Extremes(np.asarray(amps), np.asarray(times), np.asarray(index), np.asarray(sig),
                     first_sign, Td)


def _extremes(t, x, period, noise, rounds: int = 4) -> _Extremes:
    """Steps 2 to 4: the extremes, with the period and the decay rate refined together
    (the window model becomes exact as they converge)."""
    Td, sigma = period, 0.0
    t_ref = _first_extreme(t, x, Td)
    for _ in range(rounds):
        ext = _half_cycles(t, x, t_ref, Td, sigma, noise)
        slope, t_ref = np.polyfit(ext.index, ext.times, 1)
        Td = 2.0 * float(slope)  # two half cycles per period
        wts = (ext.amplitudes / ext.std) ** 2
        sigma = max(-float(np.polyfit(ext.times, np.log(ext.amplitudes), 1,
                                      w=np.sqrt(wts))[0]), 0.0)
    return ext._replace(period=Td)


def _decrement_by_least_squares(ext: _Extremes):
    """Step 5: weighted least squares of ln(amplitude) against time, var(ln r) = (s_r/r)^2."""
    wts = (ext.amplitudes / ext.std) ** 2
    A = np.column_stack([ext.times, np.ones_like(ext.times)])
    y = np.log(ext.amplitudes)
    WA = A * wts[:, None]
    cov = np.linalg.inv(A.T @ WA)
    coef = cov @ (WA.T @ y)
    delta = -coef[0] * ext.period  # zeta wn Td, Eq. 2.26
    chi2 = float(np.sum(wts * (y - A @ coef) ** 2)) / max(ext.times.size - 2, 1)
    delta_std = math.sqrt(cov[0, 0] * max(chi2, 1.0)) * ext.period
    return delta, delta_std, f"weighted least squares over {ext.times.size} half-cycle amplitudes"


def _decrement_between_peaks(ext: _Extremes, cycles: int):
    """Step 5, the book's way: the first peak and the one ``cycles`` periods later (Eq. 2.29)."""
    later = np.flatnonzero(ext.index == ext.index[0] + 2 * cycles)
    if later.size == 0:
        raise ValueError(f"cycles = {cycles} needs the extreme {cycles} cycles after the "
                         f"first; the record has {int(ext.index[-1] - ext.index[0]) // 2} cycles "
                         "above the noise")
    delta = math.log(ext.amplitudes[0] / ext.amplitudes[later[0]]) / cycles  # Eq. 2.29
    return delta, math.nan, f"peaks {cycles} cycles apart (Eq. 2.29)"


#: Records longer than twice this many samples get their starting values from two
#: sub-records of this length (see :func:`fit_free_decay`), so that the cost grows linearly.
START_SAMPLES = 20_000


def _long_record_starts(t, x) -> list:
    """Starting (ωn, ζ) for a long record, each from a fit to a short sub-record.

    Sub-records of START_SAMPLES samples: the head of the record (the strongest part of a
    decay, at the full sampling rate), and, when the head's fit is doubtful, the means of
    START_SAMPLES consecutive blocks (the whole span, for a slow mode sampled fast). Their
    fits' warnings stay inside: only the fit to the whole record speaks.
    """
    import warnings

    from ._warnings import MechltiWarning

    n, q = START_SAMPLES, x.size // START_SAMPLES
    m = q * n
    subs = [(t[:n], x[:n]),
            (t[:m].reshape(n, q).mean(axis=1), x[:m].reshape(n, q).mean(axis=1))]
    starts = []
    for ts, xs in subs:
        if np.ptp(xs) == 0:
            continue
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", MechltiWarning)
            fit = fit_free_decay(ts, xs)
        starts.append((fit.natural_frequency, fit.damping_ratio))
        if fit.quality == "ok":
            break  # the head determines the mode: its optimum is the start
    return starts


def fit_free_decay(t, x) -> FreeDecayFit:
    r"""Nonlinear least-squares fit of the closed-form free response to a record.

    Parameters
    ----------
    t : array_like
        Times, 1-D, strictly increasing [s]
    x : array_like
        The record [unit of x]

    Returns
    -------
    FreeDecayFit
        ωn, ζ (any regime), the state at the first sample (x0, v0), the offset, and the
        residual statistics; ``model(t - t[0])`` evaluates the fit.

    Notes
    -----
    The model :math:`x(t) = c + [e^{\mathbf A(t-t_0)}]_{1,:}[x_0, v_0]^T`
    (:func:`mechlti.sdof.free_response`) is linear in :math:`x_0, v_0, c`; these are
    eliminated by linear least squares inside the residual (variable projection), so the
    nonlinear search is over :math:`\ln\omega_n` and ζ only, from starting values given by
    Prony's method (and :func:`fit_decrement` when it applies). Uncertainties come
    from the Jacobian at the optimum. Works across ζ = 1 since the closed forms are smooth
    there.

    The cost grows linearly with the record's length: a record longer than
    2 × :data:`START_SAMPLES` samples takes its starting values from a fit to its head of
    :data:`START_SAMPLES` samples (and, when that fit is doubtful, to its block means as
    well), and the search over the whole record is limited to 100 evaluations from each
    (500 for a short record); a fit that reaches the limit says so in its ``quality``.

    Examples
    --------
    >>> import numpy as np
    >>> from mechlti import sdof
    >>> t = np.linspace(0, 5, 500)
    >>> fit = fit_free_decay(t, sdof.free_response(3.0, 1.7, t, 0.2, 1.0))
    >>> round(fit.natural_frequency, 8), round(fit.damping_ratio, 8), fit.regime
    (3.0, 1.7, 'overdamped')
    """
    from scipy import optimize

    from . import sdof

    t, x, unit = _record(t, x)
    # the record less its median: a large static offset keeps its digits out of the fit
    # (the median and the unit are undone at the end)
    level = float(np.median(x))
    x = x - level
    tt = t - t[0]

    M = np.empty((tt.size, 3))
    M[:, 2] = 1.0

    # the search's frequency range: a thousandth of one cycle over the record to a thousand
    # times the Nyquist frequency (outside it the record says nothing, and e^(A t) would
    # overflow on the way)
    log_lo = math.log(2e-3 * math.pi / tt[-1])
    log_hi = math.log(1e3 * math.pi / float(np.min(np.diff(tt))))

    def design(theta):  # one kernel evaluation: the first row of e^(A t), both columns
        wn = math.exp(min(max(float(theta[0]), log_lo), log_hi))
        zeta = min(abs(float(theta[1])), 1e8)
        k = sdof._Kernel(np.full(tt.size, zeta), wn * tt)
        M[:, 0] = k.phi11()
        M[:, 1] = k.q / wn
        return M

    def project(M):
        """x0, v0, offset by least squares: the 3 x 3 normal equations, with lstsq as the
        fallback when they are too ill-conditioned to trust."""
        G = M.T @ M
        if np.linalg.cond(G) < 1e10:
            return np.linalg.solve(G, M.T @ x)
        return np.linalg.lstsq(M, x, rcond=None)[0]

    def residual(theta):
        M = design(theta)
        return M @ project(M) - x

    def prony_start():
        h = np.diff(tt)
        if np.max(np.abs(h - np.median(h))) > 1e-3 * np.median(h):  # non-uniform: resample
            grid = np.linspace(0.0, tt[-1], tt.size)
            pr = _prony(grid, np.interp(grid, tt, x))
        else:
            pr = _prony(tt, x)
        if pr is not None and np.all(np.isfinite(pr[0])):
            lam = pr[0]
            wn0 = float(np.sqrt(np.abs(lam[0] * lam[1])))
            if wn0 > 0:
                return [(wn0, float(-np.real(lam[0] + lam[1]) / (2 * wn0)))]
        return []

    def decrement_start():
        try:
            d = fit_decrement(t, x)
        except ValueError:
            return []
        return [(d.natural_frequency, d.damping_ratio)]

    span = tt[-1]

    def grid():
        return [(2 * np.pi / span * k, z) for k in (1.0, 4.0, 16.0) for z in (0.1, 1.0, 3.0)]

    ss_tot = float(np.sum((x - x.mean()) ** 2))
    best = None
    # groups of starts, each tried only when the ones before fit badly or the record is
    # heavily damped: a single hump under noise has local minima far from the truth (at
    # 20 dB and zeta = 0.9 about one record in five lands on one from the informed starts)
    limit = 500
    if x.size > 2 * START_SAMPLES:
        long_starts = _long_record_starts(t, x + level)
        groups = (lambda: long_starts,) if long_starts else (grid,)
        limit = 100  # from a sub-record's optimum the search is short; a long record's
        # evaluations are costly
    else:
        groups = (prony_start, decrement_start, grid)
    for group in groups:
        for wn0, z0 in group():
            if not (np.isfinite(wn0) and wn0 > 0 and np.isfinite(z0)):
                continue
            sol = optimize.least_squares(residual, [math.log(wn0), max(z0, 1e-4)], method="lm",
                                         xtol=1e-14, ftol=1e-14, gtol=1e-14, max_nfev=limit)
            if best is None or sol.cost < best.cost:
                best = sol
        if best is not None and 2 * best.cost < 0.1 * ss_tot and abs(best.x[1]) < 0.5:
            break
    theta = np.array([min(max(float(best.x[0]), log_lo), log_hi),
                      min(abs(float(best.x[1])), 1e8)])
    wn, zeta = math.exp(theta[0]), float(theta[1])
    M = design(theta)
    coef, *_ = np.linalg.lstsq(M, x, rcond=None)  # the reported coefficients: lstsq
    r = M @ coef - x
    dof = max(x.size - 5, 1)
    s2 = float(r @ r) / dof
    J = best.jac
    try:
        cov = s2 * np.linalg.inv(J.T @ J)
        wn_std = wn * math.sqrt(max(cov[0, 0], 0.0))
        z_std = math.sqrt(max(cov[1, 1], 0.0))
    except np.linalg.LinAlgError:
        wn_std = z_std = math.nan
    regime = damping_regime(zeta)
    r2 = 1 - float(r @ r) / ss_tot if ss_tot > 0 else math.nan
    doubts = []
    if not r2 >= 0.5:
        doubts.append(f"the closed form explains only {r2:.3g} of the record's variance")
    q = max(x.size // 4, 1)
    early = float(np.sqrt(np.mean((x[:q] - coef[2]) ** 2)))
    late = float(np.sqrt(np.mean((x[-q:] - coef[2]) ** 2)))
    if zeta < 1e-8 and late > 1.05 * early:
        doubts.append(f"the record grows (rms of its last quarter {late / early:.3g} times its "
                      "first): not the free decay of a damped system, whose damping ratio "
                      "would be >= 0")
    elif zeta >= 1e-8 and not z_std <= zeta:
        doubts.append(f"the record does not determine the damping ratio (standard deviation "
                      f"{z_std:.3g} against {zeta:.3g})")
    if not wn_std <= 0.2 * wn:
        doubts.append(f"the record does not determine the natural frequency (standard "
                      f"deviation {wn_std:.3g} against {wn:.3g} rad/s)")
    if not log_lo + 0.01 < theta[0] < log_hi - 0.01 or zeta >= 1e8:
        doubts.append("the search ended at the edge of the range the record can determine "
                      f"(natural frequency {wn:.3g} rad/s, damping ratio {zeta:.3g})")
    if best.status == 0:
        doubts.append(f"the search stopped at its limit of {limit} evaluations, not at an "
                      "optimum")
    quality = _flag("fit_free_decay", doubts)
    return FreeDecayFit(natural_frequency=wn, natural_frequency_std=wn_std, damping_ratio=zeta,
                        damping_ratio_std=z_std, x0=float(coef[0]) * unit,
                        v0=float(coef[1]) * unit, offset=(float(coef[2]) + level) * unit,
                        regime=regime, residual_rms=float(math.sqrt(np.mean(r * r))) * unit,
                        r_squared=r2, samples=int(x.size), quality=quality)


# ----------------------------------------------------------------------------------------
# frequency-response functions
# ----------------------------------------------------------------------------------------

_KIND_POWER = {"receptance": 0, "mobility": 1, "accelerance": 2}


def _kind(kind) -> int:
    if kind not in get_args(FRFKind):
        raise ValueError(f"kind must be one of {get_args(FRFKind)}; got {kind!r}")
    return _KIND_POWER[kind]


def _frf_shape(w, wn, zeta, power):
    jw = 1j * w
    return jw**power / (wn * wn - w * w + 2j * zeta * wn * w)


def _frf_data(frequency, frf, hz, complex_required=False):
    w = _v.real(frequency, "frequency")
    H = np.asarray(frf)
    if H.dtype.kind not in "biufc":
        raise TypeError(f"frf must be an array of numbers; got {H.dtype}")
    if H.dtype.kind == "c":
        bad = ~np.isfinite(H)
        if bad.any():
            raise ValueError(f"frf must be finite; got {H[bad][0]!r} at index "
                             f"{int(np.flatnonzero(bad)[0])}")
    else:
        H = _v.real(H, "frf")
        if complex_required:
            raise ValueError("frf must be complex (real and imaginary parts) for a fit; got "
                             "real data (use half_power for magnitudes)")
    if w.ndim != 1 or H.shape != w.shape:
        raise ValueError(f"frequency and frf must be 1-D and of one length; got shapes "
                         f"{w.shape} and {H.shape}")
    if w.size < 5:
        raise ValueError(f"the FRF is too short: got {w.size} points, need at least 5")
    if np.any(np.diff(w) <= 0):
        i = int(np.flatnonzero(np.diff(w) <= 0)[0])
        raise ValueError(f"frequency must be strictly increasing; got frequency[{i}] = "
                         f"{float(w[i])!r} and frequency[{i + 1}] = {float(w[i + 1])!r}")
    if w[0] < 0:
        raise ValueError(f"frequency must be >= 0; got {float(w[0])!r}")
    mag = np.abs(H)
    if not np.any(mag > 0):
        raise ValueError("frf is zero everywhere: there is no response to identify")
    if np.ptp(mag) <= 1e-12 * float(np.max(mag)):
        raise ValueError("frf has a constant magnitude: there is no resonance to identify")
    return (2 * np.pi * w if hz else w), H


def half_power(frequency, frf, *, kind: FRFKind = "receptance", hz: bool = False) -> HalfPowerResult:
    r"""Natural frequency and damping ratio from the half-power points of an FRF magnitude.

    Parameters
    ----------
    frequency : array_like
        Frequencies, increasing; in Hz with ``hz=True`` [rad/s]
    frf : array_like
        FRF values, complex or magnitudes [unit of the FRF]
    kind : {"receptance", "mobility", "accelerance"}, optional
        Displacement, velocity or acceleration over force.
    hz : bool, optional
        The frequencies are in Hz; results are still in rad/s.

    Returns
    -------
    HalfPowerResult

    Notes
    -----
    :math:`\omega^{2q}/|H|^2` is exactly a quadratic in :math:`\omega^2` (q = 0 for a
    receptance, 1 for a mobility; an accelerance is a receptance in :math:`1/\omega`), so
    the peak and the half-power frequencies :math:`\omega_{1,2}`, where
    :math:`|H| = |H|_{max}/\sqrt2`, are found on quadratics through the three samples
    around each: exact between samples for noise-free single-dof data. Then, for each kind:

    * receptance: :math:`\omega_{1,2}^2 = \omega_n^2(1 - 2\zeta^2 \mp 2\zeta\sqrt{1-\zeta^2})`,
      so with :math:`q = (\omega_2^2-\omega_1^2)/(\omega_2^2+\omega_1^2)`,
      :math:`\zeta = \sqrt{(1 - 1/\sqrt{1+q^2})/2}` and
      :math:`\omega_n^2 = (\omega_1^2+\omega_2^2)/(2(1-2\zeta^2))`;
    * mobility: :math:`\omega_{1,2} = \omega_n(\sqrt{1+\zeta^2}\mp\zeta)`, so
      :math:`\omega_n = \sqrt{\omega_1\omega_2}`, :math:`\zeta = (\omega_2-\omega_1)/(2\omega_n)`;
    * accelerance: the receptance relations in :math:`1/\omega`.

    ``damping_ratio_approximate`` is the textbook :math:`(\omega_2-\omega_1)/(2\omega_{peak})`;
    for a receptance it overestimates ζ by a relative :math:`\approx\zeta^2` (1 % at ζ = 0.1).
    A lower half-power point exists only for :math:`\zeta < 0.38` (receptance); beyond, use
    :func:`fit_frf`.

    Examples
    --------
    >>> import numpy as np
    >>> w = np.linspace(1, 20, 4000)
    >>> H = 1 / (100 - w**2 + 2j * 0.05 * 10 * w)
    >>> r = half_power(w, H)
    >>> round(r.natural_frequency, 5), round(r.damping_ratio, 5)
    (10.0, 0.05)
    """
    power = _kind(kind)
    w, H = _frf_data(frequency, frf, hz)
    mag = np.abs(H)
    if power == 2:  # accelerance: receptance in 1/w
        w = 1.0 / w[::-1]
        mag = mag[::-1]
        if not np.all(np.isfinite(w)):
            raise ValueError("accelerance data must not include frequency 0")
    # frequencies in units of the peak's and magnitudes in units of the peak: the method is
    # invariant to both scales, and neither w^2 nor 1/|H|^2 can overflow or underflow
    i = int(np.argmax(mag))
    w_unit, mag_unit = float(w[i]), float(mag[i])
    if w_unit == 0.0:
        raise ValueError("the FRF peak lies at the edge of the data: the resonance must be "
                         "inside the frequency range")
    w, mag = w / w_unit, mag / mag_unit
    with np.errstate(divide="ignore", over="ignore"):  # a (near) zero magnitude: 1/|H|^2
        inv = 1.0 / (mag * mag)  # infinite, which the local quadratics refuse
    u = w * w
    # g(u) = u^q / |H|^2 is exactly quadratic in u = w^2 (q = 0 receptance, 1 mobility;
    # the accelerance was turned into a receptance in 1/w): local quadratics through three
    # samples give the peak and the crossings without interpolation error
    q = 1 if power == 1 else 0
    g = inv * u**q
    if i == 0 or i == mag.size - 1:
        raise ValueError("the FRF peak lies at the edge of the data: the resonance must be "
                         "inside the frequency range")
    def quadratic(sel):
        if not np.all(np.isfinite(g[sel])):
            raise ValueError("frf has a zero magnitude next to its peak or a half-power point: "
                             "no resonance the half-power method can read")
        return np.polyfit(u[sel], g[sel], 2)

    ga, gb, gc = quadratic(slice(i - 1, i + 2))
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        if q == 0 and ga > 0 and u[i - 1] <= -gb / (2 * ga) <= u[i + 1]:
            u_peak = -gb / (2 * ga)
            inv_peak = gc - gb * gb / (4 * ga)
        elif q == 1 and ga > 0 and gc > 0 and u[i - 1] <= np.sqrt(gc / ga) <= u[i + 1]:
            u_peak = float(np.sqrt(gc / ga))  # minimum of g / u = a u + b + c / u
            inv_peak = 2 * float(np.sqrt(ga * gc)) + gb
        else:
            u_peak, inv_peak = u[i], inv[i]
    if not (np.isfinite(u_peak) and np.isfinite(inv_peak) and inv_peak > 0):
        raise ValueError("frf has a spike, not a resonance, at its largest magnitude: no "
                         "half-power points to read")
    level = 2.0 * inv_peak  # |H|^2 halved

    def crossing(indices):
        for j in indices:
            k = j + 1 if indices.step > 0 else j - 1
            if inv[k] >= level >= inv[j]:
                sel = sorted({j, k, k + 1 if indices.step > 0 else k - 1} & set(range(u.size)))
                if len(sel) == 3:
                    c2, c1, c0 = quadratic(sel)
                    # g(u) = level u^q on [u_j, u_k]
                    roots = np.roots([c2, c1 - (level if q else 0.0), c0 - (0.0 if q else level)])
                    lo_u, hi_u = min(u[j], u[k]), max(u[j], u[k])
                    good = [r.real for r in roots if abs(r.imag) < 1e-12 * abs(r)
                            and lo_u <= r.real <= hi_u]
                    if good:
                        return good[0]
                return u[j] + (level - inv[j]) * (u[k] - u[j]) / (inv[k] - inv[j])
        return None

    lo = crossing(range(i, 0, -1))
    hi = crossing(range(i, mag.size - 1, 1))
    if lo is None or hi is None:
        side = "lower" if lo is None else "upper"
        raise ValueError(f"the {side} half-power point is not in the data (the damping is too "
                         "high for the half-power method, or the range too narrow); fit_frf "
                         "fits the whole FRF")
    w1, w2, wp = math.sqrt(lo), math.sqrt(hi), math.sqrt(u_peak)
    if power == 1:
        wn = math.sqrt(w1 * w2)
        zeta = (w2 - w1) / (2 * wn)
        approx = (w2 - w1) / (2 * wp)
    else:
        q = (hi - lo) / (hi + lo)
        zeta = math.sqrt(0.5 * (1 - 1 / math.sqrt(1 + q * q)))
        wn = math.sqrt((lo + hi) / (2 * (1 - 2 * zeta * zeta)))
        approx = (w2 - w1) / (2 * wp)
    wn, wp, w1, w2 = wn * w_unit, wp * w_unit, w1 * w_unit, w2 * w_unit
    if power == 2:  # back from 1/w
        wn, wp, w1, w2 = 1 / wn, 1 / wp, 1 / w2, 1 / w1
        approx = (w2 - w1) / (2 * wp)
    peak = mag_unit / math.sqrt(inv_peak) if inv_peak > 0 else math.nan
    if not all(map(math.isfinite, (wn, zeta, approx, wp, w1, w2, peak))):
        raise ValueError("frf gives half-power results outside the float64 range")
    return HalfPowerResult(natural_frequency=wn, damping_ratio=zeta,
                           damping_ratio_approximate=approx, peak_frequency=wp,
                           peak_magnitude=peak, lower_frequency=w1,
                           upper_frequency=w2, kind=kind)


def fit_frf(frequency, frf, *, kind: FRFKind = "receptance", band=None, hz: bool = False,
            residuals: bool = False) -> FRFFit:
    r"""Least-squares fit of a single-dof FRF to complex data.

    Parameters
    ----------
    frequency : array_like
        Frequencies, increasing; in Hz with ``hz=True`` [rad/s]
    frf : array_like
        Complex FRF values [unit of the FRF]
    kind : {"receptance", "mobility", "accelerance"}, optional
        Model :math:`A(j\omega)^p/(\omega_n^2 - \omega^2 + 2j\zeta\omega_n\omega)`, p = 0, 1, 2.
    band : tuple of float, optional
        (low, high): fit only inside this frequency band, in the units of ``frequency``.
    hz : bool, optional
        Frequencies (and band) in Hz; results in rad/s.
    residuals : bool, optional
        Also fit the terms :math:`(-L/\omega^2 + U)(j\omega)^p` that stand for the modes
        below and above the band (complex L and U, in the receptance).

    Returns
    -------
    FRFFit
        ωn, ζ, the complex modal constant A (1/m for a single mass), the relative residual
        :math:`\|H - \hat H\|/\|H\|` and :math:`R^2`.

    Notes
    -----
    The model is linear in A, which is eliminated inside the residual (variable
    projection); the search is over :math:`\ln\omega_n` and ζ, from the half-power estimate
    when it exists, otherwise from the magnitude peak.

    Examples
    --------
    >>> import numpy as np
    >>> w = np.linspace(1, 30, 300)
    >>> H = 0.5j * w / (100 - w**2 + 2j * 0.6 * 10 * w)   # heavily damped mobility
    >>> fit = fit_frf(w, H, kind="mobility")
    >>> round(fit.natural_frequency, 8), round(fit.damping_ratio, 8), round(fit.modal_constant.real, 8)
    (10.0, 0.6, 0.5)
    """
    from scipy import optimize

    power = _kind(kind)
    w, H = _frf_data(frequency, frf, hz, complex_required=True)
    if band is not None:
        lo, hi = (float(b) * (2 * np.pi if hz else 1.0) for b in band)
        if not lo < hi:
            raise ValueError(f"band must be (low, high) with low < high; got {band!r}")
        keep = (w >= lo) & (w <= hi)
        if keep.sum() < 5:
            raise ValueError(f"band {band!r} holds {int(keep.sum())} points; at least 5 needed")
        w, H = w[keep], H[keep]
    if residuals:  # the lower residual -L/w^2 is infinite at w = 0: that point is left out
        w, H = w[w > 0], H[w > 0]
    # fitted in units of the highest frequency and of the largest magnitude, so that no
    # power of w or |H|^2 overflows or underflows: H = A_u h_u w_u^(2 - p) shape(w / w_u)
    w_unit, h_unit = float(w[-1]), float(np.max(np.abs(H)))
    band_edges = float(w[0]), float(w[-1])
    w, H = w / w_unit, H / h_unit

    extra = (np.column_stack([-(1j * w) ** power / w**2, (1j * w) ** power])
             if residuals else np.empty((w.size, 0)))

    def linear(shape):
        """A (and L, U) by complex least squares for the given shape."""
        if not residuals:
            return np.array([np.vdot(shape, H) / np.vdot(shape, shape)]), shape[:, None]
        B = np.column_stack([shape, extra])
        return np.linalg.lstsq(B, H, rcond=None)[0], B

    def residual(theta):
        with np.errstate(all="ignore"):  # a search step onto an undamped resonance
            shape = _frf_shape(w, math.exp(min(float(theta[0]), 700.0)), abs(theta[1]), power)
            if not np.all(np.isfinite(shape)):
                return np.full(2 * w.size, 1e100)  # a finite wall the search turns back from
            coef, B = linear(shape)
            r = B @ coef - H
        return np.concatenate([r.real, r.imag])

    starts = []
    try:
        hp = half_power(w, H, kind=kind)
        starts.append((hp.natural_frequency, hp.damping_ratio))
    except ValueError:
        pass
    peak = float(w[np.argmax(np.abs(H) / np.maximum(w, 1e-300) ** power)])
    starts += [(max(peak, w[0] if w[0] > 0 else w[1]), z) for z in (0.05, 0.3, 1.0)]
    best = None
    norm2 = float(np.sum(np.abs(H) ** 2))
    for wn0, z0 in starts:
        sol = optimize.least_squares(residual, [math.log(wn0), z0], method="lm", xtol=1e-15,
                                     ftol=1e-15, gtol=1e-15, max_nfev=2000)
        if best is None or sol.cost < best.cost:
            best = sol
        # the fit criterion: the single mode explains 99 % of the data's energy (relative
        # residual below 0.1) at a damping ratio away from 0; the other starts only serve
        # fits that miss it
        if 2 * best.cost <= 0.01 * norm2 and abs(best.x[1]) > 1e-6:
            break
    wn_u, zeta = math.exp(min(float(best.x[0]), 700.0)), abs(float(best.x[1]))
    shape = _frf_shape(w, wn_u, zeta, power)
    coef, B = linear(shape)
    A_u = complex(coef[0])
    r = B @ coef - H
    rel = float(np.linalg.norm(r) / np.linalg.norm(H))
    ss_tot = float(np.sum(np.abs(H - H.mean()) ** 2))
    r2 = 1 - float(np.sum(np.abs(r) ** 2)) / ss_tot
    with np.errstate(over="ignore", invalid="ignore"):
        wn = wn_u * w_unit
        A = A_u * h_unit * w_unit ** (2 - power)
        lower = complex(coef[1]) * h_unit * w_unit ** (2 - power) if residuals else 0j
        upper = complex(coef[2]) * h_unit / w_unit**power if residuals else 0j
    if not (math.isfinite(wn) and np.isfinite(A)):
        raise ValueError(f"frf and frequency give a natural frequency or modal constant outside "
                         f"the float64 range (wn = {wn!r}, A = {A!r})")
    doubts = []
    if zeta < 1e-8:
        doubts.append("the damping ratio ended at its bound 0")
    span = w[-1] - w[0]
    if not (w[0] + 0.01 * span < wn_u < w[-1] - 0.01 * span):
        doubts.append(f"the natural frequency {wn:.6g} rad/s ended at or beyond the edge of "
                      f"the band [{band_edges[0]:.6g}, {band_edges[1]:.6g}]")
    if not rel <= 0.3:
        doubts.append(f"the single mode leaves a relative residual of {rel:.3g} (another mode "
                      "in the band, or noise): narrow the band around one peak")
    if best.status == 0:
        doubts.append("the search stopped at its limit of 2000 evaluations, not at an optimum")
    quality = _flag("fit_frf", doubts)
    return FRFFit(natural_frequency=wn, damping_ratio=zeta, modal_constant=A, kind=kind,
                  relative_residual=rel, r_squared=r2, samples=int(w.size), quality=quality,
                  lower_residual=lower, upper_residual=upper)


# ----------------------------------------------------------------------------------------
# several modes at once: LSCF poles, a stabilisation diagram, LSFD residues
# ----------------------------------------------------------------------------------------

# a pole is stable in frequency (damping) when the previous order has one within these
# relative distances
_STABLE_FREQUENCY, _STABLE_DAMPING = 0.01, 0.05
# a mode must appear at this many model orders to be taken as physical
_MIN_PERSISTENCE = 3


@dataclass(frozen=True, eq=False)
class StabilisationDiagram(Result):
    """The poles of the LSCF model of an FRF, order by order.

    Attributes
    ----------
    orders : numpy.ndarray
        Model order (number of poles of the denominator) of each pole [-]
    natural_frequencies : numpy.ndarray
        :math:`|\\lambda|` of each pole [rad/s]
    damping_ratios : numpy.ndarray
        :math:`-\\mathrm{Re}\\,\\lambda/|\\lambda|` of each pole [-]
    stable_frequency : numpy.ndarray
        The previous order has a pole within 1 % in frequency.
    stable_damping : numpy.ndarray
        ... and that pole's damping ratio is within 5 %.
    low, high : float
        The band [rad/s]
    """

    orders: np.ndarray
    natural_frequencies: np.ndarray
    damping_ratios: np.ndarray
    stable_frequency: np.ndarray
    stable_damping: np.ndarray
    low: float
    high: float

    _units = {"low": "rad/s", "high": "rad/s"}
    _hidden = ("orders", "natural_frequencies", "damping_ratios", "stable_frequency",
               "stable_damping")

    @property
    def stable(self) -> np.ndarray:
        """Poles stable in both frequency and damping."""
        return self.stable_frequency & self.stable_damping


@dataclass(frozen=True, eq=False)
class ModalFit(Result):
    """Modes fitted to one or several FRFs of one input (a column of the FRF matrix).

    Attributes
    ----------
    natural_frequencies : numpy.ndarray
        ωn of each mode, ascending [rad/s]
    damping_ratios : numpy.ndarray
        ζ of each mode (the exponential window's share taken off when it was given) [-]
    modal_constants : numpy.ndarray
        (p, N): A of :math:`A/(\\omega_n^2 - \\omega^2 + 2j\\zeta\\omega_n\\omega)` per response
        and mode, the form of :class:`FRFFit` (real for classical damping; φ_o φ_ref for a
        mass-normalised mode) [1/kg]
    residues : numpy.ndarray
        (p, N): R of :math:`R/(j\\omega - \\lambda) + \\bar R/(j\\omega - \\bar\\lambda)`,
        :math:`A = 2j\\omega_d R` [1/(kg s)]
    shapes : numpy.ndarray
        (p, N): the modal constants of each mode scaled to a largest entry of 1 (the mode
        shape seen from the reference) [-]
    lower_residuals, upper_residuals : numpy.ndarray
        (p,): the terms :math:`-L/\\omega^2 + U` that stand for modes below and above the
        band, in the receptance [m/N s², m/N]
    persistence : numpy.ndarray
        Number of model orders at which each mode appeared in the stabilisation diagram [-]
    kind : str
        "receptance", "mobility" or "accelerance".
    order : int
        Highest LSCF model order used [-]
    relative_residual : float
        :math:`\\|H - \\hat H\\|/\\|H\\|` over the band [-]
    quality : str
        "ok", or why the fit is doubtful.
    """

    natural_frequencies: np.ndarray
    damping_ratios: np.ndarray
    modal_constants: np.ndarray
    residues: np.ndarray
    shapes: np.ndarray
    lower_residuals: np.ndarray
    upper_residuals: np.ndarray
    persistence: np.ndarray
    kind: str
    order: int
    relative_residual: float
    quality: str = "ok"

    _units = {"natural_frequencies": "rad/s"}
    _columns = ("natural_frequencies", "damping_ratios", "persistence")
    _hidden = ("modal_constants", "residues", "shapes", "lower_residuals", "upper_residuals")

    def model(self, frequency) -> np.ndarray:
        """The fitted FRFs at angular frequencies, shape (F, p) [unit of the FRF]

        Parameters
        ----------
        frequency : array_like
            Angular frequency, > 0 [rad/s]
        """
        w = np.asarray(frequency, dtype=float)
        lam = _poles(self.natural_frequencies, self.damping_ratios)
        jw = 1j * w[:, None]
        rec = (self.residues[None] / (jw - lam)[:, None, :]
               + self.residues.conj()[None] / (jw - lam.conj())[:, None, :]).sum(axis=-1)
        rec = rec - self.lower_residuals[None] / (w[:, None] ** 2) + self.upper_residuals[None]
        return rec * (1j * w[:, None]) ** _KIND_POWER[self.kind]

    def mac(self, reference) -> np.ndarray:
        """MAC of the fitted shapes against reference shapes (one per column) [-]

        Parameters
        ----------
        reference : array_like
            Reference shapes, p x q, one row per response point [-]
        """
        from .modal import mac

        return mac(self.shapes, reference)


def _poles(wn, zeta):
    """Continuous poles -ζωn + jωd (upper half plane) from ωn and ζ < 1."""
    wn, zeta = np.asarray(wn, float), np.asarray(zeta, float)
    return wn * (-zeta + 1j * np.sqrt(np.maximum((1 - zeta) * (1 + zeta), 0.0)))


def _modal_data(frequency, frf, kind, band, hz):
    """(w, H) over the band, H as (F, p): the responses to one input, validated."""
    power = _kind(kind)
    w = _v.real(frequency, "frequency")
    H = np.asarray(frf)
    if H.dtype.kind not in "biufc":
        raise TypeError(f"frf must be an array of numbers; got {H.dtype}")
    if H.dtype.kind != "c":
        raise ValueError("frf must be complex (real and imaginary parts) for a modal fit")
    if H.ndim == 1:
        H = H[:, None]
    if H.ndim != 2 or w.ndim != 1 or H.shape[0] != w.size:
        raise ValueError(f"frf must be (F,) or (F, responses) with F = frequency.size; got "
                         f"shapes {H.shape} and {w.shape}")
    if not np.all(np.isfinite(H)):
        raise ValueError("frf must be finite (an estimate's NaN frequencies can be left out "
                         "with band, or removed)")
    if np.any(np.diff(w) <= 0):
        raise ValueError("frequency must be strictly increasing")
    w = 2 * np.pi * w if hz else w
    if band is not None:
        lo, hi = (float(b) * (2 * np.pi if hz else 1.0) for b in band)
        if not lo < hi:
            raise ValueError(f"band must be (low, high) with low < high; got {band!r}")
        if hi <= w[0] or lo >= w[-1]:
            raise ValueError(f"band {band!r} lies outside the data ({w[0]:.6g} to "
                             f"{w[-1]:.6g} rad/s)")
        keep = (w >= lo) & (w <= hi)
        w, H = w[keep], H[keep]
    keep = w > 0
    w, H = w[keep], H[keep]
    if w.size < 8:
        raise ValueError(f"frequency holds {w.size} values above 0 in the band; at least 8 "
                         "are needed")
    if not np.any(np.abs(H) > 0):
        raise ValueError("frf is zero everywhere in the band: there is no response to fit")
    return w, H, power


def _lscf(w, H, order, dt):
    """Poles of the common-denominator LSCF model of the given order (real coefficients,
    basis z = exp(jωΔt)); continuous poles ln(z)/Δt."""
    omega = np.exp(1j * np.outer(w * dt, np.arange(order + 1)))  # (K, n + 1)
    R = (omega.conj().T @ omega).real
    S = -np.einsum("kr,ko,ks->ors", omega.conj(), H, omega).real
    T = np.einsum("kr,ko,ks->ors", omega.conj(), np.abs(H) ** 2, omega).real
    Rinv_S = np.linalg.solve(R[None], S)  # (p, n+1, n+1)
    M = (T - np.transpose(S, (0, 2, 1)) @ Rinv_S).sum(axis=0)
    alpha = np.linalg.lstsq(M[:order, :order], -M[:order, order], rcond=None)[0]
    coef = np.r_[alpha, 1.0]
    with np.errstate(divide="ignore", invalid="ignore"):
        lam = np.log(np.roots(coef[::-1]).astype(complex)) / dt
    return lam[np.isfinite(lam)]


def stabilisation_diagram(frequency, frf, *, max_order: int = 40, kind: FRFKind = "receptance",
                          band=None, hz: bool = False) -> StabilisationDiagram:
    r"""Poles of LSCF models of increasing order: the data behind a stabilisation diagram.

    Parameters
    ----------
    frequency : array_like
        Frequencies, increasing; in Hz with ``hz=True`` [rad/s]
    frf : array_like
        Complex FRF, (F,), or (F, p) for p responses to one input [unit of the FRF]
    max_order : int, optional
        Highest number of poles of the model; orders 2, 4, ... up to it [-]
    kind : {"receptance", "mobility", "accelerance"}, optional
        What the FRF relates.
    band : tuple of float, optional
        (low, high) in the units of ``frequency``.
    hz : bool, optional
        Frequencies (and band) in Hz.

    Returns
    -------
    StabilisationDiagram

    Notes
    -----
    The least-squares complex-frequency method (LSCF; the single-reference form of
    PolyMAX) fits :math:`H_o(\omega) = N_o(z)/D(z)` with one real denominator for every
    response, :math:`z = e^{j\omega\Delta t}`, :math:`\Delta t = \pi/\omega_{max}`; the
    numerators are eliminated from the normal equations, and the roots of D are the
    discrete poles :math:`e^{\lambda\Delta t}`. Only poles in the band, with
    :math:`0 < \zeta < 1`, are kept. Physical poles stay put as the order grows; noise
    poles wander.
    """
    w, H, _ = _modal_data(frequency, frf, kind, band, hz)
    return _diagram(w, H, max_order)


def _diagram(w, H, max_order):
    if isinstance(max_order, bool) or not isinstance(max_order, (int, np.integer)) \
            or max_order < 2:
        raise ValueError(f"max_order must be a whole number >= 2; got {max_order!r}")
    limit = 2 * ((w.size - 2) // 2)
    if max_order > limit:
        raise ValueError(f"max_order {max_order} needs more than the band's {w.size} "
                         f"frequencies; at most {limit}")
    Hn = H / np.max(np.abs(H), axis=0)  # each response on one scale
    dt = np.pi / w[-1]
    rows = []
    prev = None
    for n in range(2, max_order + 1, 2):
        lam = _lscf(w, Hn, n, dt)
        lam = lam[(lam.imag > 0) & (lam.real < 0)]
        wn = np.abs(lam)
        z = -lam.real / wn
        ok = (wn >= w[0]) & (wn <= w[-1]) & (z < 1)
        wn, z = wn[ok], z[ok]
        sf = np.zeros(wn.size, bool)
        sd = np.zeros(wn.size, bool)
        if prev is not None and prev[0].size:
            for i in range(wn.size):
                d = np.abs(prev[0] - wn[i]) / wn[i]
                j = int(np.argmin(d))
                sf[i] = d[j] <= _STABLE_FREQUENCY
                sd[i] = sf[i] and abs(prev[1][j] - z[i]) <= _STABLE_DAMPING * z[i]
        rows.append((np.full(wn.size, n), wn, z, sf, sd))
        prev = (wn, z)
    cat = [np.concatenate([r[k] for r in rows]) for k in range(5)]
    return StabilisationDiagram(orders=cat[0], natural_frequencies=cat[1], damping_ratios=cat[2],
                                stable_frequency=cat[3], stable_damping=cat[4],
                                low=float(w[0]), high=float(w[-1]))


def _track(diagram):
    """Clusters of poles that persist across orders: seeded by the highest order's poles,
    each lower order giving at most one pole to a cluster (the nearest within the stability
    tolerances), so that two close modes stay two. Returns (wn, zeta, persistence) of each
    cluster, its pole at the highest order as its estimate."""
    orders = np.unique(diagram.orders)[::-1]
    clusters = []  # [wn, zeta, count, last matched (wn, zeta)]
    for n in orders:
        sel = diagram.orders == n
        wn, z = diagram.natural_frequencies[sel], diagram.damping_ratios[sel]
        taken = set()
        for c in clusters:
            d = np.abs(wn - c[3][0]) / c[3][0]
            dz = np.abs(z - c[3][1]) / np.maximum(c[3][1], 1e-12)
            cand = [i for i in np.argsort(d) if i not in taken and d[i] <= _STABLE_FREQUENCY
                    and dz[i] <= 4 * _STABLE_DAMPING]
            if cand:
                i = cand[0]
                taken.add(i)
                c[2] += 1
                c[3] = (wn[i], z[i])
        for i in range(wn.size):
            if i not in taken:
                clusters.append([wn[i], z[i], 1, (wn[i], z[i])])
    return [(c[0], c[1], c[2]) for c in clusters]


def _lsfd(w, H, lam):
    """Residues R (p, N), lower and upper residuals (p,) of the receptances H (F, p), and
    the fitted H, by linear least squares with the poles fixed."""
    jw = 1j * w[:, None]
    cols = []
    for lr in lam:
        a, b = 1 / (jw - lr), 1 / (jw - np.conj(lr))
        cols += [a + b, 1j * (a - b)]  # R = x + iy: x (a + b) + y i (a - b)
    low = -1.0 / w[:, None] ** 2
    cols += [low, 1j * low, np.ones_like(jw), 1j * np.ones_like(jw)]
    B = np.concatenate(cols, axis=1)  # (F, 2N + 4) complex
    A = np.vstack([B.real, B.imag])
    scale = np.linalg.norm(A, axis=0)
    rhs = np.vstack([H.real, H.imag])
    x = np.linalg.lstsq(A / scale, rhs, rcond=None)[0] / scale[:, None]  # (2N + 4, p)
    N = lam.size
    R = (x[0:2 * N:2] + 1j * x[1:2 * N:2]).T  # (p, N)
    lower = x[2 * N] + 1j * x[2 * N + 1]
    upper = x[2 * N + 2] + 1j * x[2 * N + 3]
    return R, lower, upper, B @ x


def _refine_poles(w, rec, wn, zeta):
    """The poles that minimise the LSFD residual (variable projection: residues and
    residual terms eliminated by linear least squares), from the LSCF estimates."""
    from scipy import optimize

    scale = np.max(np.abs(rec))
    target = rec / scale

    def residual(theta):
        k = wn.size
        with np.errstate(all="ignore"):  # a search step onto an undamped resonance
            lam = _poles(np.exp(np.minimum(theta[:k], 700.0)),
                         np.minimum(np.abs(theta[k:]), 0.999))
            try:
                *_, fitted = _lsfd(w, target, lam)
            except np.linalg.LinAlgError:
                fitted = None
            if fitted is None or not np.all(np.isfinite(fitted)):
                return np.full(2 * target.size, 1e100)  # a finite wall
            r = fitted - target
        return np.concatenate([r.real.ravel(), r.imag.ravel()])

    sol = optimize.least_squares(residual, np.r_[np.log(wn), zeta], method="lm",
                                 xtol=1e-12, ftol=1e-12, max_nfev=200 * (wn.size + 1))
    k = wn.size
    order = np.argsort(sol.x[:k])
    return (np.exp(sol.x[:k])[order], np.minimum(np.abs(sol.x[k:]), 0.999)[order],
            sol.status)


def fit_modes(frequency, frf, modes: int, *, kind: FRFKind = "receptance", band=None,
              hz: bool = False, max_order: int | None = None,
              added_decay_rate: float = 0.0) -> ModalFit:
    r"""Fit several modes at once to one or several FRFs of one input.

    Parameters
    ----------
    frequency : array_like
        Frequencies, increasing; in Hz with ``hz=True`` [rad/s]
    frf : array_like
        Complex FRF, (F,), or (F, p) for p response points and one input (a column of the
        FRF matrix) [unit of the FRF]
    modes : int
        Number of modes in the band [-]
    kind : {"receptance", "mobility", "accelerance"}, optional
        What the FRF relates; the modal constants are those of the receptance.
    band : tuple of float, optional
        (low, high) in the units of ``frequency``; the whole data by default.
    hz : bool, optional
        Frequencies (and band) in Hz; results in rad/s.
    max_order : int, optional
        Highest LSCF model order; by default 4 × modes + 20, capped by the data [-]
    added_decay_rate : float, optional
        The exponential window's :math:`1/\tau` (``FRFEstimate.added_decay_rate``), taken
        off each mode's :math:`\zeta\omega_n` [1/s]

    Returns
    -------
    ModalFit

    Warns
    -----
    MechltiWarning
        Fewer modes persist in the stabilisation diagram than asked for, a mode persists at
        fewer than three orders, the modes leave more than 10 % of the FRF unexplained, or
        a mode's half-power bandwidth 2ζωn is below the frequency step (the FRF does not
        resolve it); the result's ``quality`` says which.

    Notes
    -----
    The poles come from :func:`stabilisation_diagram` (LSCF): the modes are the clusters
    of poles that persist longest across the model orders, each started from its pole at
    the highest order, and each order lends a cluster at most one pole, so that two close
    modes stay two. For given poles, the residues of every response and the residual terms
    :math:`-L/\omega^2 + U` of the modes outside the band follow by linear least squares
    (LSFD) on the receptance :math:`H/(j\omega)^p`; the poles are then refined to minimise
    that least-squares residual (Levenberg–Marquardt over ln ωn and ζ of every mode, the
    linear unknowns eliminated).

    Examples
    --------
    Two modes 1 % apart in frequency:

    >>> import numpy as np
    >>> w = np.linspace(80.0, 120.0, 801)
    >>> H = sum(1.0 / (wn**2 - w**2 + 2j * 0.005 * wn * w) for wn in (99.5, 100.5))
    >>> fit = fit_modes(w, H, 2)
    >>> fit.natural_frequencies.round(6).tolist(), fit.damping_ratios.round(8).tolist()
    ([99.5, 100.5], [0.005, 0.005])
    """
    w, H, power = _modal_data(frequency, frf, kind, band, hz)
    if isinstance(modes, bool) or not isinstance(modes, (int, np.integer)) or modes < 1:
        raise ValueError(f"modes must be a whole number >= 1; got {modes!r}")
    most = (w.size - 4) // 4
    if modes > most:
        raise ValueError(f"modes {modes} is more than the band's {w.size} frequencies can "
                         f"hold (at most {most}: four real unknowns per mode and point)")
    limit = 2 * ((w.size - 2) // 2)
    if max_order is None:
        max_order = min(4 * int(modes) + 20, limit)
    decay = _v.scalar(added_decay_rate, "added_decay_rate", _v.nonnegative)
    with np.errstate(over="ignore"):
        rec = H / (1j * w[:, None]) ** power  # receptance
    rec_unit = float(np.max(np.abs(rec)))
    if not 0 < rec_unit < np.inf:
        raise ValueError("frf divided by (j frequency)^p, the receptance, is outside the "
                         "float64 range")
    rec = rec / rec_unit  # fitted in units of its largest value; scaled back at the end
    diagram = _diagram(w, rec, max_order)
    clusters = sorted(_track(diagram), key=lambda c: -c[2])
    doubts = []
    chosen = [c for c in clusters[:modes] if c[2] >= 2]
    if len(chosen) < modes:
        doubts.append(f"only {len(chosen)} of the {modes} modes asked for persist in the "
                      "stabilisation diagram (the band holds fewer, or noise hides them)")
    if not chosen:
        raise ValueError("frf has no pole that persists across model orders in the band: "
                         "there is no mode to fit (check the band and the data)")
    chosen.sort(key=lambda c: c[0])
    wn = np.array([c[0] for c in chosen])
    zeta = np.array([c[1] for c in chosen])
    persistence = np.array([c[2] for c in chosen])
    weak = persistence < _MIN_PERSISTENCE
    if weak.any():
        doubts.append("modes at " + ", ".join(f"{x:.6g}" for x in wn[weak]) + " rad/s appear "
                      f"at fewer than {_MIN_PERSISTENCE} model orders")
    wn, zeta, status = _refine_poles(w, rec, wn, zeta)
    if status == 0:
        doubts.append("the refinement of the poles stopped at its evaluation limit")
    lam = _poles(wn, zeta)
    R, lower, upper, fitted = _lsfd(w, rec, lam)
    rel = float(np.linalg.norm(fitted - rec) / np.linalg.norm(rec))
    if not rel <= 0.1:
        doubts.append(f"the modes leave a relative residual of {rel:.3g}")
    spacing = float(np.median(np.diff(w)))
    narrow = 2 * zeta * wn < spacing
    if narrow.any():
        doubts.append("the half-power bandwidth 2 zeta wn of the modes at "
                      + ", ".join(f"{x:.6g}" for x in wn[narrow]) + f" rad/s is below the "
                      f"frequency spacing {spacing:.3g} rad/s: the FRF does not resolve them "
                      "(a longer record, or a finer frequency step, does)")
    with np.errstate(over="ignore", invalid="ignore"):
        R, lower, upper = R * rec_unit, lower * rec_unit, upper * rec_unit
    if not (np.all(np.isfinite(R)) and np.all(np.isfinite(lower))
            and np.all(np.isfinite(upper))):
        raise ValueError("frf gives residues outside the float64 range")
    wd = np.imag(lam)
    A = 2j * wd[None, :] * R
    top = np.take_along_axis(A, np.argmax(np.abs(A), axis=0)[None, :], axis=0)
    shapes = A / top
    zeta_true = zeta - decay / wn
    if np.any(zeta_true < 0):
        doubts.append("added_decay_rate is larger than a mode's decay rate")
    quality = _flag("fit_modes", doubts)
    return ModalFit(natural_frequencies=wn, damping_ratios=zeta_true, modal_constants=A,
                    residues=R, shapes=shapes, lower_residuals=lower, upper_residuals=upper,
                    persistence=persistence, kind=kind, order=int(max_order),
                    relative_residual=rel, quality=quality)


# ----------------------------------------------------------------------------------------
# energy
# ----------------------------------------------------------------------------------------


