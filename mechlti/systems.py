r"""First- and second-order mechanical systems as thin holders of their parameters.

The mathematics lives in :mod:`mechlti.sdof`; these classes hold the physical
parameters, convert them to python-control objects with named signals, and call the
closed forms with the right scaling. python-control is imported only when a method
needs it, so that ``import mechlti`` stays light.

**Signal names.** Every state-space model mechlti builds from mechanical parameters
(:meth:`SecondOrderSystem.ss`, :meth:`MultiDofSystem.ss`, and
:meth:`mechlti.lagrange.LinearModel.ss`, which goes through :class:`MultiDofSystem`) names
its signals by one rule: for each coordinate ``q`` the states are ``q`` and ``q_dot``, and
the outputs ``q`` (displacement), ``q_dot`` (velocity) and ``q_ddot`` (acceleration). The
coordinate of a :class:`SecondOrderSystem` is ``x``; those of a :class:`MultiDofSystem` are
``x1 .. xn`` unless named; a linear model's are its coordinates' names. Inputs are ``F``
(``f`` for the normalised input), ``F1 .. Fm``, or the names given.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal, get_args

import numpy as np

from . import _validation as _v
from . import damping, first_order, modal, sdof
from ._constants import G
from ._result import Result
from .damping import Regime

__all__ = ["SecondOrderSystem", "FirstOrderSystem", "MultiDofSystem", "SystemSummary",
           "ForceStepMetrics", "Output", "Regime", "second_order_state_matrices"]

#: The outputs a state-space model can have, one per coordinate each.
Output = Literal["displacement", "velocity", "acceleration"]

_SUFFIX = {"displacement": "", "velocity": "_dot", "acceleration": "_ddot"}
_TINY = np.finfo(float).tiny


def _outputs(output) -> tuple[str, ...]:
    allowed = get_args(Output)
    if isinstance(output, str):
        names = (output,)
    elif np.iterable(output) and not isinstance(output, bytes):
        names = tuple(output)
    else:
        raise TypeError(f"output must be one of {allowed} or a sequence of them; got "
                        f"{type(output).__name__} {output!r}")
    if not names:
        raise ValueError(f"output must name at least one of {allowed}; got an empty sequence")
    for name in names:
        if name not in allowed:
            raise ValueError(f"output must be one of {allowed} or a sequence of them; got {name!r}")
    if len(set(names)) != len(names):
        raise ValueError(f"output must not repeat a signal; got {names!r}")
    return names


def _labels(coordinates, kinds) -> list[str]:
    """Output names by the one rule: ``q``, ``q_dot``, ``q_ddot`` per coordinate."""
    return [f"{q}{_SUFFIX[kind]}" for kind in kinds for q in coordinates]


def _names(value, name: str, count: int, default: list[str]) -> list[str]:
    """A list of ``count`` distinct signal names, or ``default``."""
    if value is None:
        return default
    if isinstance(value, str):
        value = [value]
    try:
        names = list(value)
    except TypeError:
        raise TypeError(f"{name} must be a sequence of {count} names; got "
                        f"{type(value).__name__}") from None
    if len(names) != count or not all(isinstance(n, str) and n for n in names):
        raise ValueError(f"{name} must be {count} non-empty strings; got {names!r}")
    if len(set(names)) != count:
        raise ValueError(f"{name} must not repeat a name; got {names!r}")
    return names


def second_order_state_matrices(mass, damping, stiffness, input_matrix):
    r"""(A, B) of :math:`\mathbf M\ddot{\mathbf q} + \mathbf C\dot{\mathbf q} + \mathbf K\mathbf q
    = \mathbf E\mathbf u` in the state :math:`[\mathbf q, \dot{\mathbf q}]`.

    The one builder of mechlti's second-order state-space models: M is factored once by
    Cholesky (it must be symmetric positive definite), never inverted. No validation: the
    callers (:class:`MultiDofSystem`) check the matrices.
    """
    from scipy import linalg

    n = mass.shape[0]
    cho = linalg.cho_factor(mass)
    rhs = linalg.cho_solve(cho, np.hstack([stiffness, damping, input_matrix]))
    A = np.zeros((2 * n, 2 * n))
    A[:n, n:] = np.eye(n)
    A[n:, :n] = -rhs[:, :n]
    A[n:, n:] = -rhs[:, n:2 * n]
    B = np.zeros((2 * n, input_matrix.shape[1]))
    B[n:] = rhs[:, 2 * n:]
    return A, B


def _siso_polynomials(system, what: str):
    """Numerator and denominator of a continuous SISO python-control system."""
    import control as ct

    if not isinstance(system, (ct.StateSpace, ct.TransferFunction)):
        raise TypeError(
            f"system must be a control.StateSpace or control.TransferFunction; "
            f"got {type(system).__name__}"
        )
    if system.ninputs != 1 or system.noutputs != 1:
        raise ValueError(
            f"system must be single-input single-output; got {system.ninputs} inputs and "
            f"{system.noutputs} outputs"
        )
    if not system.isctime(strict=True):
        raise ValueError(f"system must be continuous-time; got dt = {system.dt!r}")
    tf = system if isinstance(system, ct.TransferFunction) else ct.ss2tf(system)
    num = np.atleast_1d(np.asarray(tf.num[0][0], dtype=float))
    den = np.atleast_1d(np.asarray(tf.den[0][0], dtype=float))
    scale = max(np.max(np.abs(num)), np.max(np.abs(den)))
    num = np.where(np.abs(num) <= 1e-12 * scale, 0.0, num)
    den = np.where(np.abs(den) <= 1e-12 * scale, 0.0, den)
    num, den = np.trim_zeros(num, "f"), np.trim_zeros(den, "f")
    return num, den


@dataclass(frozen=True, eq=False)
class ForceStepMetrics(sdof.StepMetrics):
    """:class:`mechlti.sdof.StepMetrics` of a response to a step of force, final value 1/k."""

    _units = {**sdof.StepMetrics._units, "final_value": "m/N"}


@dataclass(frozen=True, eq=False)
class SystemSummary(Result):
    """What :meth:`SecondOrderSystem.summary` reports (SI units, frequencies in rad/s)."""

    mass: float
    damping: float
    stiffness: float
    natural_frequency: float
    damping_ratio: float
    damped_frequency: float
    regime: str
    logarithmic_decrement: float
    static_deflection: float
    step: ForceStepMetrics

    _units = {"mass": "kg", "damping": "N s/m", "stiffness": "N/m", "natural_frequency": "rad/s",
              "damped_frequency": "rad/s", "static_deflection": "m"}


class SecondOrderSystem:
    r"""A mass-spring-damper :math:`m\ddot x + c\dot x + kx = F(t)` (Eq. 1.58).

    Parameters
    ----------
    mass : float
        Mass m (or moment of inertia), > 0 [kg] (or [kg·m²]).
    damping : float
        Viscous damping coefficient c, >= 0 [N·s/m] (or [N·m·s/rad]).
    stiffness : float
        Stiffness k, > 0 [N/m] (or [N·m/rad]).

    Notes
    -----
    :math:`\omega_n = \sqrt{k/m}`, :math:`\zeta = c/(2\sqrt{km})`,
    :math:`\omega_d = \omega_n\sqrt{1-\zeta^2}` (Eqs. 1.58, 2.22b). The response methods
    take the applied force F [N] as input, so the displacement per unit static force is
    :math:`1/k`; the functions of :mod:`mechlti.sdof` use the book's normalised input
    :math:`f = F/m`.

    Examples
    --------
    >>> s = SecondOrderSystem(mass=2.0, damping=4.0, stiffness=50.0)
    >>> s.natural_frequency, s.damping_ratio, s.regime
    (5.0, 0.2, 'underdamped')
    """

    __slots__ = ("_mass", "_damping", "_stiffness")

    def __init__(self, mass, damping, stiffness):
        self._mass = _v.scalar(mass, "mass", _v.positive)
        self._damping = _v.scalar(damping, "damping", _v.nonnegative)
        self._stiffness = _v.scalar(stiffness, "stiffness", _v.positive)
        wn, z = self.natural_frequency, self.damping_ratio
        if not (0.0 < wn < math.inf and math.isfinite(z)) or (self._damping > 0 and z == 0.0):
            raise ValueError(
                f"mass, damping and stiffness ({self._mass!r}, {self._damping!r}, "
                f"{self._stiffness!r}) give a natural frequency {wn!r} and a damping ratio "
                f"{z!r} outside the floating-point range; rescale the units")

    @classmethod
    def from_natural_frequency(cls, natural_frequency, damping_ratio, mass=1.0):
        """Build from :math:`\\omega_n` and :math:`\\zeta` (and the mass).

        Parameters
        ----------
        natural_frequency : float
            Undamped natural frequency, > 0 [rad/s]
        damping_ratio : float
            Damping ratio, >= 0 [-]
        mass : float, optional
            Mass, > 0 [kg]

        Returns
        -------
        SecondOrderSystem
        """
        wn = _v.scalar(natural_frequency, "natural_frequency", _v.positive)
        zeta = _v.scalar(damping_ratio, "damping_ratio", _v.nonnegative)
        m = _v.scalar(mass, "mass", _v.positive)
        k, c = m * wn * wn, 2.0 * zeta * m * wn
        if not (_TINY <= k < math.inf and c < math.inf) or (zeta > 0 and c < _TINY):
            raise ValueError(
                f"natural_frequency {wn!r}, damping_ratio {zeta!r} and mass {m!r} give a "
                f"stiffness m wn^2 = {k!r} and a damping 2 zeta m wn = {c!r} outside the "
                "floating-point range; rescale the units")
        return cls(m, c, k)

    @classmethod
    def from_lti(cls, system):
        """Build from a second-order SISO python-control system.

        Parameters
        ----------
        system : control.StateSpace or control.TransferFunction
            Continuous-time, with transfer function :math:`b\\,s^p/(a_2s^2 + a_1s + a_0)`,
            p = 0, 1 or 2 (displacement, velocity or acceleration over force).

        Returns
        -------
        SecondOrderSystem
            With mass :math:`a_2/b`, damping :math:`a_1/b`, stiffness :math:`a_0/b`. A model
            with the normalised input f = F/m gives mass 1.

        Examples
        --------
        >>> import control as ct
        >>> SecondOrderSystem.from_lti(ct.tf([1], [2.0, 4.0, 50.0]))
        SecondOrderSystem(mass=2.0, damping=4.0, stiffness=50.0)
        """
        num, den = _siso_polynomials(system, "system")
        if den.size != 3:
            raise ValueError(
                f"system must be of second order; got a denominator of degree {den.size - 1}"
            )
        nonzero = np.flatnonzero(num)
        if nonzero.size != 1:
            raise ValueError(
                "system must have a numerator b*s**p with p in (0, 1, 2) (displacement, "
                f"velocity or acceleration over force); got numerator {num.tolist()}"
            )
        b = num[nonzero[0]]
        a2, a1, a0 = (float(a) for a in den / b)
        if not (a2 > 0 and a1 >= 0 and a0 > 0):
            raise ValueError(
                "system must be a mass-spring-damper with mass > 0, damping >= 0 and "
                f"stiffness > 0; got mass {a2!r}, damping {a1!r}, stiffness {a0!r}"
            )
        return cls(a2, a1, a0)

    # ---- parameters -------------------------------------------------------------------

    @property
    def mass(self) -> float:
        """Mass m [kg]."""
        return self._mass

    @property
    def damping(self) -> float:
        """Viscous damping coefficient c [N·s/m]."""
        return self._damping

    @property
    def stiffness(self) -> float:
        """Stiffness k [N/m]."""
        return self._stiffness

    @property
    def natural_frequency(self) -> float:
        """Undamped natural frequency :math:`\\sqrt{k/m}` [rad/s]."""
        q = self._stiffness / self._mass
        if 0.0 < q < math.inf and q >= _TINY:
            return math.sqrt(q)
        return math.sqrt(self._stiffness) / math.sqrt(self._mass)  # k/m over- or underflows

    @property
    def damping_ratio(self) -> float:
        """Damping ratio :math:`c/(2\\sqrt{km})` [-]."""
        km = self._stiffness * self._mass
        if km < math.inf and km >= _TINY:
            return self._damping / (2.0 * math.sqrt(km))
        return self._damping / (2.0 * math.sqrt(self._stiffness) * math.sqrt(self._mass))

    @property
    def damped_frequency(self) -> float:
        """Damped natural frequency :math:`\\omega_n\\sqrt{1-\\zeta^2}`; nan when overdamped [rad/s]."""
        z = self.damping_ratio
        if self.regime == "critically damped":
            return 0.0
        if z > 1:
            return math.nan
        return self.natural_frequency * math.sqrt((1.0 - z) * (1.0 + z))

    @property
    def regime(self) -> Regime:
        """One of ``"undamped"``, ``"underdamped"``, ``"critically damped"``, ``"overdamped"``.

        A damping ratio within four rounding units of 1 counts as critically damped.
        """
        return damping.regime(self.damping_ratio)

    @property
    def logarithmic_decrement(self) -> float:
        """Logarithmic decrement :math:`2\\pi\\zeta/\\sqrt{1-\\zeta^2}` (Eq. 2.26); inf when ζ >= 1 [-]."""
        if self.damping_ratio >= 1 or self.regime == "critically damped":
            return math.inf
        return damping.decrement_from_damping_ratio(self.damping_ratio)

    @property
    def static_deflection(self) -> float:
        """Deflection under the system's own weight, :math:`mg/k` with g = 9.81 [m]."""
        return self._mass * G / self._stiffness

    def __repr__(self) -> str:
        return (f"SecondOrderSystem(mass={self._mass!r}, damping={self._damping!r}, "
                f"stiffness={self._stiffness!r})")

    def __eq__(self, other) -> bool:
        if not isinstance(other, SecondOrderSystem):
            return NotImplemented
        return (self._mass, self._damping, self._stiffness) == (
            other._mass, other._damping, other._stiffness)

    def __hash__(self) -> int:
        return hash((self._mass, self._damping, self._stiffness))

    # ---- python-control objects ----------------------------------------------------------

    def _matrices(self, output, normalized):
        names = _outputs(output)
        m, c, k = self._mass, self._damping, self._stiffness
        gain = 1.0 if normalized else 1.0 / m
        A = np.array([[0.0, 1.0], [-k / m, -c / m]])
        B = np.array([[0.0], [gain]])
        rows = {"displacement": ([1.0, 0.0], 0.0), "velocity": ([0.0, 1.0], 0.0),
                "acceleration": ([-k / m, -c / m], gain)}
        C = np.array([rows[n][0] for n in names])
        D = np.array([[rows[n][1]] for n in names])
        return names, A, B, C, D

    def ss(self, output: Output | Sequence[Output] = "displacement", *,
           normalized: bool = False, name: str | None = None):
        """State-space model with states ``x`` [m] and ``x_dot`` [m/s]

        Parameters
        ----------
        output : str or sequence of str, optional
            ``"displacement"`` (signal ``x``), ``"velocity"`` (``x_dot``),
            ``"acceleration"`` (``x_ddot``), or a sequence of them for several outputs.
        normalized : bool, optional
            Take the book's input f = F/m (signal ``f``, [m/s²]) instead of the force
            (signal ``F``, [N]).
        name : str, optional
            Name of the python-control system.

        Returns
        -------
        control.StateSpace
            :math:`\\mathbf A = [[0, 1], [-k/m, -c/m]]`, :math:`\\mathbf B = [0, 1/m]^T`
            (or :math:`[0, 1]^T` normalised), built from m, c, k directly.

        Examples
        --------
        >>> sys = SecondOrderSystem(1.0, 0.4, 4.0).ss(["displacement", "acceleration"])
        >>> sys.input_labels, sys.output_labels, sys.state_labels
        (['F'], ['x', 'x_ddot'], ['x', 'x_dot'])
        """
        import control as ct

        names, A, B, C, D = self._matrices(output, normalized)
        return ct.ss(A, B, C, D, inputs=["f" if normalized else "F"],
                     outputs=_labels(["x"], names), states=["x", "x_dot"], name=name)

    def tf(self, output: Output | Sequence[Output] = "displacement", *,
           normalized: bool = False, name: str | None = None):
        """Transfer function from force (or f = F/m) to the chosen output(s).

        Parameters
        ----------
        output : str or sequence of str, optional
            As in :meth:`ss`.
        normalized : bool, optional
            As in :meth:`ss`.
        name : str, optional
            Name of the python-control system.

        Returns
        -------
        control.TransferFunction
            :math:`s^p/(ms^2 + cs + k)` with p = 0, 1, 2 for displacement, velocity and
            acceleration (:math:`s^p/(s^2 + 2\\zeta\\omega_n s + \\omega_n^2)` normalised); one
            row per output.

        Examples
        --------
        >>> g = SecondOrderSystem(1.0, 0.4, 4.0).tf("velocity")
        >>> g.input_labels, g.output_labels
        (['F'], ['x_dot'])
        >>> g.num[0][0], g.den[0][0]
        (array([1., 0.]), array([1. , 0.4, 4. ]))
        """
        import control as ct

        names = _outputs(output)
        m, c, k = self._mass, self._damping, self._stiffness
        den = [1.0, c / m, k / m] if normalized else [m, c, k]
        power = {"displacement": [1.0], "velocity": [1.0, 0.0], "acceleration": [1.0, 0.0, 0.0]}
        num = [[power[n]] for n in names]
        return ct.tf(num, [[den] for _ in names], inputs=["f" if normalized else "F"],
                     outputs=_labels(["x"], names), name=name)

    def transmissibility_tf(self, kind: Literal["force", "motion"] = "force", *,
                            name: str | None = None):
        """Transmissibility as a transfer function, :math:`(cs + k)/(ms^2 + cs + k)`.

        Parameters
        ----------
        kind : {"force", "motion"}, optional
            ``"force"``: applied force ``F`` to the force transmitted to the base ``F_T``
            (Eq. 2.163); ``"motion"``: base displacement ``y`` to mass displacement ``x``
            (Eq. 2.169). The two transfer functions are the same; only the signal names
            differ.
        name : str, optional
            Name of the python-control system.

        Returns
        -------
        control.TransferFunction
            Its magnitude on the imaginary axis is :func:`mechlti.harmonic.transmissibility`.

        Examples
        --------
        >>> import control as ct, numpy as np
        >>> s = SecondOrderSystem(1.0, 0.6, 9.0)
        >>> g = s.transmissibility_tf()
        >>> round(float(np.abs(g(1j * 3.0 * np.sqrt(2)))), 12)
        1.0
        """
        import control as ct

        if kind not in ("force", "motion"):
            raise ValueError(f"kind must be 'force' or 'motion'; got {kind!r}")
        m, c, k = self._mass, self._damping, self._stiffness
        io = {"force": (["F"], ["F_T"]), "motion": (["y"], ["x"])}[kind]
        return ct.tf([c, k], [m, c, k], inputs=io[0], outputs=io[1], name=name)

    # ---- harmonic response (thin: see mechlti.harmonic) -----------------------------------

    def frequency_ratio(self, frequency):
        """:math:`r = \\omega/\\omega_n`.

        Parameters
        ----------
        frequency : array_like
            Angular frequency [rad/s]
        """
        w = _v.nonnegative(frequency, "frequency")
        return _v.finish(w / self.natural_frequency, w)

    def magnification_factor(self, frequency_ratio):
        """:func:`mechlti.harmonic.magnification_factor` at this damping ratio.

        Parameters
        ----------
        frequency_ratio : array_like
            :math:`\\omega/\\omega_n` [-]
        """
        from . import harmonic

        return harmonic.magnification_factor(frequency_ratio, self.damping_ratio)

    def phase_angle(self, frequency_ratio):
        """:func:`mechlti.harmonic.phase_angle` at this damping ratio [rad]

        Parameters
        ----------
        frequency_ratio : array_like
            :math:`\\omega/\\omega_n` [-]
        """
        from . import harmonic

        return harmonic.phase_angle(frequency_ratio, self.damping_ratio)

    def transmissibility(self, frequency_ratio):
        """:func:`mechlti.harmonic.transmissibility` at this damping ratio.

        Parameters
        ----------
        frequency_ratio : array_like
            :math:`\\omega/\\omega_n` [-]
        """
        from . import harmonic

        return harmonic.transmissibility(frequency_ratio, self.damping_ratio)

    # ---- closed-form responses (force input) ---------------------------------------------

    def _wz(self):
        return self.natural_frequency, self.damping_ratio

    def transition_matrix(self, t):
        """:math:`e^{\\mathbf At}`, see :func:`mechlti.sdof.transition_matrix`.

        Parameters
        ----------
        t : array_like
            Time [s]
        """
        return sdof.transition_matrix(*self._wz(), t)

    def free_response(self, t, x0, v0, *, derivative: int = 0):
        """Zero-input response, see :func:`mechlti.sdof.free_response`.

        Parameters
        ----------
        t : array_like
            Time [s]
        x0 : array_like
            Initial displacement [m]
        v0 : array_like
            Initial velocity [m/s]
        derivative : {0, 1}, optional
            0 for displacement [m], 1 for velocity [m/s]
        """
        return sdof.free_response(*self._wz(), t, x0, v0, derivative=derivative)

    def impulse_response(self, t):
        """Displacement per unit impulse of force, :math:`j_I(t)/m` [m/(N·s)]

        Parameters
        ----------
        t : array_like
            Time [s]
        """
        return sdof.impulse_response(*self._wz(), t) / self._mass

    def step_response(self, t):
        """Displacement per unit step of force, :math:`j_S(t)/m`; tends to 1/k [m/N]

        Parameters
        ----------
        t : array_like
            Time [s]
        """
        return sdof.step_response(*self._wz(), t) / self._mass

    def ramp_response(self, t):
        """Displacement per unit ramp of force, :math:`j_R(t)/m` [m/(N/s)]

        Parameters
        ----------
        t : array_like
            Time [s]
        """
        return sdof.ramp_response(*self._wz(), t) / self._mass

    def doublet_response(self, t):
        """Displacement per unit doublet of force, :math:`j_D(t)/m` [m/(N·s²)]

        Parameters
        ----------
        t : array_like
            Time [s]
        """
        return sdof.doublet_response(*self._wz(), t) / self._mass

    def total_response(self, t, force, x0=0.0, v0=0.0, *, derivative: int = 0):
        """Response to a force history from an initial state, see :func:`mechlti.sdof.total_response`.

        Parameters
        ----------
        t : array_like
            Times; for a sampled force 1-D, increasing, from 0 [s]
        force : callable or array_like
            Applied force, callable ``force(t)`` or one sample per time [N]
        x0 : float, optional
            Initial displacement [m]
        v0 : float, optional
            Initial velocity [m/s]
        derivative : {0, 1}, optional
            0 for displacement [m], 1 for velocity [m/s]
        """
        m = self._mass
        f = (lambda s: force(s) / m) if callable(force) else _v.real(force, "force") / m
        return sdof.total_response(*self._wz(), t, f, x0, v0, derivative=derivative)

    def step_metrics(self, *, settling_band: float = 0.02) -> ForceStepMetrics:
        """Step-response metrics, see :func:`mechlti.sdof.step_metrics`.

        Parameters
        ----------
        settling_band : float, optional
            Settling band as a fraction of the final value [-]

        Returns
        -------
        ForceStepMetrics
            The metrics of :func:`mechlti.sdof.step_metrics`, with ``final_value`` that of
            the response to a unit step of force, 1/k [m/N]
        """
        metrics = sdof.step_metrics(*self._wz(), settling_band=settling_band)
        d = metrics.to_dict()
        d["final_value"] = 1.0 / self._stiffness
        return ForceStepMetrics(**d)

    def summary(self, *, settling_band: float = 0.02) -> SystemSummary:
        """The system's parameters and what follows from them, as one result.

        Parameters
        ----------
        settling_band : float, optional
            Settling band of the step metrics, as a fraction of the final value [-]

        Returns
        -------
        SystemSummary
            Parameters, natural and damped frequencies, damping ratio, regime, decrement,
            static deflection and the step metrics; ``str()`` prints them as a table.

        Examples
        --------
        >>> print(SecondOrderSystem(1.0, 0.4, 4.0).summary())  # doctest: +ELLIPSIS
        mass                     1 kg
        damping                  0.4 N s/m
        ...
        step: overshoot          72.9248 %
        ...
        """
        return SystemSummary(
            mass=self._mass, damping=self._damping, stiffness=self._stiffness,
            natural_frequency=self.natural_frequency, damping_ratio=self.damping_ratio,
            damped_frequency=self.damped_frequency, regime=self.regime,
            logarithmic_decrement=self.logarithmic_decrement,
            static_deflection=self.static_deflection,
            step=self.step_metrics(settling_band=settling_band))


