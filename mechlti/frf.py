r"""Frequency-response functions estimated from measured force and response records.

:func:`estimate_frf` averages the cross- and auto-spectra of segments of the records
(Welch's method) and forms one of three estimators from them, for one input or several:

* **H1** :math:`= \mathbf G_{yx}\mathbf G_{xx}^{-1}` (:math:`G_{xy}/G_{xx}` for one input):
  unbiased by noise on the response, biased low by noise on the force;
* **H2** :math:`= G_{yy}/G_{yx}` (one input): unbiased by noise on the force, biased high
  by noise on the response;
* **Hv** :math:`= H_1/|\gamma|` (one input): the geometric mean of H1 and H2 in
  magnitude, the total-least-squares estimate when both records are equally noisy.

Here :math:`G_{xy} = E[\bar X Y]`, as ``scipy.signal.csd(x, y)``, and the coherence
:math:`\gamma^2 = |G_{xy}|^2/(G_{xx}G_{yy})` (the multiple coherence for several inputs)
says which fraction of the response's power the inputs explain linearly: 1 for a
noise-free linear system, lower with noise, leakage or a nonlinearity.

Windows. Random excitation: ``window="hann"`` on overlapping segments (the default).
Impact tests: a whole-record ``window="boxcar"``, with ``force_window`` (the force set to
zero after the hammer's contact, which removes the noise of the force channel) and
``exponential`` (both records multiplied by :math:`e^{-t/\tau}`, which makes a lightly
damped response decay within the record). The exponential window adds :math:`1/\tau` to
every mode's decay rate :math:`\zeta\omega_n`; the estimate carries it as
``added_decay_rate``, and :meth:`FRFEstimate.true_damping_ratio` (and the fits of
:mod:`mechlti.identify`, given it) take it off again.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from . import _validation as _v
from ._result import Result
from .modal import FRFKind  # one definition, in modal

__all__ = ["estimate_frf", "FRFEstimate", "Estimator", "FRFKind"]

#: The three estimators of :func:`estimate_frf`.
Estimator = Literal["H1", "H2", "Hv"]

_WINDOWS = ("hann", "boxcar")
# segments are transformed this many at a time: the cross-spectra accumulate, so memory
# stays bounded by the chunk, not the record
_CHUNK = 64


@dataclass(frozen=True, eq=False)
class FRFEstimate(Result):
    """An FRF estimated from time records, with its coherence.

    Attributes
    ----------
    frequency : numpy.ndarray
        Angular frequencies, 0 to the Nyquist frequency [rad/s]
    frf : numpy.ndarray
        The estimate: shape (F,) for one input and one response, (F, p, m) for p responses
        and m inputs (python-control's layout with frequency first) [unit of the response
        per unit of the force]
    coherence : numpy.ndarray
        Ordinary (one input) or multiple coherence of each response, shape (F,) or (F, p),
        in [0, 1] [-]
    estimator : str
        "H1", "H2" or "Hv".
    kind : str
        What the response measures: "receptance" (displacement), "mobility" (velocity) or
        "accelerance" (acceleration).
    window : str
        The segment window.
    segment : int
        Samples per segment.
    averages : int
        Number of segments averaged.
    added_decay_rate : float
        :math:`1/\\tau` of the exponential window, 0 without one; every mode's
        :math:`\\zeta\\omega_n` is too large by this much [1/s]
    """

    frequency: np.ndarray
    frf: np.ndarray
    coherence: np.ndarray
    estimator: str
    kind: str
    window: str
    segment: int
    averages: int
    added_decay_rate: float

    _units = {"frequency": "rad/s", "added_decay_rate": "1/s"}
    _hidden = ("frf", "coherence")

    @property
    def frequency_hz(self) -> np.ndarray:
        """The frequencies in Hz [Hz]."""
        return self.frequency / (2 * np.pi)

    def true_damping_ratio(self, natural_frequency, damping_ratio):
        """A damping ratio identified on this estimate, less the exponential window's share.

        Parameters
        ----------
        natural_frequency : array_like
            Identified natural frequency [rad/s]
        damping_ratio : array_like
            Identified damping ratio [-]

        Returns
        -------
        float or numpy.ndarray
            :math:`\\zeta - (1/\\tau)/\\omega_n` [-]
        """
        wn = _v.positive(natural_frequency, "natural_frequency")
        z = _v.real(damping_ratio, "damping_ratio")
        return _v.finish(z - self.added_decay_rate / wn, wn, z)


def _segment_means(a, L, step, nseg):
    """Means of the nseg segments of L samples, step apart, of each row of a: from sums of
    blocks of ``step`` samples when L is a multiple of step (one pass), else directly."""
    if L % step == 0:
        k = L // step
        blocks = a[:, :(nseg - 1 + k) * step].reshape(a.shape[0], -1, step).sum(axis=-1)
        sums = sum(blocks[:, j:j + nseg] for j in range(k))
        return sums / L
    view = np.lib.stride_tricks.sliding_window_view(a, L, axis=-1)[:, ::step][:, :nseg]
    return view.mean(axis=-1)


def _channels(value, name: str) -> np.ndarray:
    """A record as a (channels, samples) float array."""
    a = _v.real(value, name)
    if a.ndim == 1:
        a = a[np.newaxis]
    if a.ndim != 2:
        raise ValueError(f"{name} must be 1-D (one channel) or 2-D (channels x samples); got "
                         f"shape {a.shape}")
    return a


def estimate_frf(t, force, response, *, estimator: Estimator = "H1", window: str = "hann",
                 segment: int | None = None, overlap: float | None = None,
                 kind: FRFKind = "receptance", force_window: float | None = None,
                 exponential: float | None = None) -> FRFEstimate:
    r"""Estimate an FRF (or an FRF matrix) and its coherence from force and response records.

    Parameters
    ----------
    t : array_like
        Sample times, uniform, 1-D [s]
    force : array_like
        The input record, (N,), or (m, N) for m inputs [N]
    response : array_like
        The response record, (N,), or (p, N) for p responses [unit of the response]
    estimator : {"H1", "H2", "Hv"}, optional
        H1 (default; noise on the response), H2 or Hv (one input only); see the module notes.
    window : {"hann", "boxcar"}, optional
        Window of each segment: "hann" for random excitation (the default), "boxcar" for
        transients that start and end inside the segment (impact tests).
    segment : int, optional
        Samples per segment: N // 8 (at least 16) for a Hann window (eight segments at 50 %
        overlap give fifteen averages), the whole record for a boxcar [-]
    overlap : float, optional
        Fraction of a segment shared with the next, in [0, 1): 0.5 for a Hann window, 0
        for a boxcar [-]
    kind : {"receptance", "mobility", "accelerance"}, optional
        What the response measures (displacement, velocity or acceleration): a label the
        fits of :mod:`mechlti.identify` read; the records are not converted.
    force_window : float, optional
        Impact tests: the force is set to zero from this time after each segment's start
        on (the hammer's contact lasts a few milliseconds; the rest of the force channel is
        noise) [s]
    exponential : float, optional
        Impact tests: time constant τ of an exponential window :math:`e^{-t/\tau}` applied
        to both records from each segment's start; it adds :math:`1/\tau` to every mode's
        decay rate, which the estimate reports as ``added_decay_rate`` [s]

    Returns
    -------
    FRFEstimate

    Notes
    -----
    The segments' FFTs are computed once per channel and every cross-spectrum is formed
    from them (a loop of ``scipy.signal.csd`` over the responses transforms the force once
    per response). With the defaults the spectra equal ``scipy.signal.csd`` and
    ``scipy.signal.welch`` (Hann window, constant detrend, one-sided) to rounding. Only the
    Hann window detrends its segments: a boxcar segment holds a transient that its mean
    would spoil.

    Examples
    --------
    A single-dof receptance under white-noise force, estimated from 2\ :sup:`16` samples;
    below the resonance (10 rad/s) the coherence is near 1 and the estimate near the exact
    receptance :math:`1/(k - m\omega^2 + jc\omega)`:

    >>> import numpy as np
    >>> from mechlti import SecondOrderSystem, discrete
    >>> s = SecondOrderSystem(1.0, 0.4, 100.0)
    >>> T = 0.01
    >>> u = np.random.default_rng(0).standard_normal(2**16)
    >>> x = discrete.simulate(s, T, u).outputs
    >>> est = estimate_frf(np.arange(u.size) * T, u, x, segment=1024)
    >>> k = np.argmin(abs(est.frequency - 5.0))
    >>> w = est.frequency[k]
    >>> bool(est.coherence[k] > 0.99), bool(abs(est.frf[k] * (100 - w**2 + 0.4j * w) - 1) < 0.03)
    (True, True)
    """
    from scipy import fft

    tt = _v.real(t, "t")
    if tt.ndim != 1 or tt.size < 16:
        raise ValueError(f"t must be 1-D with at least 16 samples; got shape {tt.shape}")
    h = _v.uniform_step(tt, "the spectra need a constant sampling rate", 1e-3)
    x, y = _channels(force, "force"), _channels(response, "response")
    N = tt.size
    for a, name in ((x, "force"), (y, "response")):
        if a.shape[1] != N:
            raise ValueError(f"{name} must hold one sample per time (t has {N}); got "
                             f"{a.shape[1]} samples")
    flat = np.flatnonzero(np.ptp(x, axis=1) == 0)
    if flat.size:
        raise ValueError(f"force channel {int(flat[0])} is constant: it excites nothing")
    if estimator not in ("H1", "H2", "Hv"):
        raise ValueError(f"estimator must be 'H1', 'H2' or 'Hv'; got {estimator!r}")
    m, p = x.shape[0], y.shape[0]
    if estimator != "H1" and m != 1:
        raise ValueError(f"estimator {estimator!r} takes one input; got {m} force channels "
                         "(use 'H1' for several inputs)")
    if window not in _WINDOWS:
        raise ValueError(f"window must be one of {_WINDOWS}; got {window!r}")
    if kind not in ("receptance", "mobility", "accelerance"):
        raise ValueError(f"kind must be 'receptance', 'mobility' or 'accelerance'; got {kind!r}")
    if segment is None:
        segment = max(N // 8, min(N, 16)) if window == "hann" else N
    if isinstance(segment, bool) or not isinstance(segment, (int, np.integer)) \
            or not 16 <= segment <= N:
        raise ValueError(f"segment must be a whole number of samples in [16, {N}]; got "
                         f"{segment!r}")
    L = int(segment)
    if overlap is None:
        overlap = 0.5 if window == "hann" else 0.0
    overlap = _v.scalar(overlap, "overlap")
    if not 0.0 <= overlap < 1.0:
        raise ValueError(f"overlap must be in [0, 1); got {overlap!r}")
    step = max(L - int(round(overlap * L)), 1)
    nseg = 1 + (N - L) // step
    if m > 1 and nseg < m:
        raise ValueError(f"{m} inputs need at least {m} segments to separate; got {nseg} "
                         "(shorten segment)")
    tau = None if exponential is None else _v.scalar(exponential, "exponential", _v.positive)
    cut = None if force_window is None else _v.scalar(force_window, "force_window",
                                                      _v.positive)
    from scipy.signal import get_window

    w = get_window("hann", L) if window == "hann" else np.ones(L)  # periodic, as csd's
    wx = np.broadcast_to(w, (m, L)).copy()
    wy = np.broadcast_to(w, (p, L)).copy()
    if cut is not None:
        wx[:, np.arange(L) * h > cut] = 0.0
    if tau is not None:
        decay = np.exp(-np.arange(L) * h / tau)
        wx *= decay
        wy *= decay
    F = L // 2 + 1
    Gxx = np.zeros((F, m, m), complex)  # Gxx[f, i, j] = sum over segments of conj(X_i) X_j
    Gyx = np.zeros((F, p, m), complex)  # Gyx[f, q, i] = sum of conj(X_i) Y_q: csd(x_i, y_q)
    Gyy = np.zeros((F, p))
    # each channel in units of its largest value, so that no spectrum overflows or
    # underflows; H is scaled back at the end (coherence does not depend on the scales)
    sx = np.max(np.abs(x), axis=1)
    sy = np.max(np.abs(y), axis=1)
    sy = np.where(sy > 0, sy, 1.0)
    x, y = x / sx[:, None], y / sy[:, None]
    # segments as strided views of the records (no copy); the Hann segments' constant
    # detrend enters after the FFT: rfft(w (s - mean)) = rfft(w s) - mean rfft(w)
    seg_x = np.lib.stride_tricks.sliding_window_view(x, L, axis=-1)[:, ::step][:, :nseg]
    seg_y = np.lib.stride_tricks.sliding_window_view(y, L, axis=-1)[:, ::step][:, :nseg]
    if window == "hann":
        means = [_segment_means(a, L, step, nseg) for a in (x, y)]  # (channels, segments)
        W = fft.rfft(w)
        bins = np.flatnonzero(np.abs(W) > 1e-12 * np.abs(W[0]))  # bins 0 and 1 for Hann
        W = W[bins]
    for c in range(0, nseg, _CHUNK):
        part = slice(c, min(c + _CHUNK, nseg))
        X = fft.rfft(seg_x[:, part] * wx[:, None, :], axis=-1, overwrite_x=True)
        Y = fft.rfft(seg_y[:, part] * wy[:, None, :], axis=-1, overwrite_x=True)
        if window == "hann":  # the detrend, on the few bins where the window's spectrum lives
            X[..., bins] -= means[0][:, part, None] * W
            Y[..., bins] -= means[1][:, part, None] * W
        if m == 1:
            Xf = X[0].view(float)
            Gxx[:, 0, 0] += np.einsum("sk,sk->k", Xf, Xf).reshape(F, 2).sum(axis=-1)
            Gyx[:, :, 0] += np.einsum("qsf,sf->fq", Y, X[0].conj())
        else:
            Xc = X.conj()
            Gxx += np.einsum("isf,jsf->fij", Xc, X)
            Gyx += np.einsum("qsf,isf->fqi", Y, Xc)
        Yf = Y.view(float)  # |Y|^2 summed over segments, from the real and imaginary parts
        Gyy += np.einsum("qsk,qsk->qk", Yf, Yf).reshape(p, F, 2).sum(axis=-1).T
    freq = 2 * np.pi * np.arange(F) / (L * h)
    with np.errstate(divide="ignore", invalid="ignore"):
        if m == 1:
            gxx = Gxx[:, 0, 0].real
            gxy = Gyx[:, :, 0]  # (F, p)
            h1 = gxy / gxx[:, None]
            coherence = np.abs(gxy) ** 2 / (gxx[:, None] * Gyy)
            if estimator == "H1":
                H = h1
            elif estimator == "H2":
                H = Gyy / gxy.conj()
            else:
                H = h1 / np.sqrt(coherence)
            H = H[:, :, None]
        else:
            # the model Y_q = sum_j H_qj X_j gives Gyx[q, i] = sum_j H_qj Gxx[i, j]:
            # H^T = Gxx^-1 Gyx^T at each frequency
            try:
                H = np.linalg.solve(Gxx, np.transpose(Gyx, (0, 2, 1))).transpose(0, 2, 1)
            except np.linalg.LinAlgError:
                raise ValueError("force channels are linearly dependent at some frequency: "
                                 "the inputs cannot be separated") from None
            explained = np.einsum("fqi,fqi->fq", H.conj(), Gyx).real
            coherence = explained / Gyy
    coherence = np.clip(np.nan_to_num(coherence, nan=0.0), 0.0, 1.0)
    with np.errstate(over="ignore", invalid="ignore"):
        H = H * (sy[:, None] / sx[None, :])[None]
    lost = ~np.isfinite(H) & np.isfinite(H / (sy[:, None] / sx[None, :])[None])
    if lost.any():
        raise ValueError("the FRF of response over force is outside the float64 range "
                         "(about 1.8e308): rescale response or force")
    bad = ~np.all(np.isfinite(H), axis=(1, 2))
    if bad.any():  # no force power there (the zeros of a hammer's spectrum)
        import warnings

        from ._warnings import MechltiWarning

        H = np.where(bad[:, None, None], np.nan, H)
        warnings.warn(f"estimate_frf: the force has no power at {int(bad.sum())} of {F} "
                      "frequencies; the FRF there is NaN", MechltiWarning, stacklevel=2)
    if m == 1 and p == 1:
        H, coherence = H[:, 0, 0], coherence[:, 0]
    return FRFEstimate(frequency=freq, frf=H, coherence=coherence, estimator=estimator,
                       kind=kind, window=window, segment=L, averages=int(nseg),
                       added_decay_rate=0.0 if tau is None else 1.0 / tau)
