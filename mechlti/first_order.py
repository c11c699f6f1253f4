r"""First-order systems :math:`\dot x + a x = f(t)` (Angeles, Sections 2.2, 2.4 to 2.7).

The closed forms of the first-order system: the zero-input response (Eq. 2.8), the unit
impulse, step and ramp responses (Eqs. 2.42b, 2.60c, 2.62), the total response to any
input (Eq. 2.86), and the response to harmonic inputs with its magnification factor and
phase (Eqs. 2.112 to 2.124, 2.158). The coefficient ``rate`` is :math:`a = 1/\tau`; every
function broadcasts its numeric arguments and returns a Python float when all are
scalars. :class:`mechlti.FirstOrderSystem` holds a and the input gain and calls these.
"""

from __future__ import annotations

import numpy as np
from scipy import special

from . import _validation as _v
from .harmonic import Part, _check_part
from .sdof import _foh_recursion, _phi2, _quad_convolution, _sampled_input

__all__ = [
    "free_response",
    "impulse_response",
    "step_response",
    "ramp_response",
    "zero_state_response",
    "total_response",
    "magnification_factor",
    "phase_angle",
    "cosine_response",
    "sine_response",
]


def _unit(kind, rate, t):
    a0 = _v.real(rate, "rate")
    t0 = _v.real(t, "t")
    a, t = _v.broadcast(rate=a0, t=t0)
    out = np.zeros(t.shape)
    on = t >= 0.0
    ao, to = a[on], t[on]
    with np.errstate(over="ignore", invalid="ignore"):
        if kind == "impulse":
            out[on] = np.exp(-ao * to)  # Eq. 2.42b
        elif kind == "step":
            out[on] = to * special.exprel(-ao * to)  # Eq. 2.60c
        else:
            out[on] = to * (to * _phi2(-ao * to))  # Eq. 2.62 (corrected)
    # a growing (rate < 0) response past 1.8e308
    _v.refuse_out_of_range(~np.isfinite(out), f"the {kind} response", rate=a, t=t)
    return _v.finish(out, a0, t0)


def free_response(rate, t, x0):
    r"""Zero-input response :math:`x = x_0 e^{-at}` of :math:`\dot x = -a x`.

    Parameters
    ----------
    rate : array_like
        Coefficient :math:`a = 1/\tau`; negative for an unstable system [1/s]
    t : array_like
        Time; the response is zero for t < 0 [s]
    x0 : array_like
        Initial value of the state [unit of x]

    Returns
    -------
    float or numpy.ndarray
        The state at ``t`` [unit of x]

    References
    ----------
    Angeles (2011), Eq. 2.8.

    Examples
    --------
    >>> round(free_response(0.5, 2.0, 3.0), 12)
    1.103638323514
    """
    x00 = _v.real(x0, "x0")
    h = impulse_response(rate, t)
    return _v.finish(np.asarray(h * x00), np.asarray(rate), np.asarray(t), x00)


def impulse_response(rate, t):
    r"""Unit impulse response :math:`h_I = e^{-at}u(t)` of :math:`1/(s + a)`.

    Parameters
    ----------
    rate : array_like
        Coefficient :math:`a`; any real value [1/s]
    t : array_like
        Time; :math:`h_I(0) = h_I(0^+) = 1` [s]

    Returns
    -------
    float or numpy.ndarray
        Response per unit impulse [-]

    References
    ----------
    Angeles (2011), Eqs. 2.39 to 2.42b.

    Examples
    --------
    >>> round(impulse_response(0.4, 1.0), 10)
    0.670320046
    """
    return _unit("impulse", rate, t)


def step_response(rate, t):
    r"""Unit step response :math:`h_S = (1 - e^{-at})u(t)/a` of :math:`1/(s + a)`.

    Parameters
    ----------
    rate : array_like
        Coefficient :math:`a`; any real value, 0 gives :math:`h_S = t` [1/s]
    t : array_like
        Time [s]

    Returns
    -------
    float or numpy.ndarray
        Response per unit step [s]

    Notes
    -----
    Evaluated as :math:`t\,\mathrm{exprel}(-at)`, exact as :math:`at \to 0`.

    References
    ----------
    Angeles (2011), Eqs. 2.59, 2.60a-c.

    Examples
    --------
    >>> round(step_response(0.4, 1.0), 10)
    0.8241998849
    """
    return _unit("step", rate, t)


