r"""Closed-form time response of first- and second-order systems (Angeles, Ch. 2).

The second-order system is written in the book's normal form (Eq. 1.58)

.. math:: \ddot x + 2\zeta\omega_n\dot x + \omega_n^2 x = f(t),

where :math:`f = \phi/m` is the applied force per unit mass. The state is
:math:`\mathbf z = [x, \dot x]^T` and :math:`\dot{\mathbf z} = \mathbf A\mathbf z + \mathbf b f`
with :math:`\mathbf A = [[0, 1], [-\omega_n^2, -2\zeta\omega_n]]`, :math:`\mathbf b = [0, 1]^T`
(Eqs. 2.15 to 2.18, 2.93). The unit responses below are those of
:math:`1/(s^2 + 2\zeta\omega_n s + \omega_n^2)`: their DC gain is :math:`1/\omega_n^2`, not 1.

The first-order system is :math:`\dot x = -a x + f(t)` (Eq. 2.4, 2.39); ``rate`` is :math:`a`.

Every function broadcasts its numeric arguments against each other and returns a
Python float when all of them are scalars. The unit responses are causal: they are
zero for ``t < 0`` and take their :math:`0^+` value at ``t == 0``.

Numerics
--------
The formulas are evaluated in dimensionless time :math:`\tau = \omega_n t` and arranged so
that no regime loses accuracy:

* underdamped: :math:`\beta = \sqrt{(1-\zeta)(1+\zeta)}` and :math:`\sin(\beta\tau)/\beta`, which
  stays accurate as :math:`\zeta \to 1^-` (no division of a difference by a small number);
* critically damped and overdamped: the two real modes :math:`e^{-s\tau}`, :math:`e^{-f\tau}` with
  :math:`f = \zeta + \rho`, :math:`s = 1/f`, :math:`\rho = \sqrt{\zeta^2-1}`, and
  :math:`\sinh(\rho\tau)/\rho` written as :math:`\tau\,\mathrm{exprel}(-2\rho\tau)` times the slow
  mode: no overflow of :math:`\cosh` for large :math:`\zeta\tau`, no loss as :math:`\zeta\to1^+`;
* for :math:`\zeta \ge 2` the doublet, step and ramp responses use the modal (divided
  difference) forms, which avoid the cancellation between terms of size :math:`\zeta`;
* the step and ramp responses use their Taylor series while the fastest mode has
  moved less than :math:`2` (:math:`\max|\lambda|\,\tau < 2`), where the closed forms cancel.

See ``docs/numerics.md`` for the error study against 50-digit mpmath.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import special

from . import _validation as _v
from ._result import Result

__all__ = [
    "transition_matrix",
    "free_response",
    "impulse_response",
    "step_response",
    "ramp_response",
    "doublet_response",
    "pulse_response",
    "shifted_steps_response",
    "zero_state_response",
    "total_response",
    "step_metrics",
    "StepMetrics",
]

# Below this value of (fastest modal rate) x tau the step and ramp responses are summed
# from their Taylor series; 34 terms reach 1e-17 relative at the threshold.
_SERIES_LIMIT = 2.0
_SERIES_TERMS = 34
# From this damping ratio on, the doublet, step and ramp use the modal forms.
_MODAL_ZETA = 2.0


# ----------------------------------------------------------------------------------------
# dimensionless kernels
# ----------------------------------------------------------------------------------------


def _phi2(z: np.ndarray) -> np.ndarray:
    """phi_2(z) = (e^z - 1 - z) / z**2, accurate for every real z."""
    z = np.asarray(z, dtype=float)
    out = np.empty_like(z)
    small = np.abs(z) < 0.5
    zs = z[small]
    term = np.full_like(zs, 0.5)
    acc = term.copy()
    for j in range(1, 20):  # sum z^j / (j + 2)!
        term = term * zs / (j + 2)
        acc += term
    out[small] = acc
    zl = z[~small]
    with np.errstate(over="ignore", invalid="ignore"):
        # (e^z - 1)/z - 1, over z: no z**2 to overflow, and the limit 0 at z = -inf
        out[~small] = (np.expm1(zl) / zl - 1.0) / zl
    return out


def _series(zeta: np.ndarray, tau: np.ndarray, order: int, normalized: bool = False
            ) -> np.ndarray:
    """Taylor series of the dimensionless step (order 0) or ramp (order 1) response.

    Solves y'' + 2 zeta y' + y = tau**order / order!, y(0) = y'(0) = 0, term by term:
    a_{k+1} = -(2 zeta k a_k + a_{k-1}) / ((k + 1) k). ``normalized``: the series divided by
    tau**(order + 2) (the recurrence is the same), which does not underflow for tiny tau.
    """
    k0 = order + 2
    prev = np.zeros_like(tau)
    cur = (np.ones_like(tau) if normalized else tau**k0) / special.factorial(k0)
    total = cur.copy()
    for k in range(k0, k0 + _SERIES_TERMS):
        nxt = -(2.0 * zeta * k * cur * tau + prev * tau * tau) / ((k + 1) * k)
        total += nxt
        prev, cur = cur, nxt
    return total


class _Kernel:
    """Dimensionless building blocks of the second-order responses at (zeta, tau).

    ``p = e^{-zeta tau} C(tau)`` and ``q = e^{-zeta tau} S(tau)``, with C, S = cos, sin/beta
    (underdamped) or cosh, sinh/rho (overdamped), so that
    ``e^{At} = [[p + zeta q, q / wn], [-wn q, p - zeta q]]``.
    All arrays are 1-D and of one length.
    """

    def __init__(self, zeta: np.ndarray, tau: np.ndarray):
        self.zeta, self.tau = zeta, tau
        self.p = np.empty_like(tau)
        self.q = np.empty_like(tau)
        self.under = zeta < 1.0
        self.over = ~self.under
        u, o = self.under, self.over
        # fastest modal rate |lambda| / wn: 1 when underdamped, zeta + rho otherwise
        self.fast = np.ones_like(tau)
        with np.errstate(over="ignore", under="ignore", invalid="ignore"):
            if u.any():
                zu, tu = zeta[u], tau[u]
                beta = np.sqrt((1.0 - zu) * (1.0 + zu))  # Eq. 2.22b, omega_d / omega_n
                env = np.exp(-zu * tu)
                self.p[u] = env * np.cos(beta * tu)
                self.q[u] = env * np.sin(beta * tu) / beta
            if o.any():
                zo, to = zeta[o], tau[o]
                rho = np.sqrt(zo - 1.0) * np.sqrt(zo + 1.0)  # r of Eq. 2.25
                fast = zo + rho
                slow = 1.0 / fast  # = zeta - rho, without the cancellation
                e1 = np.exp(-slow * to)
                e2 = np.exp(-fast * to)
                self.p[o] = 0.5 * (e1 + e2)  # e^{-zeta tau} cosh(rho tau)
                self.q[o] = e1 * to * special.exprel(-2.0 * rho * to)  # e^{-zeta tau} sinh/rho
                self.fast[o] = fast
                self._rho, self._fastv, self._slow, self._e1, self._e2 = rho, fast, slow, e1, e2
        late = ~np.isfinite(tau)  # a damped response long decayed (see _phase)
        if late.any():
            self.p[late] = 0.0
            self.q[late] = 0.0
        self.modal = zeta >= _MODAL_ZETA  # subset of `over`
        self._modal_in_over = self.modal[o]

    def _modal_parts(self):
        m = self._modal_in_over
        return (self._rho[m], self._fastv[m], self._slow[m], self._e1[m], self._e2[m],
                self.tau[self.modal])

    def phi11(self) -> np.ndarray:
        return self.p + self.zeta * self.q

    def phi22(self) -> np.ndarray:
        """[e^{At}]_22, the doublet response (Eq. 2.76a corrected)."""
        out = self.p - self.zeta * self.q
        if self.modal.any():
            rho, fast, slow, e1, e2, _ = self._modal_parts()
            out[self.modal] = (fast * e2 - slow * e1) / (2.0 * rho)
        return out

    def step(self) -> np.ndarray:
        """wn**2 times the unit step response (Eq. 2.79 and its limits)."""
        out = 1.0 - self.phi11()
        if self.modal.any():
            rho, fast, slow, _, _, tm = self._modal_parts()
            out[self.modal] = tm * (special.exprel(-slow * tm) - special.exprel(-fast * tm)) / (
                2.0 * rho
            )
        self._apply_series(out, 0)
        return out

    def ramp(self) -> np.ndarray:
        """wn**3 times the unit ramp response (Eqs. 2.81, 2.82 corrected, 2.83a)."""
        z = self.zeta
        with np.errstate(over="ignore", invalid="ignore"):  # the modal rows are replaced below
            out = self.tau - 2.0 * z + 2.0 * z * self.p + (2.0 * z * z - 1.0) * self.q
        if self.modal.any():
            rho, fast, slow, _, _, tm = self._modal_parts()
            with np.errstate(over="ignore"):  # fast tm = inf: phi_2 takes its limit 0
                a, b = _phi2(-slow * tm), _phi2(-fast * tm)
            out[self.modal] = (tm / (2.0 * rho)) * (tm * (a - b))  # t/(2 rho) <= t: no overflow
        self._apply_series(out, 1)
        return out

    def _apply_series(self, out: np.ndarray, order: int) -> None:
        near = np.abs(self.fast * self.tau) < _SERIES_LIMIT
        if near.any():
            out[near] = _series(self.zeta[near], self.tau[near], order)


def _second_order_args(natural_frequency, damping_ratio, t):
    wn = _v.positive(natural_frequency, "natural_frequency")
    zeta = _v.nonnegative(damping_ratio, "damping_ratio")
    t = _v.real(t, "t")
    return wn, zeta, t


def _causal(kind: str, natural_frequency, damping_ratio, t):
    """Evaluate one dimensionless unit response, scaled and causal."""
    wn0, zeta0, t0 = _second_order_args(natural_frequency, damping_ratio, t)
    wn, zeta, t = _v.broadcast(natural_frequency=wn0, damping_ratio=zeta0, t=t0)
    shape = t.shape
    wn, zeta, t = wn.ravel(), zeta.ravel(), t.ravel()
    out = np.zeros(t.shape)
    on = t >= 0.0
    if on.any():
        w, z, tt = wn[on], zeta[on], t[on]
        tau = _phase(w, z, tt)
        k = _Kernel(z, tau)
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            if kind == "impulse":
                res = k.q / w
            elif kind == "step":
                res = k.step() / w / w
            elif kind == "ramp":
                res = k.ramp() / w / w / w
            else:  # doublet
                res = k.phi22()
        if kind in ("step", "ramp"):
            # small tau: t^2 (t^3) times the normalised series, which cannot underflow when
            # wn is tiny; long after the start of a damped response: the limits
            with np.errstate(over="ignore"):
                small = np.abs(k.fast * tau) < _SERIES_LIMIT
            if small.any():
                order = 0 if kind == "step" else 1
                ts = tt[small]
                with np.errstate(over="ignore"):  # t^2 (t^3) times it, as t (t (t s))
                    ser = ts * _series(z[small], tau[small], order, normalized=True)
                    res[small] = ts * (ts * ser) if order else ts * ser
            # the slowest decay rate over wn (zeta, or 1/(zeta + rho) = zeta - rho); past
            # e^-1000 the transient is below every float
            with np.errstate(over="ignore", under="ignore", invalid="ignore"):
                rate = np.where(z < 1.0, z, 1.0 / k.fast)
                late = ~np.isfinite(tau) | (rate * tau > 1000.0)
            if late.any():
                wl = w[late]
                with np.errstate(over="ignore", under="ignore", invalid="ignore"):
                    # the ramp's limit t/wn^2 - 2 zeta/wn^3 as (wn t - 2 zeta)/wn^3: one
                    # overflow (refused below), never inf - inf
                    res[late] = (1.0 / wl / wl if kind == "step" else
                                 (tt[late] * wl - 2.0 * z[late]) / wl / wl / wl)
        out[on] = res
    _v.refuse_out_of_range(~np.isfinite(out), f"the unit {kind} response",
                           natural_frequency=wn, damping_ratio=zeta, t=t)
    return _v.finish(out.reshape(shape), wn0, zeta0, t0)


def _phase(wn, zeta, t):
    """wn t, refusing an undamped response whose phase overflows (a damped one has decayed
    there: the kernels take their limits)."""
    with np.errstate(over="ignore"):
        tau = wn * t
    bad = ~np.isfinite(tau) & (zeta == 0)
    if bad.any():
        i = int(np.argmax(bad))
        raise ValueError(f"natural_frequency * t overflows for an undamped system "
                         f"(natural_frequency {float(wn[i])!r}, t {float(t[i])!r}): its phase "
                         "is not representable")
    return tau


# ----------------------------------------------------------------------------------------
# second order: matrix exponential, zero-input response, unit responses
# ----------------------------------------------------------------------------------------


def transition_matrix(natural_frequency, damping_ratio, t) -> np.ndarray:
    r"""Matrix exponential :math:`e^{\mathbf A t}` of the second-order system.

    Parameters
    ----------
    natural_frequency : array_like
        Undamped natural frequency :math:`\omega_n`, > 0 [rad/s]
    damping_ratio : array_like
        Damping ratio :math:`\zeta`, >= 0 [-]
    t : array_like
        Time; any real value (:math:`e^{\mathbf At}` is defined for negative t too) [s]

    Returns
    -------
    numpy.ndarray
        Shape ``(..., 2, 2)``, where ``...`` is the broadcast shape of the inputs.
        Entry ``[..., 0, 1]`` is in [s], entry ``[..., 1, 0]`` in [1/s]

    Notes
    -----
    With :math:`\omega_d = \omega_n\sqrt{1-\zeta^2}` (Eq. 2.22b), for :math:`\zeta < 1`
    (Eq. 2.22a; Eq. 2.13 when :math:`\zeta = 0`)

    .. math::
        e^{\mathbf At} = \frac{e^{-\zeta\omega_n t}}{\sqrt{1-\zeta^2}}
        \begin{bmatrix} \sqrt{1-\zeta^2}\cos\omega_d t + \zeta\sin\omega_d t &
        \sin(\omega_d t)/\omega_n \\ -\omega_n\sin\omega_d t &
        \sqrt{1-\zeta^2}\cos\omega_d t - \zeta\sin\omega_d t \end{bmatrix},

    for :math:`\zeta = 1` (Eq. 2.24a)
    :math:`e^{\mathbf At} = e^{-\omega_n t}[[1+\omega_n t, t], [-\omega_n^2 t, 1-\omega_n t]]`,
    and for :math:`\zeta > 1` (Eq. 2.25a) the same as 2.22a with :math:`\cos, \sin` replaced by
    :math:`\cosh, \sinh` of :math:`r\omega_n t` and :math:`\sqrt{1-\zeta^2}` by
    :math:`r = \sqrt{\zeta^2-1}`. The evaluation avoids the cancellations of these forms
    (see the module notes).

    References
    ----------
    J. Angeles, *Dynamic Response of Linear Mechanical Systems*, Springer, 2011,
    Eqs. 2.13, 2.21, 2.22a,b, 2.24a, 2.25a.

    Examples
    --------
    >>> from mechlti import sdof
    >>> sdof.transition_matrix(2.0, 0.5, 1.0).round(6)
    array([[ 0.150574,  0.20964 ],
           [-0.838559, -0.268705]])
    """
    wn0, zeta0, t0 = _second_order_args(natural_frequency, damping_ratio, t)
    wn, zeta, t = _v.broadcast(natural_frequency=wn0, damping_ratio=zeta0, t=t0)
    shape = t.shape
    wn, zeta, t = wn.ravel(), zeta.ravel(), t.ravel()
    out = np.empty(t.shape + (2, 2))
    with np.errstate(over="ignore", invalid="ignore"):  # t < 0 grows: checked below
        k = _Kernel(zeta, _phase(wn, zeta, t))
        out[:, 0, 0] = k.phi11()  # Eqs. 2.22a, 2.24a, 2.25a
        out[:, 0, 1] = k.q / wn
        out[:, 1, 0] = -wn * k.q
        out[:, 1, 1] = k.phi22()
    _v.refuse_out_of_range(~np.all(np.isfinite(out), axis=(1, 2)),
                           "the transition matrix e^(A t) (it grows for t < 0)",
                           natural_frequency=wn, damping_ratio=zeta, t=t)
    return out.reshape(shape + (2, 2))


def free_response(natural_frequency, damping_ratio, t, x0, v0, *, derivative: int = 0):
    r"""Zero-input (free) response :math:`x(t)` from :math:`x(0) = x_0`, :math:`\dot x(0) = v_0`.

    Parameters
    ----------
    natural_frequency : array_like
        Undamped natural frequency, > 0 [rad/s]
    damping_ratio : array_like
        Damping ratio, >= 0 [-]
    t : array_like
        Time; the response is zero for t < 0 [s]
    x0 : array_like
        Initial displacement [m]
    v0 : array_like
        Initial velocity [m/s]
    derivative : {0, 1}, optional
        0 for the displacement [m], 1 for the velocity [m/s]

    Returns
    -------
    float or numpy.ndarray
        Displacement [m] or velocity [m/s], of the broadcast shape of the inputs.

    Notes
    -----
    :math:`[x, \dot x]^T = e^{\mathbf At}[x_0, v_0]^T\,u(t)` (Eq. 2.21), i.e. Eqs. 2.13,
    2.23a,b, 2.24b,c and 2.25b,c. See :func:`transition_matrix`.

    References
    ----------
    Angeles (2011), Eqs. 2.13, 2.21, 2.23, 2.24, 2.25.

    Examples
    --------
    Undamped oscillator started with unit displacement, a quarter period later:

    >>> import numpy as np
    >>> round(free_response(2 * np.pi, 0.0, 0.25, 1.0, 0.0), 12)
    0.0
    """
    derivative = _check_derivative(derivative)
    wn0, zeta0, t0 = _second_order_args(natural_frequency, damping_ratio, t)
    x00 = _v.real(x0, "x0")
    v00 = _v.real(v0, "v0")
    wn, zeta, t, x0a, v0a = _v.broadcast(
        natural_frequency=wn0, damping_ratio=zeta0, t=t0, x0=x00, v0=v00
    )
    shape = t.shape
    wn, zeta, t, x0a, v0a = (a.ravel() for a in (wn, zeta, t, x0a, v0a))
    out = np.zeros(t.shape)
    on = t >= 0.0
    if on.any():
        w = wn[on]
        k = _Kernel(zeta[on], _phase(w, zeta[on], t[on]))
        if derivative == 0:
            out[on] = k.phi11() * x0a[on] + k.q / w * v0a[on]  # Eq. 2.23a
        else:
            out[on] = -w * k.q * x0a[on] + k.phi22() * v0a[on]  # Eq. 2.23b
    return _v.finish(out.reshape(shape), wn0, zeta0, t0, x00, v00)


def impulse_response(natural_frequency, damping_ratio, t):
    r"""Unit impulse response of :math:`1/(s^2 + 2\zeta\omega_n s + \omega_n^2)`.

    Parameters
    ----------
    natural_frequency : array_like
        Undamped natural frequency, > 0 [rad/s]
    damping_ratio : array_like
        Damping ratio, >= 0 [-]
    t : array_like
        Time [s]

    Returns
    -------
    float or numpy.ndarray
        Displacement per unit impulse of force per unit mass [s], zero for t < 0.

    Notes
    -----
    :math:`g_I = \sin(\omega_n t)/\omega_n` (Eq. 2.42f),
    :math:`j_I = e^{-\zeta\omega_n t}\sin(\omega_d t)/\omega_d` (Eq. 2.42i),
    :math:`k_I = t e^{-\omega_n t}` (kernel of Eq. 2.57) and
    :math:`l_I = e^{-\zeta\omega_n t}\sinh(r\omega_n t)/(r\omega_n)` (kernel of Eq. 2.92a),
    all times :math:`u(t)`; equal to :math:`[e^{\mathbf At}]_{12}` (Eq. 2.97).

    The book's Eq. 2.58 prints the overdamped kernel with :math:`\sqrt{1-\zeta^2}` and
    without the factor :math:`1/\omega_n`; the form above (the book's own Eq. 2.92a) is
    the correct one.

    References
    ----------
    Angeles (2011), Eqs. 2.42f, 2.42i, 2.57, 2.58 (corrected), 2.92a, 2.97.

    Examples
    --------
    >>> round(impulse_response(2.0, 0.5, 1.0), 10)
    0.2096398148
    """
    return _causal("impulse", natural_frequency, damping_ratio, t)


def step_response(natural_frequency, damping_ratio, t):
    r"""Unit step response of :math:`1/(s^2 + 2\zeta\omega_n s + \omega_n^2)`.

    Parameters
    ----------
    natural_frequency : array_like
        Undamped natural frequency, > 0 [rad/s]
    damping_ratio : array_like
        Damping ratio, >= 0 [-]
    t : array_like
        Time [s]

    Returns
    -------
    float or numpy.ndarray
        Displacement per unit step of force per unit mass [s²]; tends to
        :math:`1/\omega_n^2`; zero for t < 0.

    Notes
    -----
    :math:`g_S = (1-\cos\omega_n t)/\omega_n^2` (Eq. 2.69) and
    :math:`j_S = \omega_n^{-2}[1 - e^{-\zeta\omega_n t}(\cos\omega_d t +
    \zeta\sin(\omega_d t)/\sqrt{1-\zeta^2})]` (Eq. 2.79); the critically damped and
    overdamped cases (book exercises) are
    :math:`k_S = \omega_n^{-2}[1 - e^{-\omega_n t}(1+\omega_n t)]` and
    :math:`l_S = \omega_n^{-2}[1 - e^{-\zeta\omega_n t}(\cosh r\omega_n t +
    \zeta\sinh(r\omega_n t)/r)]`.

    References
    ----------
    Angeles (2011), Eqs. 2.60 (by analogy), 2.69, 2.78, 2.79.

    Examples
    --------
    >>> round(step_response(2.0, 0.5, 1.0), 10)
    0.2123564087
    """
    return _causal("step", natural_frequency, damping_ratio, t)


def ramp_response(natural_frequency, damping_ratio, t):
    r"""Unit ramp response of :math:`1/(s^2 + 2\zeta\omega_n s + \omega_n^2)`.

    Parameters
    ----------
    natural_frequency : array_like
        Undamped natural frequency, > 0 [rad/s]
    damping_ratio : array_like
        Damping ratio, >= 0 [-]
    t : array_like
        Time [s]

    Returns
    -------
    float or numpy.ndarray
        Displacement per unit ramp of force per unit mass [s³]; zero for t < 0.

    Notes
    -----
    :math:`g_R = \omega_n^{-2}[t - \sin(\omega_n t)/\omega_n]` (Eq. 2.71),

    .. math::
        j_R = \frac{t}{\omega_n^2} - \frac{2\zeta}{\omega_n^3} + \frac{e^{-\zeta\omega_n t}}
        {\omega_n^3}\Big(2\zeta\cos\omega_d t + \frac{2\zeta^2-1}{\sqrt{1-\zeta^2}}
        \sin\omega_d t\Big)\quad\text{(Eq. 2.81)},

    :math:`l_R` the same with cosh, sinh and :math:`\rho = \sqrt{\zeta^2-1}` (Eq. 2.83a), and
    the critically damped

    .. math:: k_R = \frac{1 + e^{-\omega_n t}}{\omega_n^2}\,t -
              \frac{2}{\omega_n^3}(1 - e^{-\omega_n t}).

    **Book erratum (Eq. 2.82).** The book prints :math:`(1 - e^{-\omega_n t})` in the first
    term, which gives :math:`\dot x(0^+) \ne 0` and is not the :math:`\zeta\to1` limit of
    2.81; the form above is.

    References
    ----------
    Angeles (2011), Eqs. 2.71, 2.81, 2.82 (corrected), 2.83a,b.

    Examples
    --------
    >>> round(ramp_response(2.0, 1.0, 1.0), 10)
    0.0676676416
    """
    return _causal("ramp", natural_frequency, damping_ratio, t)


def doublet_response(natural_frequency, damping_ratio, t):
    r"""Unit doublet response of :math:`1/(s^2 + 2\zeta\omega_n s + \omega_n^2)`.

    Parameters
    ----------
    natural_frequency : array_like
        Undamped natural frequency, > 0 [rad/s]
    damping_ratio : array_like
        Damping ratio, >= 0 [-]
    t : array_like
        Time; the value at t = 0 is the :math:`0^+` value, 1 [s]

    Returns
    -------
    float or numpy.ndarray
        Displacement per unit doublet of force per unit mass [-]; zero for t < 0.

    Notes
    -----
    The doublet response is the derivative of the impulse response and equals
    :math:`[e^{\mathbf At}]_{22}`:
    :math:`g_D = \cos(\omega_n t)` (Eq. 2.65b) and

    .. math:: j_D = e^{-\zeta\omega_n t}\Big(\cos\omega_d t -
              \frac{\zeta}{\sqrt{1-\zeta^2}}\sin\omega_d t\Big),

    :math:`k_D = e^{-\omega_n t}(1-\omega_n t)`,
    :math:`l_D = e^{-\zeta\omega_n t}[\cosh r\omega_n t - \zeta\sinh(r\omega_n t)/r]`.

    **Book erratum (Eq. 2.76a).** The book prints a plus sign before the sine term, which
    is :math:`[e^{\mathbf At}]_{11}`, the free response to :math:`x_0 = 1`. It rests on the
    claim :math:`\dot x(0^+) = 0`; integrating Eq. 2.73 over :math:`[0^-, 0^+]` gives
    :math:`\dot x(0^+) = -2\zeta\omega_n` instead, and the minus sign follows.

    References
    ----------
    Angeles (2011), Eqs. 2.65b, 2.72 to 2.76 (2.76a corrected).

    Examples
    --------
    >>> round(doublet_response(2.0, 0.5, 1.0), 10)
    -0.2687052645
    """
    return _causal("doublet", natural_frequency, damping_ratio, t)


def pulse_response(natural_frequency, damping_ratio, t, duration, height=1.0):
    r"""Response to a rectangular pulse :math:`f = F[u(t) - u(t - T)]`.

    Parameters
    ----------
    natural_frequency : array_like
        Undamped natural frequency, > 0 [rad/s]
    damping_ratio : array_like
        Damping ratio, >= 0 [-]
    t : array_like
        Time [s]
    duration : array_like
        Pulse duration T, > 0 [s]
    height : array_like, optional
        Pulse height F, as force per unit mass [m/s²]

    Returns
    -------
    float or numpy.ndarray
        Displacement [m]

    Notes
    -----
    :math:`x = F[j_S(t) - j_S(t-T)]` (Ex. 2.5.1). After the pulse the difference is
    evaluated as the free response from the state reached at T,
    :math:`x = F[e^{\mathbf A(t-T)}[j_S(T), j_I(T)]^T]_1`, which is the same quantity
    without the cancellation of two nearly equal step responses.

    References
    ----------
    Angeles (2011), Eq. 2.84 and Ex. 2.5.1 (flexible thruster testbed).

    Examples
    --------
    >>> round(pulse_response(2.0, 0.5, 0.2, 0.3), 10) == round(step_response(2.0, 0.5, 0.2), 10)
    True
    """
    wn0, zeta0, t0 = _second_order_args(natural_frequency, damping_ratio, t)
    T0 = _v.positive(duration, "duration")
    F0 = _v.real(height, "height")
    wn, zeta, t, T, F = _v.broadcast(
        natural_frequency=wn0, damping_ratio=zeta0, t=t0, duration=T0, height=F0
    )
    during = step_response(wn, zeta, np.minimum(t, T))  # equals j_S(t) for t <= T
    after = t > T
    out = during
    if np.any(after):
        # state at T: [j_S(T), j_I(T)]; propagate it freely to t
        xa = free_response(wn, zeta, t - T, step_response(wn, zeta, T), impulse_response(wn, zeta, T))
        out = np.where(after, xa, during)
    return _v.finish(F * out, wn0, zeta0, t0, T0, F0)


def shifted_steps_response(natural_frequency, damping_ratio, t, step_times, step_heights):
    r"""Response to a sum of shifted steps :math:`f = \sum_i F_i\,u(t - t_i)`.

    Parameters
    ----------
    natural_frequency : float
        Undamped natural frequency, > 0 [rad/s]
    damping_ratio : float
        Damping ratio, >= 0 [-]
    t : array_like
        Time [s]
    step_times : array_like
        1-D switching times :math:`t_i` [s]
    step_heights : array_like
        1-D step heights :math:`F_i` (force per unit mass), as long as ``step_times`` [m/s²]

    Returns
    -------
    float or numpy.ndarray
        Displacement [m], of the shape of ``t``.

    Notes
    -----
    Superposition, time invariance and linear homogeneity (Section 2.5.4):
    :math:`x(t) = \sum_i F_i\,j_S(t - t_i)`. A piecewise-constant input with levels
    :math:`c_k` on :math:`[t_k, t_{k+1})` has :math:`F_k = c_k - c_{k-1}`. When the heights sum to
    zero the late response is a difference of nearly equal terms, accurate to about
    :math:`10^{-16}\,\sum|F_i|/\omega_n^2` in absolute terms; :func:`pulse_response` avoids
    that for a single pulse.

    References
    ----------
    Angeles (2011), Section 2.5.4, Eq. 2.84 and Ex. 2.5.1.

    Examples
    --------
    >>> x = shifted_steps_response(2.0, 0.1, [0.5, 1.0], [0.0, 0.3], [1.0, -1.0])
    >>> bool(abs(x[0] - pulse_response(2.0, 0.1, 0.5, 0.3)) < 1e-15)
    True
    """
    wn = _v.scalar(natural_frequency, "natural_frequency", _v.positive)
    zeta = _v.scalar(damping_ratio, "damping_ratio", _v.nonnegative)
    t0 = _v.real(t, "t")
    times = _v.real(step_times, "step_times")
    heights = _v.real(step_heights, "step_heights")
    if times.ndim != 1 or heights.shape != times.shape:
        raise ValueError(
            "step_times and step_heights must be 1-D and of one length; got shapes "
            f"{times.shape} and {heights.shape}"
        )
    shifted = t0[..., np.newaxis] - times
    out = step_response(wn, zeta, shifted) @ heights if times.size else np.zeros(t0.shape)
    return _v.finish(np.asarray(out), t0)


# ----------------------------------------------------------------------------------------
# convolution: zero-state and total responses
# ----------------------------------------------------------------------------------------


def _check_derivative(derivative) -> int:
    if isinstance(derivative, bool) or derivative not in (0, 1):
        raise ValueError(f"derivative must be 0 (displacement) or 1 (velocity); got {derivative!r}")
    return int(derivative)


def _sampled_input(t, f, name_f="f"):
    t = _v.real(t, "t")
    f = _v.real(f, name_f)
    if t.ndim != 1 or t.size < 2:
        raise ValueError(f"t must be a 1-D array of at least 2 times for a sampled input; "
                         f"got shape {t.shape}")
    if f.shape != t.shape:
        raise ValueError(f"{name_f} must have one sample per time in t: expected shape "
                         f"{t.shape}, got {f.shape}")
    if t[0] != 0.0:
        raise ValueError("t must start at 0 for a sampled input (the state is given at t = 0); "
                         f"got t[0] = {float(t[0])!r}")
    h = np.diff(t)
    if np.any(h <= 0):
        i = int(np.argmax(h <= 0))
        raise ValueError(f"t must be strictly increasing; got t[{i}] = {float(t[i])!r} "
                         f"and t[{i + 1}] = {float(t[i + 1])!r}")
    return t, f, h


def _foh_recursion(phi, gamma, lam, f, h, z0):
    """States of z' = A z + b f at the samples, f linear between samples (exact).

    z[k+1] = Phi(h_k) z[k] + Gamma(h_k) f[k] + Lambda(h_k) (f[k+1] - f[k]) / h_k, where
    Gamma = int_0^h e^{As} b ds (the state of the step response at h) and
    Lambda = int_0^h e^{As} b (h - s) ds (the state of the ramp response at h).
    ``phi`` is (N-1, n, n), ``gamma`` and ``lam`` (N-1, n); n is 1 or 2.
    """
    n = len(z0)
    slope = np.diff(f) / h
    forcing = gamma * f[:-1, None] + lam * slope[:, None]  # (N-1, n)
    z = np.empty((f.size, n))
    z[0] = z0
    if n == 1:
        a = phi[:, 0, 0].tolist()
        g = forcing[:, 0].tolist()
        x = float(z0[0])
        out = [x]
        for ak, gk in zip(a, g, strict=True):
            x = ak * x + gk
            out.append(x)
        z[:, 0] = out
        return z
    p11, p12 = phi[:, 0, 0].tolist(), phi[:, 0, 1].tolist()
    p21, p22 = phi[:, 1, 0].tolist(), phi[:, 1, 1].tolist()
    g1, g2 = forcing[:, 0].tolist(), forcing[:, 1].tolist()
    x, v = float(z0[0]), float(z0[1])
    xs, vs = [x], [v]
    for a11, a12, a21, a22, b1, b2 in zip(p11, p12, p21, p22, g1, g2, strict=True):
        x, v = a11 * x + a12 * v + b1, a21 * x + a22 * v + b2
        xs.append(x)
        vs.append(v)
    z[:, 0] = xs
    z[:, 1] = vs
    return z


def _second_order_steps(wn, zeta, h):
    """Phi, Gamma, Lambda of the FOH recursion for every step length in h."""
    phi = transition_matrix(wn, zeta, h)
    js, ji, jr = step_response(wn, zeta, h), impulse_response(wn, zeta, h), ramp_response(wn, zeta, h)
    gamma = np.stack([js, ji], axis=-1)
    lam = np.stack([jr, js], axis=-1)
    return phi, gamma, lam


def _quad_convolution(kernel, f, t, name="f"):
    """x(t) = int_0^t f(t - s) kernel(s) ds for each t (adaptive quadrature)."""
    from scipy import integrate

    def value(s):
        fs = float(f(s))
        if not np.isfinite(fs):
            raise ValueError(f"{name} must return finite values; got {fs!r} at t = {float(s)!r}")
        return fs

    out = np.zeros(t.shape)
    flat = out.reshape(-1)
    for i, ti in enumerate(t.reshape(-1)):
        if ti <= 0.0:
            continue
        flat[i], _ = integrate.quad(lambda s, ti=ti: value(ti - s) * kernel(s), 0.0, ti,
                                    epsabs=1e-14, epsrel=1e-12, limit=1000)
    return out


def zero_state_response(natural_frequency, damping_ratio, t, f, *, derivative: int = 0):
    r"""Zero-state (forced) response: the Duhamel convolution of the input with :math:`j_I`.

    Parameters
    ----------
    natural_frequency : float
        Undamped natural frequency, > 0 [rad/s]
    damping_ratio : float
        Damping ratio, >= 0 [-]
    t : array_like
        Times; for a sampled input 1-D, strictly increasing and starting at 0 [s]
    f : callable or array_like
        Force per unit mass, either a callable ``f(t)`` of one float, or one sample per
        time in ``t`` [m/s²]
    derivative : {0, 1}, optional
        0 for the displacement [m], 1 for the velocity [m/s]

    Returns
    -------
    float or numpy.ndarray
        Displacement [m] or velocity [m/s] at the times ``t``.

    Notes
    -----
    :math:`x(t) = \int_0^t f(t-\tau)\,j_I(\tau)\,d\tau` (Eqs. 2.49, 2.53, 2.55 to 2.58;
    the velocity uses :math:`j_D = \dot j_I`). Zero initial state at :math:`t = 0^-`.

    * Sampled ``f``: the input is the piecewise-linear interpolant of the samples (as in
      python-control's ``forced_response``), and the response at the samples is exact for
      it: :math:`\mathbf z_{k+1} = e^{\mathbf Ah}\mathbf z_k + \Gamma(h) f_k +
      \Lambda(h)(f_{k+1}-f_k)/h` with :math:`\Gamma = [j_S, j_I]^T(h)` and
      :math:`\Lambda = [j_R, j_S]^T(h)` from the closed forms (Eq. 2.99b over one step).
      A step discontinuity in the input is represented to within one sample.
    * Callable ``f``: adaptive quadrature of the convolution at each time (``scipy``'s
      ``quad``, relative tolerance 1e-12): accurate, but costs one quadrature per time.

    The book's Eq. 2.58 (overdamped kernel) is misprinted; the correct kernel is used
    (see :func:`impulse_response`).

    References
    ----------
    Angeles (2011), Eqs. 2.49 to 2.58, 2.98, 2.99b.

    Examples
    --------
    A constant input, sampled, gives the step response:

    >>> import numpy as np
    >>> t = np.linspace(0.0, 2.0, 5)
    >>> x = zero_state_response(2.0, 0.5, t, np.ones(5))
    >>> bool(np.allclose(x, step_response(2.0, 0.5, t), rtol=1e-13, atol=0))
    True
    """
    derivative = _check_derivative(derivative)
    wn = _v.scalar(natural_frequency, "natural_frequency", _v.positive)
    zeta = _v.scalar(damping_ratio, "damping_ratio", _v.nonnegative)
    if callable(f):
        t0 = _v.real(t, "t")
        kernel_kind = "impulse" if derivative == 0 else "doublet"

        def kernel(s):
            return _causal(kernel_kind, wn, zeta, s)

        return _v.finish(_quad_convolution(kernel, f, t0), t0)
    t, f, h = _sampled_input(t, f)
    z = _foh_recursion(*_second_order_steps(wn, zeta, h), f, h, np.zeros(2))
    return z[:, derivative]


def total_response(natural_frequency, damping_ratio, t, f, x0, v0, *, derivative: int = 0):
    r"""Total response: zero-input plus zero-state (Eq. 2.99).

    Parameters
    ----------
    natural_frequency : float
        Undamped natural frequency, > 0 [rad/s]
    damping_ratio : float
        Damping ratio, >= 0 [-]
    t : array_like
        Times; for a sampled input 1-D, strictly increasing and starting at 0 [s]
    f : callable or array_like
        Force per unit mass: a callable ``f(t)`` or one sample per time in ``t`` [m/s²]
    x0 : float
        Initial displacement at :math:`t = 0^-` [m]
    v0 : float
        Initial velocity at :math:`t = 0^-` [m/s]
    derivative : {0, 1}, optional
        0 for the displacement [m], 1 for the velocity [m/s]

    Returns
    -------
    float or numpy.ndarray
        Displacement [m] or velocity [m/s] at the times ``t``.

    Notes
    -----
    :math:`\mathbf z(t) = e^{\mathbf At}\mathbf z_0 + \int_0^t e^{\mathbf A(t-\tau)}\mathbf b
    f(\tau)\,d\tau` (Eq. 2.99b), i.e. Eqs. 2.88, 2.90, 2.91 and 2.92a for the four
    regimes. See :func:`zero_state_response` for how the input is treated.

    References
    ----------
    Angeles (2011), Section 2.6, Eqs. 2.87 to 2.99.

    Examples
    --------
    >>> import numpy as np
    >>> x = total_response(2.0, 0.2, 3.7, lambda s: np.sin(3 * s) + 0.5, 0.3, -1.2)
    >>> round(x, 7)
    0.2527647
    """
    derivative = _check_derivative(derivative)
    wn = _v.scalar(natural_frequency, "natural_frequency", _v.positive)
    zeta = _v.scalar(damping_ratio, "damping_ratio", _v.nonnegative)
    x0 = _v.scalar(x0, "x0")
    v0 = _v.scalar(v0, "v0")
    if callable(f):
        t0 = _v.real(t, "t")
        free = free_response(wn, zeta, t0, x0, v0, derivative=derivative)
        return free + zero_state_response(wn, zeta, t0, f, derivative=derivative)
    t, f, h = _sampled_input(t, f)
    z = _foh_recursion(*_second_order_steps(wn, zeta, h), f, h, np.array([x0, v0]))
    return z[:, derivative]


# ----------------------------------------------------------------------------------------
# step-response metrics
# ----------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class StepMetrics(Result):
    """Step-response figures of a second-order system, relative to the final value.

    Attributes
    ----------
    final_value : float
        Final value of the unit step response, :math:`1/\\omega_n^2` [s²]
    rise_time : float
        Time from 10 % to 90 % of the final value [s]
    peak_time : float
        Time of the first maximum, :math:`\\pi/\\omega_d`; ``inf`` when
        :math:`\\zeta \\ge 1` (no overshoot) [s]
    overshoot : float
        Peak overshoot, :math:`100\\,e^{-\\zeta\\pi/\\sqrt{1-\\zeta^2}}` [%]
    settling_time : float
        Time after which the response stays within ``settling_band`` of the final value;
        ``inf`` when undamped [s]
    settling_band : float
        The band used for ``settling_time``, as a fraction of the final value [-]
    """

    final_value: float
    rise_time: float
    peak_time: float
    overshoot: float
    settling_time: float
    settling_band: float

    _units = {"final_value": "s²", "rise_time": "s", "peak_time": "s", "overshoot": "%",
              "settling_time": "s"}


def step_metrics(natural_frequency, damping_ratio, *, settling_band: float = 0.02) -> StepMetrics:
    r"""Rise time, peak time, overshoot and settling time of the unit step response.

    Parameters
    ----------
    natural_frequency : float
        Undamped natural frequency, > 0 [rad/s]
    damping_ratio : float
        Damping ratio, >= 0 [-]
    settling_band : float, optional
        Settling band as a fraction of the final value, in (0, 1) [-]

    Returns
    -------
    StepMetrics

    Notes
    -----
    Peak time and overshoot are exact (:math:`t_p = \pi/\omega_d`,
    :math:`M_p = e^{-\zeta\pi/\sqrt{1-\zeta^2}}`); rise and settling times are roots of the
    closed-form step response (Eq. 2.79 and its limits) found by bracketing and Brent's
    method, so they are exact to rounding. The definitions match
    :func:`control.step_info` (10-90 % rise time, 2 % settling band by default).

    Examples
    --------
    >>> m = step_metrics(2 * 3.141592653589793, 0.1)
    >>> round(m.overshoot, 4), round(m.peak_time, 6)
    (72.9248, 0.502519)
    """
    from scipy import optimize

    wn = _v.scalar(natural_frequency, "natural_frequency", _v.positive)
    zeta = _v.scalar(damping_ratio, "damping_ratio", _v.nonnegative)
    band = _v.scalar(settling_band, "settling_band", _v.positive)
    if not band < 1:
        raise ValueError(f"settling_band must be in (0, 1); got {band!r}")

    def y(tau):  # normalised step response in dimensionless time
        return step_response(1.0, zeta, tau)

    if zeta < 1:
        beta = np.sqrt((1 - zeta) * (1 + zeta))
        tau_peak = np.pi / beta
        overshoot = 100.0 * float(np.exp(-zeta * np.pi / beta))
    else:
        tau_peak = np.inf
        overshoot = 0.0

    def crossing(level, hi):
        # first time y reaches level; y increases monotonically up to the first peak
        while y(hi) < level:
            hi *= 2.0
        return optimize.brentq(lambda s: y(s) - level, 0.0, hi, xtol=1e-15, rtol=1e-15)

    hi0 = tau_peak if np.isfinite(tau_peak) else 1.0
    rise = crossing(0.9, hi0) - crossing(0.1, hi0)

    if zeta == 0.0:
        settle = np.inf
    elif zeta < 1:
        # |1 - y| <= e^{-zeta tau} / beta, so the response has settled by tau_env
        tau_env = max(np.log(1.0 / (band * beta)) / zeta, 0.0)
        grid = np.linspace(0.0, tau_env, 64 * int(np.ceil(tau_env / np.pi)) + 2)
        outside = np.abs(y(grid) - 1.0) > band
        if not outside.any():
            settle = 0.0
        else:
            i = int(np.flatnonzero(outside)[-1])
            lo, hi = grid[i], grid[min(i + 1, grid.size - 1)]
            sign = np.sign(y(lo) - 1.0)
            settle = optimize.brentq(lambda s: y(s) - 1.0 - sign * band, lo, hi,
                                     xtol=1e-15, rtol=1e-15)
    else:
        settle = crossing(1.0 - band, 1.0)
    return StepMetrics(
        final_value=1.0 / wn**2,
        rise_time=float(rise) / wn,
        peak_time=float(tau_peak) / wn,
        overshoot=overshoot,
        settling_time=float(settle) / wn,
        settling_band=band,
    )
