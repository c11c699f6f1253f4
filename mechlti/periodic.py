r"""Fourier series and the periodic (steady-state) response (Angeles, Section 2.8).

A T-periodic input :math:`f(t) = a_0 + \sum_k a_k\cos k\omega_0 t + b_k\sin k\omega_0 t`,
:math:`\omega_0 = 2\pi/T` (Eq. 2.184), drives a linear system into the steady state
:math:`x_P = M_0 + \sum_k a_k M_k\cos(k\omega_0 t + \phi_k) + b_k M_k\sin(k\omega_0 t + \phi_k)`
(Eqs. 2.201 to 2.214), harmonic by harmonic, with the magnitudes and phases of
:mod:`mechlti.harmonic`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, get_args

import numpy as np

from . import _validation as _v
from . import first_order, harmonic
from ._result import Result
from .systems import FirstOrderSystem, SecondOrderSystem

__all__ = [
    "FourierCoefficients",
    "fourier_coefficients",
    "fourier_series",
    "rms",
    "PeriodicResponse",
    "periodic_response",
    "transmitted_force",
    "Convention",
    "MAX_QUADRATURE_HARMONICS",
]

Convention = Literal["dft", "book"]

#: Largest ``harmonics`` :func:`fourier_coefficients` integrates from a callable: each
#: harmonic costs two adaptive quadratures.
MAX_QUADRATURE_HARMONICS = 2000


@dataclass(frozen=True, eq=False)
class FourierCoefficients(Result):
    """Coefficients of :math:`a_0 + \\sum_{k=1}^{K} a_k\\cos k\\omega_0 t + b_k\\sin k\\omega_0 t`.

    Attributes
    ----------
    a0 : float
        Mean value [unit of f]
    a : numpy.ndarray
        Cosine coefficients :math:`a_1 .. a_K` [unit of f]
    b : numpy.ndarray
        Sine coefficients :math:`b_1 .. b_K` [unit of f]
    period : float
        Period T [s]
    convention : str
        How they were obtained: ``"exact"`` (quadrature of a callable), ``"dft"`` or
        ``"book"`` (from samples; see :func:`fourier_coefficients`).
    """

    a0: float
    a: np.ndarray
    b: np.ndarray
    period: float
    convention: str = "exact"

    _units = {"period": "s"}

    @property
    def harmonics(self) -> int:
        """Number of harmonics K."""
        return int(self.a.size)

    @property
    def fundamental_frequency(self) -> float:
        """:math:`\\omega_0 = 2\\pi/T` [rad/s]."""
        return 2.0 * np.pi / self.period

    def scaled(self, factor: float) -> FourierCoefficients:
        """The coefficients of ``factor * f``.

        Parameters
        ----------
        factor : float
            Scale factor [-]
        """
        c = _v.scalar(factor, "factor")
        return FourierCoefficients(c * self.a0, c * self.a, c * self.b, self.period,
                                   self.convention)

    def derivative(self, order: int = 1) -> FourierCoefficients:
        """The coefficients of the ``order``-th time derivative, term by term.

        Parameters
        ----------
        order : int, optional
            Order of the derivative, >= 0 [-]

        Notes
        -----
        :math:`\\frac{d}{dt}(a\\cos k\\omega_0t + b\\sin k\\omega_0t) = k\\omega_0 b\\cos k\\omega_0t
        - k\\omega_0 a\\sin k\\omega_0 t`; used in Ex. 2.8.6 to obtain :math:`\\ddot s` from s.
        """
        if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or order < 0:
            raise ValueError(f"order must be a whole number >= 0; got {order!r}")
        a, b = self.a.copy(), self.b.copy()
        w = self.fundamental_frequency * np.arange(1, self.harmonics + 1)
        for _ in range(order):
            a, b = w * b, -w * a
        return FourierCoefficients(0.0 if order else self.a0, a, b, self.period,
                                   self.convention)


def _convention(value) -> str:
    if value not in get_args(Convention):
        raise ValueError(f"convention must be one of {get_args(Convention)}; got {value!r}")
    return value


def fourier_coefficients(f, period, harmonics, *, convention: Convention = "dft",
                         endpoint: bool = False, t0=0.0) -> FourierCoefficients:
    r"""Fourier coefficients of a periodic function, from a callable or from samples.

    Parameters
    ----------
    f : callable or array_like
        A callable ``f(t)`` of one float, or N samples :math:`f(t_0 + jT/N)`,
        j = 0 .. N-1, over one period (N + 1 with ``endpoint=True``) [unit of f]
    period : float
        Period T, > 0 [s]
    harmonics : int
        Number of harmonics K, >= 1; from N samples at most :math:`\lfloor N/2\rfloor`,
        from a callable at most :data:`MAX_QUADRATURE_HARMONICS` [-]
    convention : {"dft", "book"}, optional
        How samples are turned into coefficients; validated for a callable too, whose
        coefficients are exact and the same under either convention. ``"dft"``: the
        standard trigonometric interpolation, with the Nyquist coefficient
        :math:`a_{N/2} = \frac1N\sum(-1)^j f_j` (N even).
        ``"book"``: the book's Eqs. 2.190 to 2.192, which use :math:`\frac2N` there, twice
        the standard value; Table 2.1 is computed this way.
    endpoint : bool, optional
        The samples include the closing one, :math:`f(t_0 + T)`, which must then equal the
        first (the function is periodic); it is dropped.
    t0 : float, optional
        Time of the first sample [s]

    Returns
    -------
    FourierCoefficients

    Notes
    -----
    From samples (Eqs. 2.187 to 2.195): :math:`a_0 = \frac1N\sum f_j`,
    :math:`C_k = \frac2N\sum f_j\cos(2\pi kj/N)`, :math:`S_k = \frac2N\sum f_j\sin(2\pi kj/N)`
    (an FFT), rotated by :math:`k\omega_0t_0` into :math:`a_k, b_k`. A callable is integrated
    by adaptive quadrature (Eqs. 2.184b to d): exact coefficients, and ``convention`` does
    not apply.

    **Book erratum (Eq. 2.191).** The book's factor 2/N on the Nyquist term doubles it (a pure
    :math:`\cos(\frac N2\omega_0t)` gives :math:`a_{N/2} = 2`), so its rms estimates (Table
    2.2) can exceed the true rms, contradicting its own Eq. 2.200a. The default here is the
    standard convention; ``convention="book"`` reproduces the book's tables.

    References
    ----------
    Angeles (2011), Section 2.8.2, Eqs. 2.184 to 2.196, Algorithm (Fourier), Table 2.1.

    Examples
    --------
    The compressor slider of Ex. 2.8.5 sampled 4 times per revolution:

    >>> import numpy as np
    >>> s = lambda th: 100 * np.cos(th) + 200 * np.sqrt(1 - 0.25 * np.sin(th) ** 2)
    >>> th = 2 * np.pi * np.arange(4) / 4
    >>> c = fourier_coefficients(s(th), 2 * np.pi, 2, convention="book")
    >>> round(c.a0, 8), c.a.round(8).tolist()
    (186.60254038, [100.0, 26.79491924])
    """
    from scipy import integrate

    T = _v.scalar(period, "period", _v.positive)
    if isinstance(harmonics, bool) or not isinstance(harmonics, (int, np.integer)) or harmonics < 1:
        raise ValueError(f"harmonics must be a whole number >= 1; got {harmonics!r}")
    K = int(harmonics)
    if callable(f) and K > MAX_QUADRATURE_HARMONICS:
        raise ValueError(f"harmonics must be at most {MAX_QUADRATURE_HARMONICS} for a callable "
                         f"(two adaptive quadratures each); got {K}: sample f instead, whose "
                         "coefficients come from one FFT")
    start = _v.scalar(t0, "t0")
    w0 = 2.0 * np.pi / T
    conv = _convention(convention)
    if callable(f):

        def value(t):
            y = float(f(t))
            if not np.isfinite(y):
                raise ValueError(f"f must return finite values; got {y!r} at t = {t!r}")
            return y

        # absolute tolerance from the function's size, so that zero coefficients converge
        probe = np.array([value(start + T * j / 257) for j in range(257)])
        tol = 1e-12 * max(float(np.max(np.abs(probe))), np.finfo(float).tiny) * T

        def quad(g):
            val, _ = integrate.quad(g, start, start + T, limit=1000, epsabs=tol, epsrel=1e-11)
            return val

        a0 = quad(value) / T
        a = np.array([2 / T * quad(lambda t, k=k: value(t) * np.cos(k * w0 * t))
                      for k in range(1, K + 1)])
        b = np.array([2 / T * quad(lambda t, k=k: value(t) * np.sin(k * w0 * t))
                      for k in range(1, K + 1)])
        return FourierCoefficients(a0, a, b, T, "exact")
    y = _v.real(f, "f")
    if y.ndim != 1:
        raise ValueError(f"f must be a callable or a 1-D array of samples; got shape {y.shape}")
    if endpoint:
        if y.size < 2:
            raise ValueError(f"f must hold at least 2 samples with endpoint=True; got {y.size}")
        scale = max(float(np.max(np.abs(y))), np.finfo(float).tiny)
        if abs(y[-1] - y[0]) > 1e-9 * scale:
            raise ValueError(
                "f is not periodic: with endpoint=True its last sample must equal the first; "
                f"got f[0] = {float(y[0])!r} and f[-1] = {float(y[-1])!r}")
        y = y[:-1]
    N = y.size
    if K > N // 2:
        raise ValueError(f"harmonics must be at most N // 2 = {N // 2} for N = {N} samples; "
                         f"got {K}")
    F = np.fft.rfft(y)
    a0 = float(F[0].real / N)  # Eq. 2.187
    k = np.arange(1, K + 1)
    Ck = 2.0 / N * F[k].real  # Eq. 2.190
    Sk = -2.0 / N * F[k].imag
    if N % 2 == 0 and K == N // 2 and conv == "dft":
        Ck[-1] *= 0.5  # the standard Nyquist term; Eq. 2.191 keeps 2/N
        Sk[-1] = 0.0
    c, s = np.cos(k * w0 * start), np.sin(k * w0 * start)
    a = c * Ck - s * Sk  # Eq. 2.195
    b = s * Ck + c * Sk
    return FourierCoefficients(a0, a, b, T, conv)


def fourier_series(coefficients: FourierCoefficients, t):
    """Evaluate a Fourier series at times t (Eq. 2.184a).

    Parameters
    ----------
    coefficients : FourierCoefficients
        The series.
    t : array_like
        Times [s]

    Returns
    -------
    float or numpy.ndarray
        The series at t [unit of f]

    Examples
    --------
    >>> import numpy as np
    >>> c = FourierCoefficients(0.5, np.array([0.0, -0.5]), np.zeros(2), np.pi)
    >>> bool(abs(fourier_series(c, 0.3) - np.sin(2 * 0.3) ** 2) < 1e-15)   # Ex. 2.8.1
    True
    """
    _check_coefficients(coefficients)
    t0 = _v.real(t, "t")
    k = np.arange(1, coefficients.harmonics + 1)
    ph = np.multiply.outer(t0, k * coefficients.fundamental_frequency)
    out = coefficients.a0 + np.cos(ph) @ coefficients.a + np.sin(ph) @ coefficients.b
    return _v.finish(np.asarray(out), t0)


def _check_coefficients(c):
    if not isinstance(c, FourierCoefficients):
        raise TypeError(f"coefficients must be FourierCoefficients; got {type(c).__name__}")


def rms(f, period=None):
    r"""Root-mean-square value over one period.

    Parameters
    ----------
    f : FourierCoefficients, callable or array_like
        Coefficients (Parseval, Eq. 2.199a), a callable over one period (quadrature,
        Eq. 2.199b), or samples over one period, :math:`\sqrt{\overline{f^2}}` [unit of f]
    period : float, optional
        Period, needed for a callable, > 0 [s]

    Returns
    -------
    float
        The rms [unit of f]

    Notes
    -----
    :math:`[f]_{rms}^2 = a_0^2 + \frac12\sum(a_k^2 + b_k^2)` (Eq. 2.198b) for a series; a
    truncated series underestimates it by the truncation error :math:`e_{N_h}^2`
    (Eq. 2.200), unless its Nyquist term was doubled by the book's convention.

    Examples
    --------
    Table 2.2: :math:`\sqrt{1 - \rho^2\sin^2\theta}` with ρ = 0.5 has rms :math:`\sqrt{0.875}`.

    >>> import numpy as np
    >>> round(rms(lambda th: np.sqrt(1 - 0.25 * np.sin(th) ** 2), 2 * np.pi), 7)
    0.9354143
    """
    from scipy import integrate

    if isinstance(f, FourierCoefficients):
        return float(np.sqrt(f.a0**2 + 0.5 * np.sum(f.a**2 + f.b**2)))  # Eq. 2.199a
    if callable(f):
        if period is None:
            raise ValueError("period is needed for the rms of a callable; got None")
        T = _v.scalar(period, "period", _v.positive)
        val, _ = integrate.quad(lambda t: float(f(t)) ** 2, 0.0, T, limit=400, epsabs=1e-14,
                                epsrel=1e-12)
        return float(np.sqrt(val / T))  # Eq. 2.199b
    y = _v.real(f, "f")
    if y.ndim != 1 or y.size == 0:
        raise ValueError(f"f must be a 1-D array of samples over one period; got shape {y.shape}")
    return float(np.sqrt(np.mean(y * y)))


@dataclass(frozen=True, eq=False)
class PeriodicResponse(Result):
    r"""Steady-state response to a periodic input, harmonic by harmonic.

    Attributes
    ----------
    t : numpy.ndarray
        Times [s]
    response : numpy.ndarray
        The response at t [unit of the output]
    mean : float
        Its mean value, the response to :math:`a_0` [unit of the output]
    amplitudes : numpy.ndarray
        Signed amplitude of each harmonic k = 1..K of the response, as
        :math:`A_k\cos(k\omega_0 t + \psi_k)`, with :math:`A_k \ge 0` [unit of the output]
    phases : numpy.ndarray
        Their phases :math:`\psi_k` [rad]
    rms : float
        rms of the truncated response by Parseval [unit of the output]
    truncation_error : float
        Bound on the rms of the neglected harmonics: the input's truncation error (Eq.
        2.200b, when the input's rms is known) times the largest gain beyond harmonic K;
        ``nan`` when the input was given as coefficients only [unit of the output]
    """

    t: np.ndarray
    response: np.ndarray
    mean: float
    amplitudes: np.ndarray
    phases: np.ndarray
    rms: float
    truncation_error: float


def _gains(system, w, what):
    """Complex gains of the system at the frequencies w (rad/s), and the static gain."""
    if isinstance(system, FirstOrderSystem):
        if what != "displacement":
            raise ValueError("a transmitted force needs a SecondOrderSystem; got a "
                             "FirstOrderSystem")
        a, b = system.rate, system.input_gain
        if not a > 0:
            raise ValueError(f"a first-order system needs rate > 0 for a steady state; got "
                             f"{a!r}")
        mag = b / a * np.asarray(first_order.magnification_factor(w / a))
        ph = np.asarray(first_order.phase_angle(w / a))
        return mag * np.exp(1j * ph), b / a  # Eqs. 2.207 to 2.209
    if not isinstance(system, SecondOrderSystem):
        raise TypeError(f"system must be a SecondOrderSystem or FirstOrderSystem; got "
                        f"{type(system).__name__}")
    r = w / system.natural_frequency
    z = system.damping_ratio
    if what == "displacement":  # per newton: mu / k, Eqs. 2.210 to 2.214
        with np.errstate(divide="ignore"):
            mag = np.asarray(harmonic.magnification_factor(r, z)) / system.stiffness
        return mag * np.exp(1j * np.asarray(harmonic.phase_angle(r, z))), 1.0 / system.stiffness
    mag = np.asarray(harmonic.transmissibility(r, z))  # Eqs. 2.166, 2.167
    return mag * np.exp(1j * np.asarray(harmonic.transmissibility_phase(r, z))), 1.0


def _periodic(system, f, period, t, harmonics, what):
    t0 = _v.real(t, "t")
    input_rms = np.nan
    if isinstance(f, FourierCoefficients):
        coeffs = f
        if period is not None and abs(_v.scalar(period, "period", _v.positive) - f.period) > \
                1e-12 * f.period:
            raise ValueError(f"period {period!r} differs from the coefficients' period "
                             f"{f.period!r}")
        if harmonics is not None and harmonics != f.harmonics:
            coeffs = FourierCoefficients(f.a0, f.a[:harmonics], f.b[:harmonics], f.period,
                                         f.convention)
    else:
        if harmonics is None:
            raise ValueError("harmonics is needed when f is not FourierCoefficients; got None")
        coeffs = fourier_coefficients(f, period, harmonics)
        input_rms = rms(f, coeffs.period) if callable(f) else rms(_v.real(f, "f"))
    K = coeffs.harmonics
    w0 = coeffs.fundamental_frequency
    w = w0 * np.arange(1, K + 1)
    if isinstance(system, SecondOrderSystem) and system.damping_ratio == 0 and np.any(
            np.isclose(w, system.natural_frequency, rtol=1e-12)):
        raise ValueError("a harmonic of the input hits the undamped natural frequency: no "
                         "steady state exists (Eq. 2.211)")
    H, H0 = _gains(system, w, what)
    # a_k cos + b_k sin -> Re[(a_k - i b_k) e^{i k w0 t}]; times H
    c = (coeffs.a - 1j * coeffs.b) * H
    amplitudes, phases = np.abs(c), np.angle(c)
    mean = coeffs.a0 * H0 if what == "displacement" else 0.0
    ph = np.multiply.outer(t0, w)
    resp = mean + np.cos(ph) @ c.real - np.sin(ph) @ c.imag
    out_rms = float(np.sqrt(mean**2 + 0.5 * np.sum(amplitudes**2)))
    trunc = np.nan
    if np.isfinite(input_rms):
        e2 = input_rms**2 - (coeffs.a0**2 + 0.5 * np.sum(coeffs.a**2 + coeffs.b**2))
        beyond = w0 * np.arange(K + 1, 4 * K + 64)
        gain = float(np.max(np.abs(_gains(system, beyond, what)[0])))
        trunc = float(np.sqrt(max(e2, 0.0)) * gain)
    return PeriodicResponse(t0, _v.finish(np.asarray(resp), t0), float(mean), amplitudes,
                            phases, out_rms, trunc)


def periodic_response(system, f, period=None, t=0.0, harmonics=None) -> PeriodicResponse:
    r"""Steady-state displacement of a first- or second-order system under a periodic force.

    Parameters
    ----------
    system : SecondOrderSystem or FirstOrderSystem
        The system; its input is the force [N] (the first-order system's input u).
    f : FourierCoefficients, callable or array_like
        The periodic input: coefficients, a callable over one period, or samples over one
        period [N]
    period : float, optional
        Period T (taken from the coefficients when they are given), > 0 [s]
    t : array_like
        Times at which to evaluate the response [s]
    harmonics : int, optional
        Harmonics to keep; needed for a callable or samples [-]

    Returns
    -------
    PeriodicResponse

    Notes
    -----
    Superposition of harmonic steady states (Eqs. 2.201 to 2.205): the mean :math:`a_0/k`
    (second order; :math:`a_0 b/a` first order), and each harmonic scaled by the system's
    gain at :math:`k\omega_0` (Eqs. 2.207 to 2.214, valid in every damping regime). An
    undamped system whose natural frequency is a harmonic of the input has no steady state:
    ``ValueError``.

    References
    ----------
    Angeles (2011), Section 2.8.3, Eqs. 2.201 to 2.214.

    Examples
    --------
    >>> import numpy as np
    >>> from mechlti import SecondOrderSystem
    >>> s = SecondOrderSystem(1.0, 0.4, 4.0)
    >>> r = periodic_response(s, lambda t: 3.0 + np.cos(t), 2 * np.pi, 0.0, harmonics=3)
    >>> round(r.mean, 12), round(float(r.amplitudes[0]), 12)   # 3/k and mu(1/2, 0.1)/k
    (0.75, 0.330409300228)
    """
    return _periodic(system, f, period, t, harmonics, "displacement")


def transmitted_force(system, f, period=None, t=0.0, harmonics=None) -> PeriodicResponse:
    r"""Force transmitted to the foundation by a mass on a spring and dashpot, periodic force.

    Parameters
    ----------
    system : SecondOrderSystem
        The mounted mass.
    f : FourierCoefficients, callable or array_like
        The periodic force on the mass, as in :func:`periodic_response` [N]
    period : float, optional
        Period T, > 0 [s]
    t : array_like
        Times [s]
    harmonics : int, optional
        Harmonics to keep; needed for a callable or samples [-]

    Returns
    -------
    PeriodicResponse
        The transmitted force [N] (its mean, the static force, is left out: 0).

    Notes
    -----
    Each harmonic of the force is passed with the transmissibility :math:`\mu_F(r_k, \zeta)`
    and phase :math:`\psi_k` (Eqs. 2.166, 2.167), as in the compressor foundation of
    Ex. 2.8.6, where the force is :math:`-m\ddot s` of the reciprocating mass.

    References
    ----------
    Angeles (2011), Section 2.7.7.1 and Ex. 2.8.6.
    """
    return _periodic(system, f, period, t, harmonics, "force")