def ramp_response(rate, t):
    r"""Unit ramp response :math:`h_R = r(t)/a - (1 - e^{-at})u(t)/a^2` of :math:`1/(s + a)`.

    Parameters
    ----------
    rate : array_like
        Coefficient :math:`a`; any real value, 0 gives :math:`h_R = t^2/2` [1/s]
    t : array_like
        Time [s]

    Returns
    -------
    float or numpy.ndarray
        Response per unit ramp [s²]

    Notes
    -----
    **Book erratum (Eq. 2.62).** The text reads :math:`(1-e^{-at})/a` in the second term;
    only :math:`(1-e^{-at})/a^2` is dimensionally consistent and solves Eq. 2.61. Evaluated
    as :math:`t^2\varphi_2(-at)`, :math:`\varphi_2(z) = (e^z - 1 - z)/z^2`, exact as
    :math:`at\to0`.

    References
    ----------
    Angeles (2011), Eqs. 2.61, 2.62 (corrected).

    Examples
    --------
    >>> round(ramp_response(0.4, 5.0), 10)
    7.0958455202
    """
    return _unit("ramp", rate, t)


def _steps(a, h):
    phi = impulse_response(a, h)[:, None, None]
    gamma = step_response(a, h)[:, None]
    lam = ramp_response(a, h)[:, None]
    return phi, gamma, lam


def zero_state_response(rate, t, f):
    r"""Zero-state response of :math:`\dot x = -a x + f`: :math:`\int_0^t f(t-\tau)e^{-a\tau}d\tau`.

    Parameters
    ----------
    rate : float
        Coefficient :math:`a` [1/s]
    t : array_like
        Times; for a sampled input 1-D, strictly increasing and starting at 0 [s]
    f : callable or array_like
        Input, a callable ``f(t)`` or one sample per time in ``t`` [unit of x / s]

    Returns
    -------
    float or numpy.ndarray
        The state at the times ``t`` [unit of x]

    Notes
    -----
    Eq. 2.54. A sampled input is interpolated linearly, and the response at the samples
    is exact for that interpolant (see :func:`mechlti.sdof.zero_state_response`); a callable input is
    integrated by adaptive quadrature.

    References
    ----------
    Angeles (2011), Eqs. 2.54, 2.86.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.linspace(0.0, 5.0, 6)
    >>> x = zero_state_response(0.4, t, t)  # a sampled ramp
    >>> bool(np.allclose(x, ramp_response(0.4, t), rtol=1e-13, atol=0))
    True
    """
    return total_response(rate, t, f, 0.0)


def total_response(rate, t, f, x0):
    r"""Total response of :math:`\dot x = -a x + f`, :math:`x(0^-) = x_0` (Eq. 2.86).

    Parameters
    ----------
    rate : float
        Coefficient :math:`a` [1/s]
    t : array_like
        Times; for a sampled input 1-D, strictly increasing and starting at 0 [s]
    f : callable or array_like
        Input, a callable ``f(t)`` or one sample per time in ``t`` [unit of x / s]
    x0 : float
        Initial state [unit of x]

    Returns
    -------
    float or numpy.ndarray
        The state at the times ``t`` [unit of x]

    Notes
    -----
    :math:`x(t) = e^{-at}x_0 + \int_0^t f(t-\tau)e^{-a\tau}\,d\tau` (Eq. 2.86).

    References
    ----------
    Angeles (2011), Eqs. 2.85, 2.86.

    Examples
    --------
    >>> import numpy as np
    >>> x = total_response(0.7, 3.7, lambda s: np.sin(3 * s) + 0.5, 2.0)
    >>> round(x, 7)
    0.7281442
    """
    a = _v.scalar(rate, "rate")
    x0 = _v.scalar(x0, "x0")
    if callable(f):
        t0 = _v.real(t, "t")

        def kernel(s):
            return impulse_response(a, s)

        free = free_response(a, t0, x0)
        return free + _v.finish(_quad_convolution(kernel, f, t0), t0)
    t, f, h = _sampled_input(t, f)
    z = _foh_recursion(*_steps(a, h), f, h, np.array([x0]))
    return z[:, 0]



# ----------------------------------------------------------------------------------------
# harmonic input
# ----------------------------------------------------------------------------------------


def magnification_factor(frequency_ratio):
    r"""First-order magnification factor :math:`\mu_f = 1/\sqrt{1 + (\omega/a)^2}`.

    Parameters
    ----------
    frequency_ratio : array_like
        :math:`\omega/a = \omega\tau`, >= 0 [-]

    Returns
    -------
    float or numpy.ndarray
        :math:`\mu_f = aM` [-]

    References
    ----------
    Angeles (2011), Eqs. 2.118a, 2.156, 2.158.

    Examples
    --------
    >>> round(magnification_factor(1.0), 7)
    0.7071068
    """
    r0 = _v.nonnegative(frequency_ratio, "frequency_ratio")
    return _v.finish(1.0 / np.hypot(1.0, r0), r0)  # Eq. 2.158