class FirstOrderSystem:
    r"""A first-order system :math:`\dot x = -a x + b\,u(t)` (Eqs. 2.4, 2.85).

    Parameters
    ----------
    rate : float
        Coefficient :math:`a = 1/\tau`; positive when stable, negative when unstable [1/s]
    input_gain : float, optional
        Input gain b, non-zero [unit of x / (s · unit of u)]

    Examples
    --------
    A tugboat coasting on linear drag (Ex. 2.2.1): velocity state, force input.

    >>> boat = FirstOrderSystem.from_mass_damper(mass=2.0e5, damping=1.0e4)
    >>> boat.time_constant
    20.0
    """

    __slots__ = ("_rate", "_gain")

    def __init__(self, rate, *, input_gain=1.0):
        self._rate = _v.scalar(rate, "rate")
        gain = _v.scalar(input_gain, "input_gain")
        if gain == 0.0:
            raise ValueError("input_gain must be non-zero; got 0.0")
        self._gain = gain

    @classmethod
    def from_time_constant(cls, time_constant, *, input_gain=1.0):
        """Build from the time constant :math:`\\tau = 1/a`.

        Parameters
        ----------
        time_constant : float
            Time constant, > 0 [s]
        input_gain : float, optional
            Input gain b [unit of x / (s · unit of u)]
        """
        tau = _v.scalar(time_constant, "time_constant", _v.positive)
        return cls(1.0 / tau, input_gain=input_gain)

    @classmethod
    def from_mass_damper(cls, mass, damping):
        """Mass on a dashpot, velocity state: :math:`m\\dot v + cv = F`, so a = c/m, b = 1/m.

        Parameters
        ----------
        mass : float
            Mass, > 0 [kg]
        damping : float
            Damping coefficient, > 0 [N·s/m]
        """
        m = _v.scalar(mass, "mass", _v.positive)
        c = _v.scalar(damping, "damping", _v.positive)
        return cls(c / m, input_gain=1.0 / m)

    @classmethod
    def from_spring_damper(cls, damping, stiffness):
        """Massless spring and dashpot: :math:`c\\dot x + kx = F`, so a = k/c, b = 1/c.

        Parameters
        ----------
        damping : float
            Damping coefficient, > 0 [N·s/m]
        stiffness : float
            Stiffness, > 0 [N/m]
        """
        c = _v.scalar(damping, "damping", _v.positive)
        k = _v.scalar(stiffness, "stiffness", _v.positive)
        return cls(k / c, input_gain=1.0 / c)

    @classmethod
    def from_lti(cls, system):
        """Build from a first-order SISO python-control system :math:`b/(s + a)`.

        Parameters
        ----------
        system : control.StateSpace or control.TransferFunction
            Continuous-time, strictly proper, of first order.
        """
        num, den = _siso_polynomials(system, "system")
        if den.size != 2 or num.size != 1:
            raise ValueError(
                "system must be b/(s + a), strictly proper and of first order; got numerator "
                f"{num.tolist()} and denominator {den.tolist()}"
            )
        return cls(float(den[1] / den[0]), input_gain=float(num[0] / den[0]))

    @property
    def rate(self) -> float:
        """Coefficient a [1/s]."""
        return self._rate

    @property
    def input_gain(self) -> float:
        """Input gain b."""
        return self._gain

    @property
    def time_constant(self) -> float:
        """Time constant :math:`1/a`; inf when a = 0, negative when unstable [s]."""
        return math.inf if self._rate == 0 else 1.0 / self._rate

    @property
    def stable(self) -> bool:
        """Whether the free response decays (a > 0)."""
        return self._rate > 0

    def __repr__(self) -> str:
        return f"FirstOrderSystem(rate={self._rate!r}, input_gain={self._gain!r})"

    def __eq__(self, other) -> bool:
        if not isinstance(other, FirstOrderSystem):
            return NotImplemented
        return (self._rate, self._gain) == (other._rate, other._gain)

    def __hash__(self) -> int:
        return hash((self._rate, self._gain))

    def ss(self, *, name: str | None = None):
        """State-space model with input ``u``, state and output ``x``.

        Parameters
        ----------
        name : str, optional
            Name of the python-control system.

        Returns
        -------
        control.StateSpace
        """
        import control as ct

        return ct.ss([[-self._rate]], [[self._gain]], [[1.0]], [[0.0]],
                     inputs=["u"], outputs=["x"], states=["x"], name=name)

    def tf(self, *, name: str | None = None):
        """Transfer function :math:`b/(s + a)`.

        Parameters
        ----------
        name : str, optional
            Name of the python-control system.

        Returns
        -------
        control.TransferFunction
        """
        import control as ct

        return ct.tf([self._gain], [1.0, self._rate], inputs=["u"], outputs=["x"], name=name)

    def free_response(self, t, x0):
        """:math:`x_0 e^{-at}` (Eq. 2.8).

        Parameters
        ----------
        t : array_like
            Time [s]
        x0 : array_like
            Initial state [unit of x]
        """
        return first_order.free_response(self._rate, t, x0)

    def impulse_response(self, t):
        """:math:`b\\,h_I(t)` (Eq. 2.42b).

        Parameters
        ----------
        t : array_like
            Time [s]
        """
        return self._gain * first_order.impulse_response(self._rate, t)

    def step_response(self, t):
        """:math:`b\\,h_S(t)` (Eq. 2.60c).

        Parameters
        ----------
        t : array_like
            Time [s]
        """
        return self._gain * first_order.step_response(self._rate, t)

    def ramp_response(self, t):
        """:math:`b\\,h_R(t)` (Eq. 2.62, corrected).

        Parameters
        ----------
        t : array_like
            Time [s]
        """
        return self._gain * first_order.ramp_response(self._rate, t)

    def total_response(self, t, u, x0=0.0):
        """Response to an input history from :math:`x(0) = x_0` (Eq. 2.86).

        Parameters
        ----------
        t : array_like
            Times; for a sampled input 1-D, increasing, from 0 [s]
        u : callable or array_like
            Input, callable ``u(t)`` or one sample per time [unit of u]
        x0 : float, optional
            Initial state [unit of x]
        """
        b = self._gain
        f = (lambda s: b * u(s)) if callable(u) else b * _v.real(u, "u")
        return first_order.total_response(self._rate, t, f, x0)


