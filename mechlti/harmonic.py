r"""Harmonic response, magnification factors and transmissibility (Angeles, Section 2.7).

Functions of the frequency ratio :math:`r = \omega/\omega_n` and the damping ratio
:math:`\zeta` broadcast against each other and return a Python float when both are
scalars. Phases are in radians and follow the book's convention that the response lags
the input: :math:`\phi \in (-\pi, 0]`, computed with ``atan2``; a literal
:math:`-\arctan(2\zeta r/(1-r^2))` is off by :math:`\pi` above resonance.

The responses to constant and linear inputs of Section 2.7.4 (Eqs. 2.147, 2.149) are the
step and ramp responses of :mod:`mechlti.sdof` (times the input amplitude).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal, get_args

import numpy as np

from . import _validation as _v
from . import sdof
from ._result import Result

__all__ = [
    "magnification_factor",
    "phase_angle",
    "transmissibility",
    "transmissibility_phase",
    "resonance",
    "Resonance",
    "half_power_bandwidth",
    "HalfPower",
    "cosine_response",
    "sine_response",
    "bump_response",
    "Part",
]

Part = Literal["total", "steady", "transient"]


def _ratio_args(frequency_ratio, damping_ratio):
    r0 = _v.nonnegative(frequency_ratio, "frequency_ratio")
    z0 = _v.nonnegative(damping_ratio, "damping_ratio")
    r, z = _v.broadcast(frequency_ratio=r0, damping_ratio=z0)
    return r0, z0, r, z


# up to this frequency ratio and damping ratio the magnification factor takes its fast
# direct form, whose squares cannot overflow there; beyond, the scaled terms
_LARGE_RATIO = 1e50


def _scaled_terms(r, z):
    """1/c, (1 - r^2)/c and 2 zeta r/c for c = max(1, r) max(1, r, zeta): each formed from
    factors of magnitude at most 2, so none overflows for any finite r and zeta."""
    a = np.maximum(r, 1.0)
    b = np.maximum(a, z)
    with np.errstate(under="ignore"):
        return 1.0 / a / b, ((1.0 - r) / a) * ((1.0 + r) / b), 2.0 * (z / b) * (r / a)


def magnification_factor(frequency_ratio, damping_ratio):
    r"""Magnification factor :math:`\mu = 1/\sqrt{(1-r^2)^2 + (2\zeta r)^2}`.

    Parameters
    ----------
    frequency_ratio : array_like
        :math:`r = \omega/\omega_n`, >= 0 [-]
    damping_ratio : array_like
        :math:`\zeta`, >= 0 [-]

    Returns
    -------
    float or numpy.ndarray
        :math:`\mu = \omega_n^2 M`, the steady-state amplitude over its static value
        [-]; ``inf`` at undamped resonance.

    Notes
    -----
    Eq. 2.160 (2.159 when :math:`\zeta = 0`), valid in every damping regime. It is also
    the accelerometer's :math:`\mu_A` (Section 2.7.7.3).

    References
    ----------
    Angeles (2011), Eqs. 2.132a, 2.157, 2.159, 2.160.

    Examples
    --------
    >>> magnification_factor(1.0, 0.1)
    5.0
    """
    r0 = _v.nonnegative(frequency_ratio, "frequency_ratio")
    z0 = _v.nonnegative(damping_ratio, "damping_ratio")
    _v.broadcast(frequency_ratio=r0, damping_ratio=z0)  # shape check only
    # (1 - r^2)^2 + zeta^2 (4 r^2): the r-only factors first, then one pass over the
    # broadcast result, in place (a sweep over many zeta and r costs four array passes)
    if np.any(r0 > _LARGE_RATIO) or np.any(z0 > _LARGE_RATIO):
        r, z = _v.broadcast(frequency_ratio=r0, damping_ratio=z0)
        inv_c, y, x = _scaled_terms(r, z)  # mu = (1/c) / hypot((1 - r^2)/c, 2 zeta r/c)
        with np.errstate(divide="ignore", under="ignore"):
            return _v.finish(inv_c / np.hypot(y, x), r0, z0)
    one_minus = (1.0 - r0) * (1.0 + r0)
    z2, r4, om2 = z0 * z0, 4.0 * r0 * r0, one_minus * one_minus
    shape = np.broadcast_shapes(z2.shape, r4.shape)
    with np.errstate(divide="ignore"):
        if len(shape) == 0 or math.prod(shape) <= 65536:
            out = np.asarray(np.multiply(z2, r4))
            out += om2
            np.sqrt(out, out=out)
            np.divide(1.0, out, out=out)  # Eq. 2.160
            return _v.finish(out, r0, z0)
        # a large sweep: the four passes on chunks of rows that stay in cache, so that the
        # output is written to memory once
        a, b, c = np.broadcast_arrays(z2, r4, om2)
        out = np.empty(shape)
        rows = max(1, 32768 // max(1, math.prod(shape[1:])))
        tmp = np.empty((rows,) + shape[1:])
        for i in range(0, shape[0], rows):
            t = tmp[:min(rows, shape[0] - i)]
            np.multiply(a[i:i + rows], b[i:i + rows], out=t)
            t += c[i:i + rows]
            np.sqrt(t, out=t)
            np.divide(1.0, t, out=out[i:i + rows])  # Eq. 2.160
    return _v.finish(out, r0, z0)


def phase_angle(frequency_ratio, damping_ratio):
    r"""Phase of the steady-state response, :math:`\phi = -\operatorname{atan2}(2\zeta r, 1-r^2)`.

    Parameters
    ----------
    frequency_ratio : array_like
        :math:`r = \omega/\omega_n`, >= 0 [-]
    damping_ratio : array_like
        :math:`\zeta`, >= 0 [-]

    Returns
    -------
    float or numpy.ndarray
        :math:`\phi \in [-\pi, 0]` [rad]; :math:`-\pi/2` at r = 1 for every ζ, the
        :math:`\zeta \to 0^+` limit included.

    Notes
    -----
    The book prints :math:`\phi = -\arctan[2\zeta r/(1-r^2)]` (Eqs. 2.132b, 2.160) and states
    that the response lags by 0 to 180° (Eq. 2.135): ``atan2`` gives that range, a literal
    arctan would give a lead above resonance.

    References
    ----------
    Angeles (2011), Eqs. 2.132b, 2.135, 2.159, 2.160.

    Examples
    --------
    >>> import numpy as np
    >>> round(float(np.degrees(phase_angle(2.0, 0.1))), 5)
    -172.40536
    """
    r0, z0, r, z = _ratio_args(frequency_ratio, damping_ratio)
    # Eq. 2.160, quadrant-safe: atan2(2 zeta r, 1 - r^2) with both arguments divided by the
    # same c > 0 (the same angle)
    _, y, x = _scaled_terms(r, z)
    out = -np.arctan2(x, y)
    out = np.where((r == 1.0) & (z == 0.0), -np.pi / 2, out)
    return _v.finish(out, r0, z0)


def transmissibility(frequency_ratio, damping_ratio):
    r"""Force (and motion) transmissibility :math:`\sqrt{(1+(2\zeta r)^2)/((1-r^2)^2+(2\zeta r)^2)}`.

    Parameters
    ----------
    frequency_ratio : array_like
        :math:`r = \omega/\omega_n`, >= 0 [-]
    damping_ratio : array_like
        :math:`\zeta`, >= 0 [-]

    Returns
    -------
    float or numpy.ndarray
        :math:`\mu_F = F_T/F_0`, the amplitude of the force transmitted to the base over
        the applied force amplitude; equally :math:`\mu_Y = X/Y`, the motion of the mass
        over the motion of its base [-]

    Notes
    -----
    Eq. 2.168 (force) and Eq. 2.171 (base motion) are the same function. It equals 1 at
    :math:`r = \sqrt 2` for every ζ, so isolation needs :math:`r > \sqrt2`. For ζ > 0 it
    falls as :math:`2\zeta/r` (-20 dB/decade) at high frequency; the book's -40 dB/decade
    (Section 2.7.7.1) holds only for ζ = 0.

    References
    ----------
    Angeles (2011), Eqs. 2.166 to 2.171.

    Examples
    --------
    >>> round(transmissibility(2 ** 0.5, 0.3), 12)
    1.0
    """
    r0, z0, r, z = _ratio_args(frequency_ratio, damping_ratio)
    # Eq. 2.168 as hypot(1, 2 zeta r) / hypot(1 - r^2, 2 zeta r), all three terms divided by
    # the same c > 0, so that no intermediate overflows
    inv_c, y, x = _scaled_terms(r, z)
    with np.errstate(divide="ignore", under="ignore"):
        out = np.hypot(inv_c, x) / np.hypot(y, x)
    return _v.finish(out, r0, z0)


def transmissibility_phase(frequency_ratio, damping_ratio):
    r"""Phase of the transmitted force, :math:`\psi = \arctan(2\zeta r) + \phi`.

    Parameters
    ----------
    frequency_ratio : array_like
        :math:`r = \omega/\omega_n`, >= 0 [-]
    damping_ratio : array_like
        :math:`\zeta`, >= 0 [-]

    Returns
    -------
    float or numpy.ndarray
        :math:`\psi` [rad], with :math:`\phi` from :func:`phase_angle`.

    References
    ----------
    Angeles (2011), Eqs. 2.167, 2.169, 2.170.

    Examples
    --------
    >>> import numpy as np
    >>> round(float(np.degrees(transmissibility_phase(1.0, 0.5))), 10)
    -45.0
    """
    r0, z0, r, z = _ratio_args(frequency_ratio, damping_ratio)
    with np.errstate(over="ignore"):  # arctan(inf) = pi/2 is the limit
        lead = np.arctan(2.0 * z * r)
    out = lead + np.asarray(phase_angle(r, z))  # Eq. 2.167
    return _v.finish(out, r0, z0)


@dataclass(frozen=True, eq=False)
class Resonance(Result):
    """Peak of the magnification factor (floats, or arrays shaped like the damping ratio)."""

    frequency_ratio: float
    magnification: float


def resonance(damping_ratio) -> Resonance:
    r"""Resonant frequency ratio and peak magnification.

    Parameters
    ----------
    damping_ratio : array_like
        :math:`\zeta`, >= 0 [-]

    Returns
    -------
    Resonance
        ``frequency_ratio`` :math:`\sqrt{1-2\zeta^2}` and ``magnification``
        :math:`1/(2\zeta\sqrt{1-\zeta^2})` (``inf`` at ζ = 0). For
        :math:`\zeta \ge 1/\sqrt2` there is no resonant peak: both are ``nan`` (μ then
        falls monotonically from its static value 1).

    Notes
    -----
    Not in the book (its Section 2.7.3.2 treats only the undamped case); from
    :math:`d\mu/dr = 0` on Eq. 2.160. Note :math:`\mu(1) = 1/(2\zeta)` exactly, the quality
    factor.

    Examples
    --------
    >>> res = resonance(0.1)
    >>> round(res.frequency_ratio, 6), round(res.magnification, 6)
    (0.989949, 5.025189)
    """
    z0 = _v.nonnegative(damping_ratio, "damping_ratio")
    peak = z0 * z0 < 0.5
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(peak, np.sqrt(np.abs(1.0 - 2.0 * z0 * z0)), np.nan)
        mag = np.where(peak, 1.0 / (2.0 * z0 * np.sqrt(np.abs((1.0 - z0) * (1.0 + z0)))), np.nan)
    return Resonance(_v.finish(ratio, z0), _v.finish(mag, z0))


@dataclass(frozen=True, eq=False)
class HalfPower(Result):
    """Half-power points of the magnification factor, in frequency ratios (floats, or arrays
    shaped like the damping ratio)."""

    lower: float
    upper: float
    bandwidth: float
    quality_factor: float


def half_power_bandwidth(damping_ratio) -> HalfPower:
    r"""Exact half-power frequency ratios, bandwidth and quality factor.

    Parameters
    ----------
    damping_ratio : array_like
        :math:`\zeta`, in (0, :math:`1/\sqrt2`) for a resonant peak [-]

    Returns
    -------
    HalfPower
        ``lower``, ``upper``: the ratios :math:`r_{1,2}` at which :math:`\mu =
        \mu_{max}/\sqrt2`, :math:`r_{1,2}^2 = 1 - 2\zeta^2 \mp 2\zeta\sqrt{1-\zeta^2}`;
        ``bandwidth`` :math:`r_2 - r_1` (:math:`\approx 2\zeta` for small ζ);
        ``quality_factor`` :math:`Q = 1/(2\zeta)`. Where a point does not exist (the lower
        one for :math:`\zeta > \sin(\pi/8) = 0.3827`, both for :math:`\zeta \ge 1/\sqrt2`)
        it is ``nan``, and so is the bandwidth.

    Notes
    -----
    Not in the book; from :math:`\mu^{-2} = 2\mu_{max}^{-2}` on Eq. 2.160, a quadratic in
    :math:`r^2`.

    Examples
    --------
    >>> hp = half_power_bandwidth(0.1)
    >>> round(hp.lower, 6), round(hp.upper, 6), round(hp.bandwidth, 6)
    (0.883743, 1.085817, 0.202073)
    """
    z0 = _v.nonnegative(damping_ratio, "damping_ratio")
    z = z0
    with np.errstate(invalid="ignore", divide="ignore"):
        centre = 1.0 - 2.0 * z * z
        half = 2.0 * z * np.sqrt((1.0 - z) * (1.0 + z))
        upper2 = centre + half
        # lower root by the product of the roots, (1 - 2z^2)^2 - half^2, without cancellation
        product = 1.0 - 8.0 * z * z * (1.0 - z * z)
        lower2 = np.where(upper2 > 0, product / upper2, np.nan)
        exists = z * z < 0.5
        upper = np.where(exists, np.sqrt(upper2), np.nan)
        lower = np.where(exists & (lower2 >= 0), np.sqrt(np.maximum(lower2, 0.0)), np.nan)
        q = 1.0 / (2.0 * z)
    return HalfPower(_v.finish(lower, z0), _v.finish(upper, z0), _v.finish(upper - lower, z0),
                     _v.finish(q, z0))


# ----------------------------------------------------------------------------------------
# total harmonic response
# ----------------------------------------------------------------------------------------


def _check_part(part) -> str:
    if part not in get_args(Part):
        raise ValueError(f"part must be one of {get_args(Part)}; got {part!r}")
    return part


def _sinc_over(eps, t):
    """sin(eps t / 2) / eps, with its limit t/2 at eps = 0."""
    with np.errstate(invalid="ignore", divide="ignore"):
        out = np.sin(0.5 * eps * t) / eps
    return np.where(eps == 0.0, 0.5 * t, out)


def _harmonic(kind, natural_frequency, damping_ratio, frequency, t, part):
    part = _check_part(part)
    wn0 = _v.positive(natural_frequency, "natural_frequency")
    z0 = _v.nonnegative(damping_ratio, "damping_ratio")
    w0 = _v.positive(frequency, "frequency")
    t0 = _v.real(t, "t")
    wn, z, w, t = _v.broadcast(natural_frequency=wn0, damping_ratio=z0, frequency=w0, t=t0)
    # M cos(phi) = (wn^2 - w^2)/D and M sin(phi) = -2 zeta wn w/D (Eq. 2.131), D = (wn^2 -
    # w^2)^2 + (2 zeta wn w)^2; both numerators scaled by 1/u^2, u = max(wn, w), and D through
    # hypot, so that no intermediate overflows when wn and w are far apart
    u = np.maximum(wn, w)
    a_ = ((wn - w) / u) * ((wn + w) / u)
    with np.errstate(over="ignore", under="ignore"):
        b_ = z * (wn / u) * (w / u) * 2.0
        h = np.hypot(a_, b_)
    singular = h == 0.0  # undamped resonance: no steady state
    with np.errstate(divide="ignore", invalid="ignore", over="ignore", under="ignore"):
        mc = a_ / h / h / u / u
        ms = -(b_ / h) / h / u / u
    _v.refuse_out_of_range(~singular & ~(np.isfinite(mc) & np.isfinite(ms)),
                           "the steady-state amplitude M", natural_frequency=wn,
                           damping_ratio=z, frequency=w)
    with np.errstate(over="ignore"):
        wt = w * t
    lost = ~np.isfinite(wt)
    if lost.any():
        i = int(np.argmax(lost))
        raise ValueError(f"frequency * t overflows float64, so the input's phase is lost; got "
                         f"frequency={float(w.flat[i])!r}, t={float(t.flat[i])!r}")
    with np.errstate(over="ignore", invalid="ignore"):
        if kind == "cos":  # x_p = M cos(wt + phi): Eqs. 2.131, 2.132
            steady = mc * np.cos(wt) - ms * np.sin(wt)
            p0, v0 = mc, -w * ms
        else:  # x_p = M sin(wt + phi): Eqs. 2.141, 2.142
            steady = ms * np.cos(wt) + mc * np.sin(wt)
            p0, v0 = ms, w * mc
    on = t >= 0.0
    if part == "steady":
        return _v.finish(np.where(singular, np.nan, steady), wn0, z0, w0, t0)
    tt = np.where(on, t, 0.0)
    free = np.asarray(sdof.free_response(wn, z, tt, np.where(singular, 0.0, p0),
                                         np.where(singular, 0.0, v0)))
    if part == "transient":  # the homogeneous part that cancels the initial state
        out = np.where(singular, np.nan, np.where(on, -free, 0.0))
        return _v.finish(out, wn0, z0, w0, t0)
    total = np.where(on, steady - free, 0.0)
    undamped = z == 0.0
    if np.any(undamped):
        # Eqs. 2.133 and 2.143 without the cancellation near r = 1 (the resonant limit of
        # Section 2.7.3.3)
        eps = wn - w  # (wn^2 - w^2) = eps (wn + w)
        s = _sinc_over(eps, tt)  # sin(eps t / 2) / eps
        if kind == "cos":  # (cos wt - cos wn t) / (wn^2 - w^2)
            und = 2.0 * np.sin(0.5 * (w + wn) * tt) * s / (wn + w)
        else:  # (sin wt - r sin wn t) / (wn^2 - w^2)
            und = (-2.0 * np.cos(0.5 * (w + wn) * tt) * s + np.sin(wn * tt) / wn) / (wn + w)
        total = np.where(undamped & on, und, total)
    _v.refuse_out_of_range(~np.isfinite(total), "the response", natural_frequency=wn,
                           damping_ratio=z, frequency=w, t=t)
    return _v.finish(total, wn0, z0, w0, t0)


def cosine_response(natural_frequency, damping_ratio, frequency, t, *, part: Part = "total"):
    r"""Zero-state response :math:`x_C` to :math:`(\cos\omega t)\,u(t)` (force per unit mass).

    Parameters
    ----------
    natural_frequency : array_like
        Undamped natural frequency, > 0 [rad/s]
    damping_ratio : array_like
        Damping ratio, >= 0 [-]
    frequency : array_like
        Input frequency ω, > 0 [rad/s]
    t : array_like
        Time [s]
    part : {"total", "steady", "transient"}, optional
        The total response, its steady-state part :math:`M\cos(\omega t + \phi)`, or its
        transient part (total minus steady). The last two are ``nan`` at undamped
        resonance, where no steady state exists.

    Returns
    -------
    float or numpy.ndarray
        Displacement per unit amplitude of force per unit mass [s²]

    Notes
    -----
    The total response is the steady state minus the free response from the steady
    state's initial values, :math:`x_C = x_p(t) - [e^{\mathbf At}\mathbf z_p(0)]_1`, which is
    Eq. 2.130a for ζ < 1 and its counterparts for ζ >= 1 (Section 2.7.3.1). Undamped (Eq. 2.133),
    :math:`(\cos\omega t - \cos\omega_n t)/(\omega_n^2 - \omega^2)` is evaluated as a product
    of sines, exact through resonance, where it becomes
    :math:`t\sin(\omega_n t)/(2\omega_n)`. For light damping near resonance the steady
    state and the transient cancel at early times: the absolute error is then about
    :math:`10^{-16}\mu/\omega_n^2`.

    References
    ----------
    Angeles (2011), Eqs. 2.125 to 2.135, and the resonant limit (Section 2.7.3.3).

    Examples
    --------
    Undamped resonance, 1 Hz (Fig. 2.36): :math:`x_C(1.25) = 1.25/(4\pi)`.

    >>> import numpy as np
    >>> round(cosine_response(2 * np.pi, 0.0, 2 * np.pi, 1.25), 7)
    0.0994718
    """
    return _harmonic("cos", natural_frequency, damping_ratio, frequency, t, part)


def sine_response(natural_frequency, damping_ratio, frequency, t, *, part: Part = "total"):
    r"""Zero-state response :math:`x_S` to :math:`(\sin\omega t)\,u(t)` (force per unit mass).

    Parameters
    ----------
    natural_frequency : array_like
        Undamped natural frequency, > 0 [rad/s]
    damping_ratio : array_like
        Damping ratio, >= 0 [-]
    frequency : array_like
        Input frequency ω, > 0 [rad/s]
    t : array_like
        Time [s]
    part : {"total", "steady", "transient"}, optional
        As in :func:`cosine_response`.

    Returns
    -------
    float or numpy.ndarray
        Displacement per unit amplitude of force per unit mass [s²]

    Notes
    -----
    :math:`x_S = x_p(t) - [e^{\mathbf At}\mathbf z_p(0)]_1` with
    :math:`x_p = M\sin(\omega t+\phi)` (Eqs. 2.139, 2.141, 2.142); undamped,
    :math:`(\sin\omega t - r\sin\omega_n t)/(\omega_n^2(1-r^2))` (Eq. 2.143), evaluated
    without cancellation and equal to :math:`(\sin\omega_n t/\omega_n - t\cos\omega_n t)/
    (2\omega_n)` at resonance. It satisfies :math:`x_S = -\dot x_C/\omega + x_I/\omega`
    (Eq. 2.108).

    References
    ----------
    Angeles (2011), Eqs. 2.108, 2.136 to 2.144.

    Examples
    --------
    >>> import numpy as np
    >>> x = sine_response(2.0, 0.0, 1.0, 0.7)   # (sin 0.7 - sin 1.4 / 2) / 3
    >>> bool(abs(x - (np.sin(0.7) - 0.5 * np.sin(1.4)) / 3.0) < 1e-15)
    True
    """
    return _harmonic("sin", natural_frequency, damping_ratio, frequency, t, part)


def bump_response(natural_frequency, damping_ratio, t, wavelength, speed, height=1.0):
    r"""Vehicle crossing a half-sine bump: response to the base input of Section 2.7.8.

    Parameters
    ----------
    natural_frequency : float
        Natural frequency of the suspension, > 0 [rad/s]
    damping_ratio : float
        Damping ratio of the suspension, >= 0 [-]
    t : array_like
        Time; the wheel reaches the bump at t = 0 [s]
    wavelength : float
        Wavelength λ of the sine; the bump is its first half, :math:`\lambda/2` long, > 0 [m]
    speed : float
        Vehicle speed v, > 0 [m/s]
    height : float, optional
        Bump height B [m]

    Returns
    -------
    float or numpy.ndarray
        Displacement z of the sprung mass [m]

    Notes
    -----
    The road profile is :math:`b(t) = B\sin\omega t` for :math:`0 \le t \le T/2` and zero
    otherwise, :math:`\omega = 2\pi v/\lambda`, :math:`T = \lambda/v`, written as two
    unilateral sines :math:`b = B[(\sin\omega t)u(t) + \sin\omega(t - T/2)u(t - T/2)]`. The
    suspension obeys :math:`\ddot z + 2\zeta\omega_n\dot z + \omega_n^2 z = 2\zeta\omega_n\dot b
    + \omega_n^2 b`, so by superposition (Ex. 2.7.1, 2.7.2)
    :math:`z = \omega_n^2B[x_S(t) + x_S(t - T/2)] + 2\zeta\omega_n\omega B[x_C(t) + x_C(t - T/2)]`
    with :math:`x_S, x_C` from :func:`sine_response` and :func:`cosine_response`, which
    are exact through the undamped resonance :math:`r = 1` (Fig. 2.49).

    The book's text (Ex. 2.7.1, Section 2.7.8) writes :math:`\omega = 2\pi r/\lambda`
    with r the wheel radius, and says the bump ends at :math:`t = \lambda/v`; the correct
    forms are
    :math:`\omega = 2\pi v/\lambda` and :math:`t = \lambda/(2v)`.

    References
    ----------
    Angeles (2011), Section 2.7.8, Ex. 2.7.1 and 2.7.2.

    Examples
    --------
    Undamped, r = 0.5 (Fig. 2.48): the peak is :math:`\sqrt3 B` at t = 2/3 s.

    >>> import numpy as np
    >>> round(bump_response(2 * np.pi, 0.0, 2 / 3, wavelength=2.0, speed=1.0), 7)
    1.7320508
    """
    wn = _v.scalar(natural_frequency, "natural_frequency", _v.positive)
    zeta = _v.scalar(damping_ratio, "damping_ratio", _v.nonnegative)
    lam = _v.scalar(wavelength, "wavelength", _v.positive)
    v = _v.scalar(speed, "speed", _v.positive)
    B = _v.scalar(height, "height")
    t0 = _v.real(t, "t")
    w = 2.0 * np.pi * v / lam
    half = 0.5 * lam / v
    out = np.zeros(t0.shape)
    for shift in (0.0, half):
        out = out + wn * wn * B * np.asarray(sine_response(wn, zeta, w, t0 - shift))
        if zeta > 0:
            out = out + 2.0 * zeta * wn * w * B * np.asarray(cosine_response(wn, zeta, w, t0 - shift))
    return _v.finish(out, t0)