def phase_angle(frequency_ratio):
    r"""First-order phase :math:`\phi_f = -\arctan(\omega/a)`.

    Parameters
    ----------
    frequency_ratio : array_like
        :math:`\omega/a`, >= 0 [-]

    Returns
    -------
    float or numpy.ndarray
        :math:`\phi_f \in (-\pi/2, 0]` [rad]

    References
    ----------
    Angeles (2011), Eqs. 2.118b, 2.158.

    Examples
    --------
    >>> import numpy as np
    >>> round(float(np.degrees(phase_angle(10.0))), 4)
    -84.2894
    """
    r0 = _v.nonnegative(frequency_ratio, "frequency_ratio")
    return _v.finish(-np.arctan(r0), r0)  # Eq. 2.158


def _harmonic(kind, rate, frequency, t, part):
    part = _check_part(part)
    a0 = _v.real(rate, "rate")
    w0 = _v.positive(frequency, "frequency")
    t0 = _v.real(t, "t")
    a, w, t = _v.broadcast(rate=a0, frequency=w0, t=t0)
    d = a * a + w * w
    if kind == "cos":  # Eqs. 2.115 to 2.118
        steady = (a * np.cos(w * t) + w * np.sin(w * t)) / d
        x0 = a / d
    else:  # Eqs. 2.120 to 2.124
        steady = (a * np.sin(w * t) - w * np.cos(w * t)) / d
        x0 = -w / d
    on = t >= 0.0
    with np.errstate(over="ignore"):
        transient = -x0 * np.exp(-a * np.where(on, t, 0.0))
    if part == "steady":
        return _v.finish(steady, a0, w0, t0)
    if part == "transient":
        return _v.finish(np.where(on, transient, 0.0), a0, w0, t0)
    return _v.finish(np.where(on, steady + transient, 0.0), a0, w0, t0)


def cosine_response(rate, frequency, t, *, part: Part = "total"):
    r"""Zero-state response of :math:`\dot x + ax = (\cos\omega t)u(t)`.

    Parameters
    ----------
    rate : array_like
        Coefficient a [1/s]
    frequency : array_like
        Input frequency ω, > 0 [rad/s]
    t : array_like
        Time [s]
    part : {"total", "steady", "transient"}, optional
        The total response, :math:`M\cos(\omega t+\phi)`, or the transient
        :math:`-a e^{-at}/(a^2+\omega^2)`.

    Returns
    -------
    float or numpy.ndarray
        Response per unit input amplitude [s]

    Notes
    -----
    :math:`x_C = (-ae^{-at} + a\cos\omega t + \omega\sin\omega t)/(a^2+\omega^2)` (Eq. 2.115),
    :math:`M = 1/\sqrt{a^2+\omega^2}`, :math:`\phi = -\arctan(\omega/a)` (Eq. 2.118).

    References
    ----------
    Angeles (2011), Eqs. 2.112 to 2.118.

    Examples
    --------
    >>> round(cosine_response(1.0, 1.0, 0.0), 12)
    0.0
    """
    return _harmonic("cos", rate, frequency, t, part)


def sine_response(rate, frequency, t, *, part: Part = "total"):
    r"""Zero-state response of :math:`\dot x + ax = (\sin\omega t)u(t)`.

    Parameters
    ----------
    rate : array_like
        Coefficient a [1/s]
    frequency : array_like
        Input frequency ω, > 0 [rad/s]
    t : array_like
        Time [s]
    part : {"total", "steady", "transient"}, optional
        The total response, :math:`M\sin(\omega t+\phi)`, or the transient
        :math:`\omega e^{-at}/(a^2+\omega^2)`.

    Returns
    -------
    float or numpy.ndarray
        Response per unit input amplitude [s]

    Notes
    -----
    :math:`x_S = (\omega e^{-at} + a\sin\omega t - \omega\cos\omega t)/(a^2+\omega^2)`
    (Eq. 2.120).

    References
    ----------
    Angeles (2011), Eqs. 2.119 to 2.124.

    Examples
    --------
    >>> round(sine_response(1.0, 1.0, 0.0), 12)
    0.0
    """
    return _harmonic("sin", rate, frequency, t, part)