def _matrix(value, name: str, n: int | None):
    """A finite real square matrix (n x n when n is given), as a float array."""
    if value is None:
        raise TypeError(f"{name} must be a square matrix of real numbers; got None")
    try:
        a = _v.real(value, name)
    except ValueError as exc:
        if "finite" in str(exc):
            raise
        raise ValueError(f"{name} must be a square matrix of real numbers; got a ragged or "
                         f"non-numeric sequence") from None
    if a.ndim == 0:
        a = a.reshape(1, 1)
    if a.ndim != 2 or a.shape[0] != a.shape[1] or a.shape[0] == 0:
        raise ValueError(f"{name} must be a non-empty square matrix; got shape {a.shape}")
    if n is not None and a.shape[0] != n:
        raise ValueError(f"{name} must be {n} x {n}, the size of mass; got shape {a.shape}")
    return a


def _square_symmetric(value, name: str, n: int | None):
    a = _matrix(value, name, n)
    scale = max(float(np.max(np.abs(a))), np.finfo(float).tiny)
    b = a / scale  # entries near the float64 limit: their differences must not overflow
    asym = float(np.max(np.abs(b - b.T)))
    if asym > 1e-12:
        raise ValueError(f"{name} must be symmetric; got max |{name} - {name}.T| = "
                         f"{asym * scale:.3g} (relative {asym:.3g})")
    return (0.5 * (b + b.T)) * scale


