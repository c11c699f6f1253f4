r"""Shock pulses, shock response spectra and random vibration (after Sections 2.5 and 2.7).

**Pulses.** The classical shock pulses are sums of the inputs whose responses the book
gives in closed form (Section 2.5: shifted steps and ramps, Eq. 2.84; Section 2.7.3: the
unilateral sine and cosine), so the response of a second-order system to each is exact,
in every damping regime: a half-sine :math:`A\sin(\pi t/d)` on [0, d] is
:math:`A[\sin(\omega_p t)u(t) + \sin(\omega_p(t-d))u(t-d)]`, :math:`\omega_p = \pi/d`.

**Shock response spectra.** A base acceleration record, linearly interpolated between its
samples, drives single-dof oscillators; the exact response at the samples is a
second-order recursion (the ramp-invariant filter, as in Smallwood's method and ISO
18431-4), whose coefficients here come from the book's unit step, ramp and impulse
responses at one sampling interval (the first-order-hold recursion of
:func:`mechlti.sdof.zero_state_response`), run by :func:`scipy.signal.lfilter`. The residual
spectrum is exact: after the record the oscillator rings freely from its final state,
and the largest magnitude of a free decay is found in closed form.

**Random vibration.** A PSD specification is a set of breakpoints joined by power laws
(straight lines on log-log axes, the way test standards write them, with slopes in
dB/octave); its mean square is the exact integral of those power laws. The response of a
system is :math:`|H|^2S` (or :math:`\mathbf H\mathbf S\mathbf H^H`), its mean square the
integral of that, by adaptive quadrature on each segment of the specification with the
natural frequencies as break points.

Units: accelerations [m/s²], PSDs of acceleration [(m/s²)²/Hz], frequencies of spectra and
PSDs in Hz (the convention of test standards), natural frequencies of systems in rad/s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from . import _validation as _v
from . import harmonic, sdof
from ._result import Result

__all__ = [
    "Pulse",
    "HalfSine",
    "Haversine",
    "TerminalPeakSawtooth",
    "InitialPeakSawtooth",
    "Trapezoid",
    "Rectangular",
    "ShockSpectrum",
    "shock_response_spectrum",
    "PSDSpec",
    "RandomResponse",
    "random_response",
    "response_psd",
    "miles_rms",
    "peak_factor",
    "Output",
]

#: The response a shock spectrum reports.
Output = Literal["displacement", "velocity", "acceleration", "pseudo_velocity"]
_OUTPUTS = ("displacement", "velocity", "acceleration", "pseudo_velocity")
_TWO_PI = 2.0 * math.pi


# ----------------------------------------------------------------------------------------
# pulses
# ----------------------------------------------------------------------------------------


def _check_output(output) -> str:
    if output not in _OUTPUTS:
        raise ValueError(f"output must be one of {_OUTPUTS}; got {output!r}")
    return output


class Pulse:
    """A shock pulse of ``amplitude`` [m/s²] and ``duration`` [s], zero outside [0, d].

    Parameters
    ----------
    amplitude : float
        Peak acceleration (or force per unit mass), non-zero [m/s²]
    duration : float
        Duration d, > 0 [s]
    """

    __slots__ = ("_a", "_d")

    def __init__(self, amplitude, duration):
        a = _v.scalar(amplitude, "amplitude")
        if a == 0.0:
            raise ValueError("amplitude must be non-zero; got 0.0")
        self._a = a
        self._d = _v.scalar(duration, "duration", _v.positive)

    @property
    def amplitude(self) -> float:
        """Peak value [m/s²]."""
        return self._a

    @property
    def duration(self) -> float:
        """Duration [s]."""
        return self._d

    def __repr__(self) -> str:
        return f"{type(self).__name__}(amplitude={self._a!r}, duration={self._d!r})"

    def __call__(self, t):
        """The pulse at times t.

        Parameters
        ----------
        t : array_like
            Time [s]
        """
        t0 = _v.real(t, "t")
        inside = (t0 >= 0) & (t0 <= self._d)
        return _v.finish(np.where(inside, self._shape(np.clip(t0, 0.0, self._d)), 0.0), t0)

    def _shape(self, t):
        raise NotImplementedError

    def _pieces(self):
        """The pulse as a sum of shifted unit inputs: (kind, shift, weight, frequency)."""
        raise NotImplementedError

    def response(self, natural_frequency, damping_ratio, t, *, output: Output = "displacement",
                 excitation: Literal["base", "force"] = "base"):
        r"""Exact response of :math:`\ddot x + 2\zeta\omega_n\dot x + \omega_n^2x = f(t)` to the
        pulse, from rest.

        Parameters
        ----------
        natural_frequency : float
            Undamped natural frequency, > 0 [rad/s]
        damping_ratio : float
            Damping ratio, >= 0 (any regime) [-]
        t : array_like
            Time [s]
        output : {"displacement", "velocity", "acceleration", "pseudo_velocity"}, optional
            With ``excitation="base"`` (the pulse is the base acceleration): the relative
            displacement and velocity, the absolute acceleration of the mass, or the
            pseudo-velocity :math:`\omega_n z`; with ``"force"`` (the pulse is the force per
            unit mass): the mass's displacement, velocity and acceleration.
        excitation : {"base", "force"}, optional
            What the pulse drives.

        Returns
        -------
        float or numpy.ndarray
            [m], [m/s] or [m/s²]
        """
        output = _check_output(output)
        if excitation not in ("base", "force"):
            raise ValueError(f"excitation must be 'base' or 'force'; got {excitation!r}")
        wn = _v.scalar(natural_frequency, "natural_frequency", _v.positive)
        z = _v.scalar(damping_ratio, "damping_ratio", _v.nonnegative)
        t0 = _v.real(t, "t")
        x = np.zeros(t0.shape)  # response to the pulse as force per unit mass
        v = np.zeros(t0.shape)
        for kind, shift, weight, w in self._pieces():
            s = t0 - shift
            if kind == "step":
                x += weight * np.asarray(sdof.step_response(wn, z, s))
                v += weight * np.asarray(sdof.impulse_response(wn, z, s))
            elif kind == "ramp":
                x += weight * np.asarray(sdof.ramp_response(wn, z, s))
                v += weight * np.asarray(sdof.step_response(wn, z, s))
            elif kind == "sin":  # d/dt x_S = w x_C (the input starts at 0)
                x += weight * np.asarray(harmonic.sine_response(wn, z, w, s))
                v += weight * w * np.asarray(harmonic.cosine_response(wn, z, w, s))
            else:  # cos: d/dt x_C = j_I - w x_S
                x += weight * np.asarray(harmonic.cosine_response(wn, z, w, s))
                v += weight * (np.asarray(sdof.impulse_response(wn, z, s))
                               - w * np.asarray(harmonic.sine_response(wn, z, w, s)))
        if excitation == "force":
            out = {"displacement": x, "velocity": v, "pseudo_velocity": wn * x,
                   "acceleration": np.asarray(self(t0)) - 2 * z * wn * v - wn * wn * x}[output]
        else:  # z = -x: relative motion; the mass's absolute acceleration 2 z wn x' + wn^2 x
            out = {"displacement": -x, "velocity": -v, "pseudo_velocity": -wn * x,
                   "acceleration": 2 * z * wn * v + wn * wn * x}[output]
        return _v.finish(out, t0)


    def peak_response(self, natural_frequency, damping_ratio, *,
                      output: Output = "displacement",
                      excitation: Literal["base", "force"] = "base") -> float:
        """Largest magnitude of :meth:`response` over all t >= 0.

        Parameters
        ----------
        natural_frequency : float
            Undamped natural frequency, > 0 [rad/s]
        damping_ratio : float
            Damping ratio, >= 0 [-]
        output : {"displacement", "velocity", "acceleration", "pseudo_velocity"}, optional
            As in :meth:`response`.
        excitation : {"base", "force"}, optional
            As in :meth:`response`.

        Returns
        -------
        float
            During the pulse: the largest sample of the closed form on a grid of at least
            64 points per natural period and per pulse, refined by a bounded scalar search;
            after it: the exact largest magnitude of the free decay from the state at the
            pulse's end [m, m/s or m/s²]
        """
        from scipy import optimize

        output = _check_output(output)
        wn = _v.scalar(natural_frequency, "natural_frequency", _v.positive)
        z = _v.scalar(damping_ratio, "damping_ratio", _v.nonnegative)
        d = self._d
        n = int(min(200_000, max(256, 64 * d * wn / _TWO_PI + 64)))
        grid = np.linspace(0.0, d, n)

        def mag(s):
            return abs(float(self.response(wn, z, s, output=output, excitation=excitation)))

        y = np.abs(np.asarray(self.response(wn, z, grid, output=output, excitation=excitation)))
        k = int(np.argmax(y))
        lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, n - 1)]
        best = float(y[k])
        if hi > lo:
            sol = optimize.minimize_scalar(lambda s: -mag(s), bounds=(lo, hi), method="bounded",
                                           options={"xatol": 1e-12 * max(d, 1.0)})
            best = max(best, -float(sol.fun))
        # after the pulse: a free decay from the state at t = d
        xd = float(self.response(wn, z, d, output="displacement", excitation=excitation))
        vd = float(self.response(wn, z, d, output="velocity", excitation=excitation))
        C = {"displacement": np.array([1.0, 0.0]), "velocity": np.array([0.0, 1.0]),
             "pseudo_velocity": np.array([wn, 0.0]),
             "acceleration": np.array([-wn * wn, -2.0 * z * wn])}[output]
        if z == 0.0:  # undamped: the free vibration's amplitude
            amp = math.hypot(C[0] * xd + C[1] * vd, (C[0] * vd - C[1] * wn * wn * xd) / wn)
            return max(best, amp)
        return max(best, _free_peak(wn, z, xd, vd, C))


class Rectangular(Pulse):
    """:math:`A` on [0, d]: :math:`A[u(t) - u(t-d)]`."""

    __slots__ = ()

    def _shape(self, t):
        return np.full(np.shape(t), self._a)

    def _pieces(self):
        return [("step", 0.0, self._a, 0.0), ("step", self._d, -self._a, 0.0)]


class HalfSine(Pulse):
    r""":math:`A\sin(\pi t/d)` on [0, d]."""

    __slots__ = ()

    def _shape(self, t):
        return self._a * np.sin(math.pi * t / self._d)

    def _pieces(self):
        w = math.pi / self._d
        return [("sin", 0.0, self._a, w), ("sin", self._d, self._a, w)]


class Haversine(Pulse):
    r""":math:`A(1 - \cos(2\pi t/d))/2` on [0, d]."""

    __slots__ = ()

    def _shape(self, t):
        return 0.5 * self._a * (1.0 - np.cos(_TWO_PI * t / self._d))

    def _pieces(self):
        w, h = _TWO_PI / self._d, 0.5 * self._a
        return [("step", 0.0, h, 0.0), ("step", self._d, -h, 0.0),
                ("cos", 0.0, -h, w), ("cos", self._d, h, w)]


class TerminalPeakSawtooth(Pulse):
    """Rising linearly from 0 to A over [0, d], then back to 0."""

    __slots__ = ()

    def _shape(self, t):
        return self._a * t / self._d

    def _pieces(self):
        s = self._a / self._d
        return [("ramp", 0.0, s, 0.0), ("ramp", self._d, -s, 0.0),
                ("step", self._d, -self._a, 0.0)]


class InitialPeakSawtooth(Pulse):
    """Jumping to A at 0, falling linearly to 0 at d."""

    __slots__ = ()

    def _shape(self, t):
        return self._a * (1.0 - t / self._d)

    def _pieces(self):
        s = self._a / self._d
        return [("step", 0.0, self._a, 0.0), ("ramp", 0.0, -s, 0.0), ("ramp", self._d, s, 0.0)]


class Trapezoid(Pulse):
    """Rising linearly over ``rise`` [s], flat at A, falling linearly over ``rise`` to 0 at d.

    Parameters
    ----------
    amplitude : float
        Plateau value, non-zero [m/s²]
    duration : float
        Total duration d, > 0 [s]
    rise : float
        Rise (and fall) time, in (0, d/2] [s]
    """

    __slots__ = ("_r",)

    def __init__(self, amplitude, duration, rise):
        super().__init__(amplitude, duration)
        r = _v.scalar(rise, "rise", _v.positive)
        if r > 0.5 * self._d:
            raise ValueError(f"rise must be at most duration / 2 = {0.5 * self._d!r}; got {r!r}")
        self._r = r

    @property
    def rise(self) -> float:
        """Rise and fall time [s]."""
        return self._r

    def __repr__(self) -> str:
        return (f"Trapezoid(amplitude={self._a!r}, duration={self._d!r}, rise={self._r!r})")

    def _shape(self, t):
        r, d = self._r, self._d
        return self._a * np.minimum(1.0, np.minimum(t / r, (d - t) / r))

    def _pieces(self):
        s, r, d = self._a / self._r, self._r, self._d
        return [("ramp", 0.0, s, 0.0), ("ramp", r, -s, 0.0), ("ramp", d - r, -s, 0.0),
                ("ramp", d, s, 0.0)]


# ----------------------------------------------------------------------------------------
# shock response spectra
# ----------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class ShockSpectrum(Result):
    """Shock response spectrum of a base acceleration record.

    Attributes
    ----------
    frequencies : numpy.ndarray
        Natural frequencies of the oscillators [Hz]
    primary : numpy.ndarray
        Largest absolute response during the record [unit of the output]
    residual : numpy.ndarray
        Largest absolute response after it, the oscillator ringing freely from its final state
        (exact, not sampled) [unit of the output]
    maximax : numpy.ndarray
        The larger of the two [unit of the output]
    output : str
        ``"acceleration"`` (absolute), ``"displacement"`` (relative) or
        ``"pseudo_velocity"``.
    damping_ratio : float
        The oscillators' damping ratio; Q = 1/(2ζ) [-]
    """

    frequencies: np.ndarray
    primary: np.ndarray
    residual: np.ndarray
    maximax: np.ndarray
    output: str
    damping_ratio: float

    _units = {"frequencies": "Hz"}
    _columns = ("frequencies", "primary", "residual", "maximax")


def _uniform_record(t, x):
    t = _v.real(t, "t")
    x = _v.real(x, "acceleration")
    if t.ndim != 1 or t.size < 2 or x.shape != t.shape:
        raise ValueError(f"t and acceleration must be 1-D, of one length >= 2; got shapes "
                         f"{t.shape} and {x.shape}")
    _v.uniform_step(t, "the recursion holds one step length", 1e-6)
    return t, x, float((t[-1] - t[0]) / (t.size - 1))


def _free_peak(wn, zeta, x0, v0, C):
    """Largest |C [x(t), x'(t)]| over t >= 0 of a free decay from (x0, v0), exactly.

    Underdamped, y(t) = e^(-sigma t) (a cos wd t + b sin wd t): the stationary points of |y|
    come every pi / wd with magnitudes falling by e^(-sigma pi / wd), so the largest is at
    t = 0 or at the first one. Otherwise y is a sum of two decaying exponentials with at
    most one stationary point.
    """
    y0 = C[0] * x0 + C[1] * v0
    # y' (0): the derivative of C [x, x'] is C [x', -wn^2 x - 2 zeta wn x']
    yd0 = C[0] * v0 + C[1] * (-wn * wn * x0 - 2.0 * zeta * wn * v0)
    sigma = zeta * wn
    best = abs(y0)
    if zeta < 1.0:
        wd = wn * math.sqrt((1.0 - zeta) * (1.0 + zeta))
        a, b = y0, (yd0 + sigma * y0) / wd
        # y' = e^(-sigma t) [(b wd - sigma a) cos + (-a wd - sigma b) sin] = 0
        c1, c2 = b * wd - sigma * a, -a * wd - sigma * b
        if c1 == 0 and c2 == 0:
            return best
        t1 = math.atan2(-c1, c2) / wd  # tan(wd t) = -c1 / c2
        t1 %= math.pi / wd
        y1 = math.exp(-sigma * t1) * (a * math.cos(wd * t1) + b * math.sin(wd * t1))
        return max(best, abs(y1))
    rho = math.sqrt(zeta - 1.0) * math.sqrt(zeta + 1.0)
    l1, l2 = -(zeta - rho) * wn if zeta > 1 else -wn, -(zeta + rho) * wn
    if zeta == 1.0 or l1 == l2:  # critically damped: y = (y0 + (yd0 + wn y0) t) e^(-wn t)
        k = yd0 + wn * y0
        if k != 0:
            ts = 1.0 / wn - y0 / k
            if ts > 0:
                best = max(best, abs((y0 + k * ts) * math.exp(-wn * ts)))
        return best
    c_1 = (yd0 - l2 * y0) / (l1 - l2)  # y = c_1 e^(l1 t) + c_2 e^(l2 t)
    c_2 = y0 - c_1
    if c_1 * l1 != 0:
        ratio = -(c_2 * l2) / (c_1 * l1)  # y' = 0 where e^((l1 - l2) t) = ratio
        if ratio > 0:
            ts = math.log(ratio) / (l1 - l2)
            if ts > 0:
                best = max(best, abs(c_1 * math.exp(l1 * ts) + c_2 * math.exp(l2 * ts)))
    return best


def shock_response_spectrum(t, acceleration, frequencies, damping_ratio=0.05, *,
                            output: Output = "acceleration") -> ShockSpectrum:
    r"""Shock response spectrum of a sampled base acceleration.

    Parameters
    ----------
    t : array_like
        Uniformly spaced times of the record [s]
    acceleration : array_like
        Base acceleration at those times, linearly interpolated between them [m/s²]
    frequencies : array_like
        Natural frequencies of the oscillators, > 0, below the Nyquist frequency [Hz]
    damping_ratio : float, optional
        Damping ratio of the oscillators, in (0, 1) (0.05 is Q = 10) [-]
    output : {"acceleration", "displacement", "pseudo_velocity"}, optional
        Absolute acceleration of the mass, relative displacement, or pseudo-velocity
        :math:`\omega_n z`.

    Returns
    -------
    ShockSpectrum
        Primary, residual and maximax spectra.

    Notes
    -----
    The oscillator is at rest one sampling interval before the first sample, and the input
    rises linearly from zero over that interval; after the last sample it falls linearly to
    zero over one interval (the convention of padding a record with zeros, as pyyeti's
    ``srs`` does), and the residual response is the free decay from the state reached then.
    Frequencies above a tenth of the sampling rate are computed exactly for the
    interpolated record, which is not the physical signal between samples: a warning says
    so above the Nyquist frequency.

    Examples
    --------
    A long rectangular pulse drives an oscillator to twice its level (the static response
    doubled by the sudden onset), whatever its frequency:

    >>> import numpy as np
    >>> t = np.arange(0, 2.0, 1e-4)
    >>> a = np.where(t < 1.0, 9.81, 0.0)
    >>> s = shock_response_spectrum(t, a, [50.0], damping_ratio=1e-4)
    >>> round(float(s.primary[0]) / 9.81, 3)
    2.0
    """
    import warnings

    from scipy import signal

    from ._warnings import MechltiWarning

    t, a, h = _uniform_record(t, acceleration)
    f = _v.positive(frequencies, "frequencies")
    if f.ndim != 1 or f.size == 0:
        raise ValueError(f"frequencies must be a non-empty 1-D array; got shape {f.shape}")
    z = _v.scalar(damping_ratio, "damping_ratio")
    if not 0.0 < z < 1.0:
        raise ValueError(f"damping_ratio must be in (0, 1) for a shock response spectrum (an "
                         f"oscillating, damped oscillator); got {z!r}")
    if output not in ("acceleration", "displacement", "pseudo_velocity"):
        raise ValueError(f"output must be 'acceleration', 'displacement' or "
                         f"'pseudo_velocity'; got {output!r}")
    nyquist = 0.5 / h
    if np.any(f >= nyquist):
        warnings.warn(f"frequencies above the Nyquist frequency {nyquist:.6g} Hz of the record "
                      f"(up to {float(f.max()):.6g} Hz): their spectrum is that of the "
                      "linear interpolation between samples", MechltiWarning, stacklevel=2)
    drive = -a  # z'' + 2 zeta wn z' + wn^2 z = -a
    wn = _TWO_PI * f
    phi = np.asarray(sdof.transition_matrix(wn, z, h)).reshape(f.size, 2, 2)
    js, ji, jr = (np.asarray(g(wn, z, h)).reshape(f.size) for g in (
        sdof.step_response, sdof.impulse_response, sdof.ramp_response))
    Cs = {"acceleration": np.stack([-wn * wn, -2.0 * z * wn], axis=1),
          "displacement": np.stack([np.ones_like(wn), np.zeros_like(wn)], axis=1),
          "pseudo_velocity": np.stack([wn, np.zeros_like(wn)], axis=1)}[output]
    # every filter's coefficients at once. With x_(k+1) = Phi x_k + (Gamma - Lambda/h) f_k
    # + (Lambda/h) f_(k+1) (Gamma, Lambda the states of the unit step and ramp responses at
    # h), y = C x has the transfer function C adj(zI - Phi) (p + (Lambda/h) z) / det(zI - Phi),
    # p = Gamma - Lambda/h, adj(zI - Phi) = z 1 + adj0
    lam = np.stack([jr, js], axis=1) / h  # (nf, 2)
    p = np.stack([js, ji], axis=1) - lam
    adj0 = np.stack([np.stack([-phi[:, 1, 1], phi[:, 0, 1]], axis=1),
                     np.stack([phi[:, 1, 0], -phi[:, 0, 0]], axis=1)], axis=1)
    den = np.stack([np.ones(f.size), -(phi[:, 0, 0] + phi[:, 1, 1]),
                    phi[:, 0, 0] * phi[:, 1, 1] - phi[:, 0, 1] * phi[:, 1, 0]], axis=1)
    num = np.stack([np.einsum("fi,fi->f", Cs, lam),
                    np.einsum("fi,fi->f", Cs, p + np.einsum("fij,fj->fi", adj0, lam)),
                    np.einsum("fi,fi->f", Cs, np.einsum("fij,fj->fi", adj0, p))], axis=1)
    primary = np.empty(f.size)
    zfs = np.empty((f.size, 2))
    zi = np.zeros(2)
    for i in range(f.size):  # one C-level filter pass per oscillator
        y, zfs[i] = signal.lfilter(num[i], den[i], drive, zi=zi)
        primary[i] = max(float(y.max()), -float(y.min()))
    # after the record the input falls to zero over one interval and stays there; with a
    # zero input the filter's final conditions give the next two outputs, y_N = zf_0 and
    # y_(N+1) = -a_1 y_N + zf_1, and y_(N+1) = C Phi x_N fixes the state x_N
    residual = np.empty(f.size)
    for i in range(f.size):
        yN = zfs[i, 0]
        tail = np.array([yN, -den[i, 1] * yN + zfs[i, 1]])
        state = np.linalg.solve(np.vstack([Cs[i], Cs[i] @ phi[i]]), tail)
        residual[i] = _free_peak(float(wn[i]), z, float(state[0]), float(state[1]), Cs[i])
    return ShockSpectrum(f, primary, residual, np.maximum(primary, residual), output, z)


# ----------------------------------------------------------------------------------------
# random vibration
# ----------------------------------------------------------------------------------------


class PSDSpec:
    r"""A PSD specification: breakpoints joined by power laws (straight on log-log axes).

    Parameters
    ----------
    frequencies : array_like
        Breakpoint frequencies, increasing, > 0 [Hz]
    levels : array_like
        PSD at the breakpoints, > 0 [(m/s²)²/Hz]

    Examples
    --------
    A flat 0.04 g²/Hz from 80 to 350 Hz with +3 and -3 dB/octave ramps from 20 Hz and to
    2000 Hz:

    >>> g2 = 9.81**2
    >>> spec = PSDSpec.from_slopes([20, 80, 350, 2000], [3.0, 0.0, -3.0], (80, 0.04 * g2))
    >>> round(spec.rms / 9.81, 3)   # grms
    6.064
    """

    __slots__ = ("_f", "_s")

    def __init__(self, frequencies, levels):
        f = _v.positive(frequencies, "frequencies")
        s = _v.positive(levels, "levels")
        if f.ndim != 1 or f.size < 2 or s.shape != f.shape:
            raise ValueError(f"frequencies and levels must be 1-D, of one length >= 2; got "
                             f"shapes {f.shape} and {s.shape}")
        if np.any(np.diff(f) <= 0):
            i = int(np.argmax(np.diff(f) <= 0))
            raise ValueError(f"frequencies must be increasing; got {float(f[i])!r} then "
                             f"{float(f[i + 1])!r}")
        self._f, self._s = f, s
        f.setflags(write=False)
        s.setflags(write=False)

    @classmethod
    def from_slopes(cls, frequencies, slopes, anchor):
        """Build from breakpoints, a slope per segment and one known level.

        Parameters
        ----------
        frequencies : array_like
            Breakpoint frequencies, increasing [Hz]
        slopes : array_like
            Slope of each segment between consecutive breakpoints [dB/octave]
        anchor : tuple of float
            (frequency, level): a breakpoint and its PSD [Hz, (m/s²)²/Hz]
        """
        f = _v.positive(frequencies, "frequencies")
        sl = _v.real(slopes, "slopes")
        if f.ndim != 1 or sl.shape != (f.size - 1,):
            raise ValueError(f"slopes must hold one slope per segment ({f.size - 1}); got "
                             f"shape {sl.shape}")
        try:
            fa, la = anchor
        except (TypeError, ValueError):
            raise ValueError(f"anchor must be (frequency, level); got {anchor!r}") from None
        fa = _v.scalar(fa, "anchor frequency", _v.positive)
        la = _v.scalar(la, "anchor level", _v.positive)
        k = np.flatnonzero(np.isclose(f, fa, rtol=1e-12, atol=0))
        if k.size == 0:
            raise ValueError(f"anchor frequency must be one of the breakpoints "
                             f"{f.tolist()}; got {fa!r}")
        k = int(k[0])
        exps = sl / (10.0 * math.log10(2.0))  # dB/octave -> power-law exponent
        levels = np.empty(f.size)
        levels[k] = la
        for i in range(k, f.size - 1):
            levels[i + 1] = levels[i] * (f[i + 1] / f[i]) ** exps[i]
        for i in range(k - 1, -1, -1):
            levels[i] = levels[i + 1] / (f[i + 1] / f[i]) ** exps[i]
        return cls(f, levels)

    @property
    def frequencies(self) -> np.ndarray:
        """Breakpoints [Hz]."""
        return self._f

    @property
    def levels(self) -> np.ndarray:
        """PSD at the breakpoints [(m/s²)²/Hz]."""
        return self._s

    @property
    def exponents(self) -> np.ndarray:
        """Power-law exponent of each segment, :math:`\\ln(S_2/S_1)/\\ln(f_2/f_1)` [-]."""
        return np.log(self._s[1:] / self._s[:-1]) / np.log(self._f[1:] / self._f[:-1])

    def __repr__(self) -> str:
        return f"PSDSpec(frequencies={self._f.tolist()}, levels={self._s.tolist()})"

    def __call__(self, frequency):
        """The PSD at frequencies (zero outside the breakpoints' range).

        Parameters
        ----------
        frequency : array_like
            Frequencies [Hz]
        """
        f0 = _v.nonnegative(frequency, "frequency")
        f = np.atleast_1d(f0)
        out = np.zeros(f.shape)
        inside = (f >= self._f[0]) & (f <= self._f[-1])
        i = np.clip(np.searchsorted(self._f, f[inside], side="right") - 1, 0, self._f.size - 2)
        out[inside] = self._s[i] * (f[inside] / self._f[i]) ** self.exponents[i]
        return _v.finish(out.reshape(np.shape(f0)), f0)

    @property
    def mean_square(self) -> float:
        """Exact integral of the power laws over the specification [(m/s²)²]."""
        f1, f2, s1 = self._f[:-1], self._f[1:], self._s[:-1]
        n = self.exponents
        ratio = f2 / f1
        with np.errstate(divide="ignore", invalid="ignore"):
            general = s1 * f1 * (ratio ** (n + 1.0) - 1.0) / (n + 1.0)
        log_case = s1 * f1 * np.log(ratio)  # n = -1
        return float(np.sum(np.where(np.abs(n + 1.0) < 1e-12, log_case, general)))

    @property
    def rms(self) -> float:
        """Root mean square [m/s²]."""
        return math.sqrt(self.mean_square)


@dataclass(frozen=True, eq=False)
class RandomResponse(Result):
    """Stationary random response: mean squares, rms and rates from the spectral moments.

    Attributes
    ----------
    rms : float
        Root mean square of the response [unit of the response]
    rms_velocity : float
        Root mean square of its time derivative [unit of the response / s]
    zero_crossing_rate : float
        Expected up-crossings of zero per second, :math:`\\sqrt{m_2/m_0}` (Rice) [Hz]
    peak_rate : float
        Expected maxima per second, :math:`\\sqrt{m_4/m_2}` (Rice); ``nan`` when the fourth
        moment diverges [Hz]
    quadrature_error : float
        Estimated absolute error of the quadrature of the mean square [unit²]
    """

    rms: float
    rms_velocity: float
    zero_crossing_rate: float
    peak_rate: float
    quadrature_error: float

    _units = {"zero_crossing_rate": "Hz", "peak_rate": "Hz"}


def random_response(system, spec: PSDSpec, *, output: Output = "acceleration",
                    excitation: Literal["base", "force"] = "base", dof: int = 0,
                    input_index: int = 0) -> RandomResponse:
    r"""Response to a stationary random input given by a PSD specification.

    Parameters
    ----------
    system : SecondOrderSystem or MultiDofSystem
        The system; for ``excitation="base"`` a SecondOrderSystem on a moving base, for
        ``"force"`` a force on ``input_index``.
    spec : PSDSpec
        PSD of the base acceleration [(m/s²)²/Hz] or of the force [N²/Hz]
    output : {"displacement", "velocity", "acceleration"}, optional
        Base excitation: relative displacement and velocity, absolute acceleration; force:
        the coordinate's displacement, velocity, acceleration.
    excitation : {"base", "force"}, optional
        What the specification drives.
    dof : int, optional
        Output coordinate of a MultiDofSystem [-]
    input_index : int, optional
        Input column of a MultiDofSystem that the force drives [-]

    Returns
    -------
    RandomResponse

    Notes
    -----
    The response PSD is :math:`|H(2\pi f)|^2S(f)`; its moments
    :math:`m_k = \int f^k|H|^2S\,df` are integrated by :func:`scipy.integrate.quad` on each
    segment of the specification, with the natural frequencies as break points
    (relative tolerance 1e-12).
    """
    from scipy import integrate

    from .systems import MultiDofSystem, SecondOrderSystem

    if output not in ("displacement", "velocity", "acceleration"):
        raise ValueError(f"output must be 'displacement', 'velocity' or 'acceleration'; got "
                         f"{output!r}")
    if excitation not in ("base", "force"):
        raise ValueError(f"excitation must be 'base' or 'force'; got {excitation!r}")
    if not isinstance(spec, PSDSpec):
        raise TypeError(f"spec must be a PSDSpec; got {type(spec).__name__}")
    if isinstance(system, SecondOrderSystem):
        m, c, k = system.mass, system.damping, system.stiffness
        wns = [system.natural_frequency]

        def gain(w):
            d = k - m * w * w + 1j * c * w
            if excitation == "base":  # z / a = -m / d; absolute acceleration (c s + k) / d
                rel = -m / d
                return {"displacement": rel, "velocity": 1j * w * rel,
                        "acceleration": (k + 1j * c * w) / d}[output]
            x = 1.0 / d
            return {"displacement": x, "velocity": 1j * w * x, "acceleration": -w * w * x}[output]
    elif isinstance(system, MultiDofSystem):
        if excitation != "force":
            raise ValueError("excitation='base' needs a SecondOrderSystem; give a "
                             "MultiDofSystem its base motion as forces (-M iota a) instead")
        n = system.n_dof
        if isinstance(dof, bool) or not isinstance(dof, (int, np.integer)) or not 0 <= dof < n:
            raise ValueError(f"dof must be an index in [0, {n}); got {dof!r}")
        E = system.input_matrix
        if isinstance(input_index, bool) or not isinstance(input_index, (int, np.integer)) or \
                not 0 <= input_index < E.shape[1]:
            raise ValueError(f"input_index must be an input column in [0, {E.shape[1]}); got "
                             f"{input_index!r}")
        power = {"displacement": 0, "velocity": 1, "acceleration": 2}[output]
        modes = system.modes()
        wns = [w for w, kd in zip(modes.natural_frequencies, modes.kinds, strict=True)
               if kd == "elastic"]
        Mm, Cm, Km = system.mass, system.damping + system.gyroscopic, system.stiffness
        e = E[:, input_index]

        def gain(w):  # the direct solve of the dynamic stiffness (as MultiDofSystem.frf)
            x = np.linalg.solve(Km - w * w * Mm + 1j * w * Cm, e)[dof]
            return complex(x * (1j * w) ** power)
    else:
        raise TypeError(f"system must be a SecondOrderSystem or MultiDofSystem; got "
                        f"{type(system).__name__}")

    def moment(power):
        total, err = 0.0, 0.0
        for lo, hi in zip(spec.frequencies[:-1], spec.frequencies[1:], strict=True):
            pts = [w / _TWO_PI for w in wns if lo < w / _TWO_PI < hi]
            val, e = integrate.quad(
                lambda f: f**power * abs(gain(_TWO_PI * f)) ** 2 * float(spec(f)), lo, hi,
                points=pts or None, limit=400, epsabs=0.0, epsrel=1e-12)
            total += val
            err += e
        return total, err

    m0, e0 = moment(0)
    m2, _ = moment(2)
    m4, _ = moment(4)
    return RandomResponse(rms=math.sqrt(m0), rms_velocity=_TWO_PI * math.sqrt(m2),
                          zero_crossing_rate=math.sqrt(m2 / m0) if m0 > 0 else math.nan,
                          peak_rate=math.sqrt(m4 / m2) if m2 > 0 else math.nan,
                          quadrature_error=e0)


def response_psd(system, specs, frequency, *, output: Output = "acceleration",
                 excitation: Literal["base", "force"] = "base", dofs=None):
    r"""Response PSD: :math:`|H|^2S` for one input, :math:`\mathbf H\mathbf S\mathbf H^H` for
    several.

    Parameters
    ----------
    system : SecondOrderSystem or MultiDofSystem
        A SecondOrderSystem on a moving base (``excitation="base"``) or driven by a force;
        a MultiDofSystem driven by forces on its inputs.
    specs : PSDSpec or sequence of PSDSpec
        The input PSD; for a MultiDofSystem one per input column, uncorrelated (a
        diagonal input spectral matrix) [(m/s²)²/Hz or N²/Hz]
    frequency : array_like
        Frequencies, 1-D, >= 0 [Hz]
    output : {"displacement", "velocity", "acceleration"}, optional
        As in :func:`random_response`.
    excitation : {"base", "force"}, optional
        As in :func:`random_response`.
    dofs : sequence of int, optional
        Output degrees of freedom of a MultiDofSystem; all by default.

    Returns
    -------
    numpy.ndarray
        SecondOrderSystem: shape (F,), real; MultiDofSystem: (F, outputs, outputs), the
        Hermitian spectral matrix of the outputs (its diagonal the auto-PSDs)
        [unit of the output² / Hz]
    """
    from .systems import MultiDofSystem, SecondOrderSystem

    if output not in ("displacement", "velocity", "acceleration"):
        raise ValueError(f"output must be 'displacement', 'velocity' or 'acceleration'; got "
                         f"{output!r}")
    f = _v.nonnegative(frequency, "frequency")
    if f.ndim != 1:
        raise ValueError(f"frequency must be a 1-D array; got shape {f.shape}")
    w = _TWO_PI * f
    if isinstance(system, SecondOrderSystem):
        if not isinstance(specs, PSDSpec):
            raise TypeError(f"specs must be a PSDSpec for a SecondOrderSystem; got "
                            f"{type(specs).__name__}")
        m, c, k = system.mass, system.damping, system.stiffness
        d = k - m * w * w + 1j * c * w
        if excitation == "base":
            rel = -m / d
            H = {"displacement": rel, "velocity": 1j * w * rel,
                 "acceleration": (k + 1j * c * w) / d}[output]
        elif excitation == "force":
            H = {"displacement": 1 / d, "velocity": 1j * w / d,
                 "acceleration": -w * w / d}[output]
        else:
            raise ValueError(f"excitation must be 'base' or 'force'; got {excitation!r}")
        return np.abs(H) ** 2 * np.asarray(specs(f))
    if not isinstance(system, MultiDofSystem):
        raise TypeError(f"system must be a SecondOrderSystem or MultiDofSystem; got "
                        f"{type(system).__name__}")
    if excitation != "force":
        raise ValueError("excitation='base' needs a SecondOrderSystem; give a MultiDofSystem "
                         "its base motion as forces (-M iota a) instead")
    m_in = system.input_matrix.shape[1]
    seq = [specs] if isinstance(specs, PSDSpec) else list(specs)
    if len(seq) != m_in or not all(isinstance(x, PSDSpec) for x in seq):
        raise ValueError(f"specs must hold one PSDSpec per input column ({m_in}); got "
                         f"{len(seq)} items")
    kind = {"displacement": "receptance", "velocity": "mobility",
            "acceleration": "accelerance"}[output]
    H = system.frf(w, kind=kind, dofs=dofs)  # (F, o, i)
    S = np.stack([np.asarray(x(f)) for x in seq], axis=1)  # (F, i)
    return np.einsum("foi,fi,fpi->fop", H, S, np.conj(H))


def miles_rms(natural_frequency, damping_ratio, level):
    r"""Miles' equation: rms absolute acceleration of a single-dof system on a base driven
    by white noise, :math:`\sqrt{(\pi/2) f_n Q S}`.

    Parameters
    ----------
    natural_frequency : array_like
        Natural frequency :math:`f_n`, > 0 [Hz]
    damping_ratio : array_like
        Damping ratio, > 0; Q = 1/(2ζ) [-]
    level : array_like
        Base acceleration PSD at :math:`f_n`, > 0 [(m/s²)²/Hz]

    Returns
    -------
    float or numpy.ndarray
        [m/s²]

    Notes
    -----
    Exact for white noise over all frequencies in the limit ζ → 0; the exact white-noise
    value is :math:`\sqrt{(\pi/2) f_n S (1 + 4\zeta^2)/(2\zeta)}`, so Miles' form is low by
    the factor :math:`1/\sqrt{1 + 4\zeta^2}` (2 % at ζ = 0.1). Against a band-limited
    specification, :func:`random_response` integrates the real spectrum.
    """
    f = _v.positive(natural_frequency, "natural_frequency")
    z = _v.positive(damping_ratio, "damping_ratio")
    s = _v.positive(level, "level")
    f, z, s = _v.broadcast(natural_frequency=f, damping_ratio=z, level=s)
    # each factor under its own root: f s may overflow where the rms does not
    out = _v.in_range("the Miles rms",
                      lambda f, z, s: np.sqrt(f) * np.sqrt(s) * math.sqrt(0.25 * math.pi)
                      / np.sqrt(z), natural_frequency=f, damping_ratio=z, level=s)
    return _v.finish(out, f, z, s)


def peak_factor(zero_crossing_rate, duration):
    r"""Expected largest peak over the rms of a stationary Gaussian narrow-band response
    (Davenport): :math:`\sqrt{2\ln\nu_0T} + \gamma/\sqrt{2\ln\nu_0T}`, γ = 0.5772.

    Parameters
    ----------
    zero_crossing_rate : array_like
        Expected zero up-crossings per second :math:`\nu_0`, > 0 [Hz]
    duration : array_like
        Duration T, with :math:`\nu_0T > 1` [s]

    Returns
    -------
    float or numpy.ndarray
        Peak factor [-]
    """
    nu = _v.positive(zero_crossing_rate, "zero_crossing_rate")
    T = _v.positive(duration, "duration")
    nu, T = _v.broadcast(zero_crossing_rate=nu, duration=T)
    log_n = np.log(nu) + np.log(T)  # ln(nu0 T) without overflowing the product
    if np.any(log_n <= 0.0):
        raise ValueError(f"zero_crossing_rate * duration must be > 1 (at least one cycle); got "
                         f"{float(np.exp(np.min(log_n)))!r}")
    L = np.sqrt(2.0 * log_n)
    return _v.finish(L + np.euler_gamma / L, nu, T)