class MultiDofSystem:
    r"""A linear n-dof system :math:`\mathbf M\ddot{\mathbf q} + (\mathbf C + \mathbf G)\dot{\mathbf q}
    + \mathbf K\mathbf q = \mathbf E\mathbf u`.

    Parameters
    ----------
    mass : array_like
        Mass matrix M, n x n, symmetric positive definite [kg]
    damping : array_like
        Damping matrix C, n x n, symmetric [N·s/m]
    stiffness : array_like
        Stiffness matrix K, n x n, symmetric; positive semidefinite about a stable
        equilibrium, indefinite about an unstable one [N/m]
    input_matrix : array_like, optional
        E, n x m, mapping the m inputs to generalised forces; the identity (a force on each
        degree of freedom) by default [-]
    gyroscopic : array_like, optional
        Skew-symmetric gyroscopic matrix G, n x n, from the rate-linear terms of the
        kinetic energy (Coriolis coupling in rotating frames); zero by default [N·s/m]
    coordinates : sequence of str, optional
        Names of the n coordinates, which name the states and outputs (see the module
        notes); ``x1 .. xn`` by default.
    inputs : sequence of str, optional
        Names of the m inputs; ``F1 .. Fm`` by default.

    Notes
    -----
    The state is :math:`[\mathbf q, \dot{\mathbf q}]` (2n states, the n-dof form of Eq. 2.93
    noted at the end of Section 2.6):
    :math:`\mathbf A = [[\mathbf 0, \mathbf 1], [-\mathbf M^{-1}\mathbf K, -\mathbf M^{-1}(\mathbf C +
    \mathbf G)]]`, :math:`\mathbf B = [[\mathbf 0], [\mathbf M^{-1}\mathbf E]]`, with
    :math:`\mathbf M^{-1}` applied by a Cholesky solve
    (:func:`second_order_state_matrices`).

    Examples
    --------
    >>> import numpy as np
    >>> two = MultiDofSystem(np.eye(2), np.zeros((2, 2)), [[2.0, -1.0], [-1.0, 2.0]])
    >>> two.natural_frequencies.round(6)
    array([1.      , 1.732051])
    """

    __slots__ = ("_M", "_C", "_K", "_E", "_G", "_coordinates", "_inputs")

    def __init__(self, mass, damping, stiffness, input_matrix=None, *, gyroscopic=None,
                 coordinates=None, inputs=None):
        M = _square_symmetric(mass, "mass", None)
        n = M.shape[0]
        C = _square_symmetric(damping, "damping", n)
        K = _square_symmetric(stiffness, "stiffness", n)
        try:
            np.linalg.cholesky(M)
        except np.linalg.LinAlgError:
            lo = float(np.linalg.eigvalsh(M).min())
            raise ValueError(f"mass must be positive definite; its smallest eigenvalue is "
                             f"{lo:.3g}") from None
        if gyroscopic is None:
            gyro = np.zeros((n, n))
        else:
            gyro = _matrix(gyroscopic, "gyroscopic", n)
            scale = max(float(np.max(np.abs(gyro))), np.finfo(float).tiny)
            sym = float(np.max(np.abs(gyro + gyro.T)))
            if sym > 1e-12 * scale:
                raise ValueError(f"gyroscopic must be skew-symmetric; got max |gyroscopic + "
                                 f"gyroscopic.T| = {sym:.3g}")
            gyro = 0.5 * (gyro - gyro.T)
        if input_matrix is None:
            E = np.eye(n)
        else:
            E = _v.real(input_matrix, "input_matrix")
            E = E.reshape(n, 1) if E.ndim == 1 and E.size == n else E
            if E.ndim != 2 or E.shape[0] != n:
                raise ValueError(f"input_matrix must have {n} rows (one per degree of freedom); "
                                 f"got shape {E.shape}")
        self._coordinates = tuple(_names(coordinates, "coordinates", n,
                                         [f"x{i + 1}" for i in range(n)]))
        self._inputs = tuple(_names(inputs, "inputs", E.shape[1],
                                    [f"F{j + 1}" for j in range(E.shape[1])]))
        # the state matrices hold M^-1 K, M^-1 (C + G) and M^-1 E: their scales must be floats
        # ... with headroom for M^-1 K and M^-1 (C + G): entries past 1e300 leave the
        # eigensolvers and their products no room (Gamma is formed with B scaled)
        kM, _, _ = modal._scales(M, K)
        for a, what, limit in ((K, "stiffness", 1e300), (C, "damping", 1e300),
                               (gyro, "gyroscopic", 1e300), (E, "input_matrix", np.inf)):
            with np.errstate(over="ignore"):
                ratio = float(np.max(np.abs(a))) / kM if a.size else 0.0
            if not (ratio <= limit and ratio < np.inf):
                raise ValueError(f"{what}/mass ratio {float(np.max(np.abs(a)))!r}/{kM!r} "
                                 f"is past {min(limit, 1.8e308):g}: the state matrix would hold "
                                 f"it (rescale the units)")
        for a in (M, C, K, E, gyro):
            a.setflags(write=False)
        self._M, self._C, self._K, self._E, self._G = M, C, K, E, gyro

    @property
    def mass(self) -> np.ndarray:
        """Mass matrix [kg]."""
        return self._M

    @property
    def damping(self) -> np.ndarray:
        """Damping matrix [N·s/m]."""
        return self._C

    @property
    def stiffness(self) -> np.ndarray:
        """Stiffness matrix [N/m]."""
        return self._K

    @property
    def gyroscopic(self) -> np.ndarray:
        """Skew-symmetric gyroscopic matrix [N·s/m]."""
        return self._G

    @property
    def input_matrix(self) -> np.ndarray:
        """Input matrix E [-]."""
        return self._E

    @property
    def coordinates(self) -> tuple[str, ...]:
        """Names of the coordinates."""
        return self._coordinates

    @property
    def inputs(self) -> tuple[str, ...]:
        """Names of the inputs."""
        return self._inputs

    @property
    def n_dof(self) -> int:
        """Number of degrees of freedom."""
        return self._M.shape[0]

    @property
    def natural_frequencies(self) -> np.ndarray:
        """Undamped natural frequencies, ascending, :math:`\\sqrt{\\lambda(\\mathbf K, \\mathbf M)}` [rad/s]
        """
        lam, _ = modal._eigenproblem(self._M, self._K)  # scaled: no overflow on the way
        return np.sqrt(np.maximum(lam, 0.0))

    def state_matrices(self):
        """(A, B) of the first-order form
        :math:`\\dot{\\mathbf z} = \\mathbf A\\mathbf z + \\mathbf B\\mathbf u`."""
        return second_order_state_matrices(self._M, self._C + self._G, self._K, self._E)

    def _dofs(self, dofs) -> list[int]:
        n = self.n_dof
        if dofs is None:
            return list(range(n))
        if isinstance(dofs, (str, bytes)) or not np.iterable(dofs):
            raise TypeError(f"dofs must be a sequence of indices in [0, {n}) or of coordinate "
                            f"names; got {dofs!r}")
        idx = []
        for d in dofs:
            if isinstance(d, str):
                if d not in self._coordinates:
                    raise ValueError(f"dofs must name coordinates of {list(self._coordinates)}; "
                                     f"got {d!r}")
                idx.append(self._coordinates.index(d))
            elif isinstance(d, (int, np.integer)) and not isinstance(d, bool) and 0 <= d < n:
                idx.append(int(d))
            else:
                raise ValueError(f"dofs must be indices in [0, {n}) or coordinate names; got "
                                 f"{dofs!r}")
        if not idx:
            raise ValueError(f"dofs must select at least one degree of freedom; got {dofs!r}")
        if len(set(idx)) != len(idx):
            raise ValueError(f"dofs must not repeat a degree of freedom; got {dofs!r}")
        return idx

    def _input_columns(self, inputs) -> list[int]:
        if inputs is None:
            return list(range(len(self._inputs)))
        names = [inputs] if isinstance(inputs, str) else list(inputs)
        for k in names:
            if k not in self._inputs:
                raise ValueError(f"inputs must name inputs of the system {list(self._inputs)}; "
                                 f"got {k!r}")
        return [self._inputs.index(k) for k in names]

    def ss(self, output: Output | Sequence[Output] = "displacement", *, dofs=None, inputs=None,
           name: str | None = None):
        """State-space model with states ``q``, ``q_dot`` for each coordinate ``q``.

        Parameters
        ----------
        output : str or sequence of str, optional
            ``"displacement"`` (signals ``q``), ``"velocity"`` (``q_dot``),
            ``"acceleration"`` (``q_ddot``), or several.
        dofs : sequence of int or str, optional
            Which degrees of freedom to output, by 0-based index or coordinate name; all by
            default.
        inputs : sequence of str, optional
            Which inputs to keep, by name; all by default.
        name : str, optional
            Name of the python-control system.

        Returns
        -------
        control.StateSpace
            States ``x1 .. xn, x1_dot .. xn_dot`` (or the coordinates' names); outputs by
            kind, then by degree of freedom. A system with no input gets one zero input
            column named ``none`` (python-control needs one).

        Examples
        --------
        >>> import numpy as np
        >>> two = MultiDofSystem(np.eye(2), np.zeros((2, 2)), [[2.0, -1.0], [-1.0, 2.0]],
        ...                      coordinates=["left", "right"])
        >>> sys = two.ss(["displacement", "acceleration"], dofs=["right"], inputs=["F1"])
        >>> sys.state_labels, sys.input_labels, sys.output_labels
        (['left', 'right', 'left_dot', 'right_dot'], ['F1'], ['right', 'right_ddot'])
        """
        import control as ct

        names = _outputs(output)
        n = self.n_dof
        idx = self._dofs(dofs)
        cols = self._input_columns(inputs)
        A, B = self.state_matrices()
        B = B[:, cols]
        input_names = [self._inputs[j] for j in cols]
        if not cols:  # python-control needs an input column: a zero one named "none"
            B, input_names = np.zeros((2 * n, 1)), ["none"]
        rows, drows = [], []
        for kind in names:
            if kind == "displacement":
                rows.append(np.eye(2 * n)[idx])
                drows.append(np.zeros((len(idx), B.shape[1])))
            elif kind == "velocity":
                rows.append(np.eye(2 * n)[[n + i for i in idx]])
                drows.append(np.zeros((len(idx), B.shape[1])))
            else:
                rows.append(A[[n + i for i in idx]])
                drows.append(B[[n + i for i in idx]])
        coords = list(self._coordinates)
        return ct.ss(A, B, np.vstack(rows), np.vstack(drows),
                     inputs=input_names,
                     outputs=_labels([coords[i] for i in idx], names),
                     states=_labels(coords, ("displacement", "velocity")), name=name)

    # ---- modal analysis (the mathematics is in mechlti.modal) -----------------------------

    def modes(self, *, normalization: str = "mass"):
        """Undamped normal modes, see :func:`mechlti.modal.normal_modes`.

        Parameters
        ----------
        normalization : {"mass", "max", "unit"}, optional
            Scale of the shapes: modal mass 1 (the default), largest component 1, or unit
            Euclidean norm.

        Returns
        -------
        NormalModes

        Examples
        --------
        >>> import numpy as np
        >>> free = MultiDofSystem(np.eye(2), np.zeros((2, 2)), [[1.0, -1.0], [-1.0, 1.0]])
        >>> m = free.modes()
        >>> m.kinds, m.natural_frequencies.round(12).tolist()
        (('rigid-body', 'elastic'), [0.0, 1.414213562373])
        """
        return modal.normal_modes(self._M, self._K, self._C, normalization=normalization)

    def complex_modes(self):
        """Complex modes of the state matrix (damping and gyroscopic terms included), see
        :func:`mechlti.modal.complex_modes`.

        Returns
        -------
        ComplexModes

        Warns
        -----
        MechltiWarning
            When K is nonsingular (no rigid-body mode) yet an eigenvalue is below the
            eigensolver's resolution, 4 n eps max|A| (n states): damping so heavy
            against the stiffness that the slow real eigenvalue is lost in rounding.
        """
        A = self.state_matrices()[0]
        modes = modal.complex_modes(A)
        resolution = 4 * A.shape[0] * np.finfo(float).eps * float(np.max(np.abs(A)))
        unresolved = np.abs(modes.eigenvalues) <= resolution
        if unresolved.any():
            omega2, _ = modal._eigenproblem(self._M, self._K)
            top = float(np.max(np.abs(omega2)))
            if top > 0 and np.all(np.abs(omega2) > 1e3 * omega2.size * np.finfo(float).eps * top):
                import warnings

                from ._warnings import MechltiWarning

                warnings.warn(f"complex_modes: {int(unresolved.sum())} eigenvalue(s) below the "
                              f"eigensolver's resolution ({resolution:.3g} rad/s) although the "
                              "stiffness has no rigid-body mode: the damping is too large "
                              "against the stiffness to resolve the slow overdamped "
                              "eigenvalues; they are reported as 0", MechltiWarning,
                              stacklevel=2)
        return modes

    def frf(self, frequency, *, kind: str = "receptance", dofs=None, inputs=None,
            method: str = "auto", modes: int | None = None, residual: bool = False):
        """FRF matrix (frequencies, outputs, inputs), see :func:`mechlti.modal.frf_matrix`.

        Parameters
        ----------
        frequency : array_like
            Angular frequencies, 1-D, >= 0 [rad/s]
        kind : {"receptance", "mobility", "accelerance"}, optional
            Displacement, velocity or acceleration per unit input.
        dofs : sequence of int, optional
            Output degrees of freedom; all by default.
        inputs : sequence of int, optional
            Input columns; all by default.
        method : {"auto", "direct", "modal"}, optional
            Batched solve, modal sum, or the modal sum where it applies.
        modes : int, optional
            Modes kept in the modal sum [-]
        residual : bool, optional
            Add the truncated modes' residual flexibility.

        Returns
        -------
        numpy.ndarray
            Complex, shape (len(frequency), len(dofs), len(inputs)) [m/N, (m/s)/N or (m/s²)/N]
        """
        return modal.frf_matrix(self, frequency, kind=kind, dofs=dofs, inputs=inputs,
                                method=method, modes=modes, residual=residual)

    def modal_ss(self, modes: int | None = None, *, output="displacement", dofs=None,
                 name: str | None = None):
        r"""State-space model in modal coordinates, optionally truncated to the first modes.

        Parameters
        ----------
        modes : int, optional
            Number of modes kept (the lowest), all by default [-]
        output : str or sequence of str, optional
            Physical ``"displacement"``, ``"velocity"`` and/or ``"acceleration"`` of the
            chosen degrees of freedom, named as in :meth:`ss`.
        dofs : sequence of int or str, optional
            Output degrees of freedom; all by default.
        name : str, optional
            Name of the python-control system.

        Returns
        -------
        control.StateSpace
            States ``q1 .. qm, q1_dot .. qm_dot`` (the mass-normalised modal coordinates
            and their rates), :math:`\mathbf A = [[\mathbf 0, \mathbf 1], [-\Omega^2,
            -\mathrm{diag}(2\zeta_j\omega_j)]]`, :math:`\mathbf B = [[\mathbf 0],
            [\boldsymbol\Phi^T\mathbf E]]`. With every mode kept it has the transfer
            functions of :meth:`ss`.

        Raises
        ------
        ValueError
            If the damping is not classical or there are gyroscopic terms (the modal
            coordinates would be coupled), or ``modes`` is not in [1, n].
        """
        import control as ct

        nm = self.modes()
        n = self.n_dof
        if not nm.classically_damped or np.any(self._G):
            raise ValueError("a modal realisation needs classical damping and no gyroscopic "
                             f"terms; nonproportionality is {nm.nonproportionality:.3g} (use "
                             "ss(), or complex_modes())")
        m = n if modes is None else modes
        if isinstance(m, bool) or not isinstance(m, (int, np.integer)) or not 1 <= m <= n:
            raise ValueError(f"modes must be a whole number in [1, {n}]; got {modes!r}")
        m = int(m)
        names = _outputs(output)
        idx = self._dofs(dofs)
        phi = nm.shapes[:, :m]
        lam, c = nm.eigenvalues[:m], nm.modal_dampings[:m]
        A = np.block([[np.zeros((m, m)), np.eye(m)], [-np.diag(lam), -np.diag(c)]])
        Bm = phi.T @ self._E
        B = np.vstack([np.zeros((m, Bm.shape[1])), Bm])
        rows, drows = [], []
        for kind in names:
            if kind == "displacement":
                rows.append(np.hstack([phi[idx], np.zeros((len(idx), m))]))
                drows.append(np.zeros((len(idx), Bm.shape[1])))
            elif kind == "velocity":
                rows.append(np.hstack([np.zeros((len(idx), m)), phi[idx]]))
                drows.append(np.zeros((len(idx), Bm.shape[1])))
            else:
                rows.append(phi[idx] @ A[m:])
                drows.append(phi[idx] @ Bm)
        coords = [self._coordinates[i] for i in idx]
        q = [f"q{j + 1}" for j in range(m)]
        return ct.ss(A, B, np.vstack(rows), np.vstack(drows), inputs=list(self._inputs),
                     outputs=_labels(coords, names), states=_labels(q, ("displacement",
                                                                         "velocity")),
                     name=name)

    def __repr__(self) -> str:
        return f"MultiDofSystem(n_dof={self.n_dof}, n_inputs={self._E.shape[1]})"
