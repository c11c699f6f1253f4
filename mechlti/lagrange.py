r"""Lagrange's equations from energies, equilibria, and linear models (Angeles, Ch. 1).

This module uses sympy; ``import mechlti`` does not import it.

A :class:`LagrangeModel` holds the generalized coordinates :math:`\mathbf q(t)` (sympy
``dynamicsymbols``), the kinetic energy :math:`T(\mathbf q, \dot{\mathbf q}, t)`, the potential
energy :math:`V(\mathbf q, t)`, Rayleigh's dissipation function :math:`\Delta(\mathbf q,
\dot{\mathbf q}, t)`, the power :math:`\Pi` supplied by force-controlled sources and any further
generalized forces. The equations of motion are Eq. 1.22,

.. math:: \frac{d}{dt}\frac{\partial T}{\partial\dot{\mathbf q}} - \frac{\partial T}{\partial\mathbf q}
          + \frac{\partial V}{\partial\mathbf q} + \frac{\partial\Delta}{\partial\dot{\mathbf q}}
          - \frac{\partial\Pi}{\partial\dot{\mathbf q}} = \boldsymbol\phi_{\rm ext},

or, in the book's form (Eq. 1.39), :math:`\mathbf m(\mathbf q)\ddot{\mathbf q} + \mathbf h =
\boldsymbol\phi_p + \boldsymbol\phi_m + \boldsymbol\phi_f + \boldsymbol\phi_d`.

**Inputs.** Any function of time other than the coordinates is an input. An input that
appears in T, V or Δ is *motion-driven* (a prescribed displacement, angle or rate: the cart
position u(t) of the overhead crane); one that appears only in Π or in the generalized forces
is *force-driven* (a force or torque). The linear model keeps them apart: each input and
each of its time derivatives that enters the equations is an input channel, named ``u``,
``u_dot``, ``u_ddot``, with the column :math:`\partial\boldsymbol\phi/\partial(\cdot)` of the
input matrix.

**Names.** Wherever a dict of values is taken, its keys may be the sympy objects or their
names: ``"m"`` for the symbol m, ``"theta"`` for the coordinate θ(t), ``"u_ddot"`` for
:math:`\ddot u(t)`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import NamedTuple

import numpy as np
import sympy as sp

from ._result import Result

__all__ = ["LagrangeModel", "LinearModel", "LinearSweep", "Equilibrium", "GeneralizedForces",
           "Channel", "stability_class"]

_Undef = sp.core.function.AppliedUndef
_SUFFIX = ("", "_dot", "_ddot", "_dddot")
_RESIDUAL_TOL = 1e-6


def stability_class(damping, stiffness) -> str:
    r"""Stability of :math:`m\ddot q + c\dot q + kq = 0` with m > 0 (Eq. 1.54, corrected).

    Parameters
    ----------
    damping : float
        Equivalent damping :math:`c_E` [N·s/m]
    stiffness : float
        Equivalent stiffness :math:`k_E` [N/m]

    Returns
    -------
    str
        ``"asymptotically stable"`` for c > 0 and k > 0; ``"marginally stable"`` for c = 0,
        k > 0 and for c > 0, k = 0; ``"unstable"`` otherwise.

    Notes
    -----
    **Book erratum (Eq. 1.54).** The book calls c > 0, k = 0 asymptotically stable. Its
    characteristic roots are 0 and -c/m: the motion settles, but at a constant offset that
    depends on the initial state, which is stability, not asymptotic stability.

    Examples
    --------
    >>> stability_class(1.0, 0.0)
    'marginally stable'
    """
    c, k = float(damping), float(stiffness)
    if c > 0 and k > 0:
        return "asymptotically stable"
    if (c == 0 and k > 0) or (c > 0 and k == 0):
        return "marginally stable"
    return "unstable"


def _name(f) -> str:
    """theta(t) -> 'theta'."""
    return f.func.__name__


class Channel(NamedTuple):
    """An input channel of the linear model: an input or one of its time derivatives."""

    symbol: sp.Symbol  # the plain real symbol standing for it in the equations
    name: str  # "u", "u_dot", "u_ddot", "tau"
    kind: str  # "motion" or "force"


@dataclass(frozen=True)
class _Symbols:
    """Plain real symbols standing for the coordinates, rates, accelerations and inputs."""

    coordinates: tuple
    rates: tuple
    accelerations: tuple
    channels: dict  # input or input derivative (a sympy function of t) -> Channel
    forward: dict  # functions of t -> plain symbols
    back: dict  # plain symbols -> functions of t

    @property
    def at_rest(self) -> dict:
        """Rates and accelerations set to zero."""
        return {x: 0 for x in (*self.rates, *self.accelerations)}


class _Linearization(NamedTuple):
    """What the two linearization routes return."""

    mass: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    input_matrix: np.ndarray
    channels: list
    residual: tuple  # (|sum of terms|, sum of |terms|) of each static equation


def _roots_one_dof(expr, s, box, samples, depth=3):
    """Every root of expr(s) in box: bracketing refined by the roots of its derivatives."""
    from scipy import optimize

    derivs = [expr]
    for _ in range(depth):
        derivs.append(sp.diff(derivs[-1], s))
    funs = [sp.lambdify(s, d, "numpy") for d in derivs]
    grid = np.linspace(box[0], box[1], int(samples))

    def on(fun, x):
        return np.asarray(fun(x), dtype=float) * np.ones_like(x)

    def brackets(fun, x):
        y = on(fun, x)
        found = [x[i] for i in np.flatnonzero(y == 0)]
        for i in np.flatnonzero(y[:-1] * y[1:] < 0):
            found.append(optimize.brentq(fun, x[i], x[i + 1], xtol=1e-15, rtol=1e-15))
        return found

    pts, crit = grid, []
    for fun in funs[:0:-1]:  # the highest derivative first: each splits the next
        crit = brackets(fun, pts)
        pts = np.unique(np.concatenate([pts, crit]))
    f = funs[0]
    scale = float(np.max(np.abs(on(f, pts)))) or 1.0
    roots = brackets(f, pts)
    for x in [*crit, pts[0], pts[-1]]:  # tangencies and roots at the ends
        if abs(float(f(x))) <= 1e-13 * scale:  # within rounding of the largest |f|
            roots.append(x)
    # rounding makes f change sign several times next to a multiple root: roots with
    # no more than rounding noise of f between them are one root (the smallest |f|)
    noise = 1e-13 * scale
    uniq = []
    for r in sorted(roots):
        if uniq and (r - uniq[-1] <= 1e-12 * (box[1] - box[0])
                     or abs(float(f(0.5 * (r + uniq[-1])))) <= noise):
            if abs(float(f(r))) < abs(float(f(uniq[-1]))):
                uniq[-1] = r
            continue
        uniq.append(r)
    how = (f"numeric: sign changes of f on a {int(samples)}-point grid refined by the roots "
           "of f''', f'' and f' (Rolle), then Brent's method")
    return [[r] for r in uniq], how

def _roots_newton(f, symbols, boxes, samples):
    """Roots of the system f(symbols) in the box by Newton's method from a grid of starts."""
    from scipy import optimize

    n = len(symbols)
    fun = sp.lambdify([symbols], list(f), "numpy")
    jac = sp.lambdify([symbols], f.jacobian(symbols).tolist(), "numpy")
    axes = [np.linspace(lo, hi, samples) for lo, hi in boxes]
    starts = np.stack(np.meshgrid(*axes, indexing="ij"), -1).reshape(-1, n)
    lo = np.array([b[0] for b in boxes])
    hi = np.array([b[1] for b in boxes])
    size = float(np.max(hi - lo))
    found = []
    for x0 in starts:
        sol = optimize.root(lambda x: np.asarray(fun(x), float),
                            x0, jac=lambda x: np.asarray(jac(x), float), tol=1e-14)
        x = sol.x
        if not (sol.success and np.all(x >= lo - 1e-12) and np.all(x <= hi + 1e-12)):
            continue
        if all(np.max(np.abs(x - y)) > 1e-8 * size for y in found):
            found.append(x)
    found.sort(key=tuple)
    how = (f"numeric: Newton's method from {samples}^{n} = {len(starts)} starts "
           "on a grid over the search box; a root whose basin holds no start can be missed")
    return [list(x) for x in found], how


def _energy(value, name: str):
    """A sympy expression for an energy, dissipation function or power, finite."""
    if value is None:
        raise TypeError(f"{name} must be a sympy expression (or 0); got None")
    if isinstance(value, str):
        raise TypeError(f"{name} must be a sympy expression, not a string; got {value!r} "
                        "(build it from dynamicsymbols and symbols)")
    try:
        e = sp.sympify(value)
    except (sp.SympifyError, TypeError):
        raise TypeError(f"{name} must be a sympy expression; got {type(value).__name__}") from None
    if e.has(sp.nan, sp.oo, -sp.oo, sp.zoo):
        raise ValueError(f"{name} must be finite; it holds nan, oo or zoo: {e}")
    return e


def _unsubstituted(names) -> ValueError:
    """The one error for symbols that have no value."""
    return ValueError(f"parameters left unsubstituted: {sorted(names)}")


def _not_differentiable() -> ValueError:
    """The one error for Coulomb terms, which have no linear model."""
    return ValueError("the equations of motion are not differentiable at rest (a Coulomb "
                      "friction term sgn(qdot) or |qdot|): no linear model")


def _residual(terms) -> tuple:
    """Numeric values of each static equation's terms -> (|sum|, sum of |term|) per row."""
    rows = [[complex(x) for x in row] for row in terms]
    return (np.array([abs(sum(row)) for row in rows]),
            np.array([sum(abs(x) for x in row) for row in rows]))


@dataclass(frozen=True, eq=False)
class GeneralizedForces(Result):
    r"""The parts of the book's governing equation :math:`m\ddot q + h = \phi_p + \phi_m +
    \phi_f + \phi_d` (Eqs. 1.36 to 1.39), one entry per coordinate (sympy matrices).

    ``potential``, ``dissipative`` and ``h`` are taken with the motion inputs set to zero;
    ``motion`` holds every term that involves a motion input, whichever energy it comes
    from, as the book assigns them (its Ex. 1.6.9 and 1.8.2); ``force`` is
    :math:`\partial\Pi/\partial\dot q` plus the generalized forces given.
    """

    mass: sp.Matrix
    h: sp.Matrix
    potential: sp.Matrix
    motion: sp.Matrix
    force: sp.Matrix
    dissipative: sp.Matrix

    @property
    def total(self) -> sp.Matrix:
        r""":math:`\phi = \phi_p + \phi_m + \phi_f + \phi_d`."""
        return self.potential + self.motion + self.force + self.dissipative


@dataclass(frozen=True, eq=False)
class LinearModel(Result):
    r"""Linear model about an equilibrium,
    :math:`\mathbf M\delta\ddot{\mathbf q} + \mathbf C\delta\dot{\mathbf q} + \mathbf K\delta\mathbf q
    = \mathbf E\,\delta\mathbf w` (Eq. 1.53; SI units of the coordinates).

    ``input_matrix`` E has one column per input channel (``input_names``, with
    ``input_kinds`` "force" or "motion"). A model whose mass matrix is zero is a first-order
    model (Ex. 1.6.10): :math:`\mathbf C\delta\dot{\mathbf q} + \mathbf K\delta\mathbf q =
    \mathbf E\delta\mathbf w`.
    """

    mass: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    equilibrium: dict
    input_matrix: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    input_names: tuple = ()
    input_kinds: tuple = ()
    coordinate_names: tuple = ()

    @property
    def n_dof(self) -> int:
        """Number of coordinates."""
        return self.mass.shape[0]

    @property
    def natural_frequency(self) -> float:
        r"""One dof: :math:`\omega_n = \sqrt{k_E/m_E}` (Eq. 1.56); NaN unless k_E > 0 [rad/s]."""
        m, _, k = self._one_dof()
        return float(np.sqrt(k / m)) if k > 0 and m > 0 else float("nan")

    @property
    def damping_ratio(self) -> float:
        r"""One dof: :math:`\zeta = c_E/(2\sqrt{k_E m_E})` (Eq. 1.56); NaN unless k_E > 0 [-]."""
        m, c, k = self._one_dof()
        return float(c / (2.0 * np.sqrt(k * m))) if k > 0 and m > 0 else float("nan")

    def _one_dof(self):
        if self.mass.shape != (1, 1):
            raise ValueError(f"natural_frequency and damping_ratio are for one dof; this model "
                             f"has {self.n_dof}")
        return self.mass[0, 0], self.damping[0, 0], self.stiffness[0, 0]

    @property
    def first_order(self) -> bool:
        """True when the mass matrix is zero (a first-order model)."""
        return not np.any(self.mass)

    def _state_matrices(self):
        if self.first_order:  # C q' + K q = E w
            E = self._inputs_matrix()
            return (-np.linalg.solve(self.damping, self.stiffness),
                    np.linalg.solve(self.damping, E))
        return self.to_multidof_system().state_matrices()

    def _inputs_matrix(self) -> np.ndarray:
        return self.input_matrix if self.input_matrix.size else np.zeros((self.n_dof, 0))

    @property
    def stability(self) -> str:
        """Stability class: Eq. 1.54 (corrected) for one dof, else from the eigenvalues."""
        if self.mass.shape == (1, 1) and not self.first_order:
            return stability_class(self.damping[0, 0], self.stiffness[0, 0])
        A, _ = self._state_matrices()
        re = np.linalg.eigvals(A).real
        scale = max(float(np.max(np.abs(A))), 1.0)
        if np.all(re < -1e-12 * scale):
            return "asymptotically stable"
        if np.all(re <= 1e-12 * scale):
            return "marginally stable"
        return "unstable"

    def to_second_order_system(self):
        """The one-dof model as a :class:`mechlti.SecondOrderSystem` (needs m > 0, c >= 0, k > 0)."""
        from .systems import SecondOrderSystem

        if self.mass.shape != (1, 1) or self.first_order:
            raise ValueError(f"a SecondOrderSystem has one degree of freedom and a mass; this "
                             f"model has {self.n_dof} dof and mass {self.mass.tolist()}")
        return SecondOrderSystem(self.mass[0, 0], self.damping[0, 0], self.stiffness[0, 0])

    def to_first_order_system(self):
        """A one-coordinate first-order model as a :class:`mechlti.FirstOrderSystem`."""
        from .systems import FirstOrderSystem

        if self.mass.shape != (1, 1) or not self.first_order:
            raise ValueError("a FirstOrderSystem needs one coordinate and no mass; this model "
                             f"has {self.n_dof} coordinates and mass {self.mass.tolist()}")
        return FirstOrderSystem.from_spring_damper(self.damping[0, 0], self.stiffness[0, 0])

    def to_multidof_system(self, input_matrix=None):
        """The model as a :class:`mechlti.MultiDofSystem`, with the coordinates' names.

        Parameters
        ----------
        input_matrix : array_like, optional
            Input matrix E; the model's own (named by its input channels) by default [-]

        Notes
        -----
        The damping matrix of a linearization holds the dissipation's symmetric part and
        the skew-symmetric gyroscopic part of a kinetic energy with rate-linear terms; they
        become the ``damping`` and ``gyroscopic`` matrices of the system.
        """
        from .systems import MultiDofSystem

        if self.first_order:
            raise ValueError("a MultiDofSystem needs a positive definite mass matrix; this is a "
                             "first-order model (zero mass)")
        if input_matrix is None:
            E, names = self._inputs_matrix(), list(self.input_names)
        else:
            E, names = input_matrix, None
        C = np.asarray(self.damping, dtype=float)
        coords = list(self.coordinate_names) or None
        return MultiDofSystem(self.mass, 0.5 * (C + C.T), self.stiffness, E,
                              gyroscopic=0.5 * (C - C.T), coordinates=coords, inputs=names)

    def ss(self, output="displacement", *, dofs=None, inputs=None, name: str | None = None):
        """The linear model as a python-control ``StateSpace`` with named signals.

        Parameters
        ----------
        output : str or sequence of str, optional
            ``"displacement"``, ``"velocity"``, ``"acceleration"`` or several, as in
            :meth:`mechlti.MultiDofSystem.ss`; a first-order model has displacement only.
        dofs : sequence of int or str, optional
            Which coordinates to output, by index or name; all by default.
        inputs : sequence of str, optional
            Input channels to keep, by name (``"tau"``, ``"u_ddot"``); all by default.
        name : str, optional
            System name.

        Returns
        -------
        control.StateSpace
            Built by :meth:`mechlti.MultiDofSystem.ss` from :meth:`to_multidof_system`:
            states ``theta``, ``theta_dot``, ... (the coordinates' names), outputs
            ``theta``, ``theta_dot``, ``theta_ddot`` by kind, inputs the channels. A
            first-order model has the states ``theta``, ... only.
        """
        if not self.first_order:
            return self.to_multidof_system().ss(output, dofs=dofs, inputs=inputs, name=name)
        import control as ct

        from .systems import _labels, _outputs

        if _outputs(output) != ("displacement",):
            raise ValueError(f"output must be 'displacement' for a first-order model (its "
                             f"states are the coordinates); got {output!r}")
        coords = list(self.coordinate_names) or [f"x{i + 1}" for i in range(self.n_dof)]
        idx = list(range(self.n_dof)) if dofs is None else [
            coords.index(d) if isinstance(d, str) and d in coords else d for d in dofs]
        if not all(isinstance(i, int) and 0 <= i < self.n_dof for i in idx) or not idx:
            raise ValueError(f"dofs must be indices in [0, {self.n_dof}) or coordinate names; "
                             f"got {dofs!r}")
        A, B = self._state_matrices()
        names = list(self.input_names)
        keep = names if inputs is None else ([inputs] if isinstance(inputs, str) else list(inputs))
        for k in keep:
            if k not in names:
                raise ValueError(f"inputs must name inputs of the system {names}; got {k!r}")
        B = B[:, [names.index(k) for k in keep]]
        if not keep:  # python-control needs an input column, as in MultiDofSystem.ss
            B, keep = np.zeros((self.n_dof, 1)), ["none"]
        C = np.eye(self.n_dof)[idx]
        return ct.ss(A, B, C, np.zeros((len(idx), B.shape[1])), states=coords, inputs=keep,
                     outputs=_labels([coords[i] for i in idx], ("displacement",)), name=name)


@dataclass(frozen=True, eq=False)
class LinearSweep(Result):
    """Linear models over a sweep of parameter values: arrays of shape (..., n, n) and
    (..., n, p), broadcast over the parameter arrays."""

    mass: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    input_matrix: np.ndarray
    input_names: tuple

    @property
    def natural_frequency(self) -> np.ndarray:
        """One dof: :math:`\\sqrt{k/m}` (NaN where k/m < 0) [rad/s]."""
        self._one_dof()
        with np.errstate(invalid="ignore"):
            return np.sqrt(self.stiffness[..., 0, 0] / self.mass[..., 0, 0])

    @property
    def damping_ratio(self) -> np.ndarray:
        """One dof: :math:`c/(2\\sqrt{km})` (NaN where k/m < 0) [-]."""
        self._one_dof()
        with np.errstate(invalid="ignore"):
            return self.damping[..., 0, 0] / (2.0 * np.sqrt(self.stiffness[..., 0, 0]
                                                             * self.mass[..., 0, 0]))

    def _one_dof(self):
        if self.mass.shape[-2:] != (1, 1):
            raise ValueError(f"natural_frequency and damping_ratio are for one dof; this "
                             f"sweep has {self.mass.shape[-1]}")


@dataclass(frozen=True, eq=False)
class Equilibrium(Result):
    """An equilibrium state :math:`\\dot{\\mathbf q} = 0` (Eq. 1.46).

    ``coordinates`` maps each coordinate's name to its value (a float, or a sympy
    expression from the symbolic route); ``stability`` is None when symbols remain;
    ``method`` says how the root was found. ``eq["theta"]`` reads a coordinate.
    """

    coordinates: dict
    stiffness: object
    stability: str | None
    method: str

    def __getitem__(self, name):
        return self.coordinates[name]


class LagrangeModel:
    r"""A mechanical system given by its energies; equations of motion by Lagrange (Eq. 1.22).

    Parameters
    ----------
    coordinates : sequence of sympy functions of time
        Generalized coordinates, e.g. ``sympy.physics.mechanics.dynamicsymbols("theta")``.
    kinetic : sympy expression
        Kinetic energy :math:`T(\mathbf q, \dot{\mathbf q}, t)`; 0 for a first-order model [J]
    potential : sympy expression, optional
        Potential energy :math:`V(\mathbf q, t)` [J]
    dissipation : sympy expression, optional
        Rayleigh dissipation function :math:`\Delta(\mathbf q, \dot{\mathbf q}, t)`; for Coulomb
        friction :math:`\mu N|v_R|` (Sect. 1.8) [W]
    power : sympy expression, optional
        Power supplied by force-controlled sources, :math:`\Pi`, linear in the rates;
        :math:`\phi_f = \partial\Pi/\partial\dot{\mathbf q}` (Eq. 1.31) [W]
    forces : sequence of sympy expressions, optional
        Further generalized forces, one per coordinate, added to :math:`\phi_f` [N or N·m]
    time : sympy symbol, optional
        The time symbol; ``sympy.physics.mechanics.dynamicsymbols._t`` by default.

    Examples
    --------
    >>> import sympy as sp
    >>> from sympy.physics.mechanics import dynamicsymbols
    >>> th = dynamicsymbols("theta")
    >>> m, l, g, c = sp.symbols("m l g c", positive=True)
    >>> t = dynamicsymbols._t
    >>> pend = LagrangeModel([th], m * l**2 * th.diff(t)**2 / 2, -m * g * l * sp.cos(th),
    ...                      c * th.diff(t)**2 / 2)
    >>> sp.simplify(pend.equations_of_motion()[0])
    c*Derivative(theta(t), t) + g*l*m*sin(theta(t)) + l**2*m*Derivative(theta(t), (t, 2))
    >>> lin = pend.linearize({"theta": 0}, {"m": 1, "l": 1, "g": 9.81, "c": 0.5})
    >>> lin.stiffness, lin.stability
    (array([[9.81]]), 'asymptotically stable')
    """

    def __init__(self, coordinates, kinetic, potential=0, dissipation=0, power=0, forces=None,
                 time=None):
        from sympy.physics.mechanics import dynamicsymbols

        self.t = dynamicsymbols._t if time is None else time
        q = list(coordinates)
        if not q:
            raise ValueError("coordinates must hold at least one generalized coordinate")
        for qi in q:
            if not (isinstance(qi, _Undef) and qi.args == (self.t,)):
                raise ValueError(f"coordinates must be functions of time such as "
                                 f"dynamicsymbols('q'); got {qi!r}")
        if len(set(q)) != len(q):
            raise ValueError(f"coordinates must be distinct; got {q}")
        self._q = tuple(q)
        self._qd = tuple(qi.diff(self.t) for qi in q)
        self._qdd = tuple(qi.diff(self.t, 2) for qi in q)
        self._T = _energy(kinetic, "kinetic")
        self._V = _energy(potential, "potential")
        self._D = _energy(dissipation, "dissipation")
        self._P = _energy(power, "power")
        n = len(q)
        self._forces = sp.ImmutableMatrix(sp.zeros(n, 1) if forces is None
                                          else sp.Matrix(list(forces)))
        if self._forces.shape != (n, 1):
            raise ValueError(f"forces must hold one generalized force per coordinate ({n}); "
                             f"got {self._forces.shape[0]}")
        exprs = (self.T, self.V, self.D, self.P, *self.forces)
        funcs = set().union(*(e.atoms(_Undef) for e in exprs))
        for qi in q:
            if qi not in funcs:
                raise ValueError(f"the energies do not depend on the coordinate {qi}: T, V, "
                                 "Delta, Pi and the forces all leave it out")
        rate_syms = [sp.Dummy() for _ in q]
        Tv = self._T.xreplace(dict(zip(self._qd, rate_syms, strict=True)))
        try:
            degree = sp.Poly(Tv, *rate_syms).total_degree() if Tv != 0 else 0
        except sp.PolynomialError:
            degree = None
        if degree is None or degree > 2:
            raise ValueError("kinetic must be at most quadratic in the coordinates' rates (a "
                             "mechanical kinetic energy T2 + T1 + T0); got "
                             f"T = {self._T}")
        rates = set(self.qd)
        if not any(e.atoms(sp.Derivative) & rates for e in (self.T, self.D)):
            raise ValueError("kinetic (or, for a first-order model, dissipation) must depend on "
                             f"the coordinates' rates {self.qd}: T = {self.T}, Delta = {self.D}")
        others = sorted((f for f in funcs if f not in q and f.args == (self.t,)), key=_name)
        bad = [f for f in funcs if f not in q and f.args != (self.t,)]
        if bad:
            raise ValueError(f"functions other than of time alone are not supported: {bad}")
        motion = set().union(*(e.atoms(_Undef) for e in (self.T, self.V, self.D)))
        self._motion_inputs = tuple(f for f in others if f in motion)
        self._force_inputs = tuple(f for f in others if f not in motion)

    # -- read-only model data: the cached derivations below depend on them --------------
    @property
    def q(self) -> tuple:
        """The generalized coordinates (sympy functions of time)."""
        return self._q

    @property
    def qd(self) -> tuple:
        """Their rates."""
        return self._qd

    @property
    def qdd(self) -> tuple:
        """Their accelerations."""
        return self._qdd

    @property
    def T(self):
        """Kinetic energy [J]."""
        return self._T

    @property
    def V(self):
        """Potential energy [J]."""
        return self._V

    @property
    def D(self):
        """Rayleigh dissipation function [W]."""
        return self._D

    @property
    def P(self):
        """Power supplied by force-controlled sources [W]."""
        return self._P

    @property
    def forces(self) -> sp.ImmutableMatrix:
        """Further generalized forces, one per coordinate."""
        return self._forces

    @property
    def motion_inputs(self) -> tuple:
        """Inputs that appear in T, V or Δ (prescribed motions)."""
        return self._motion_inputs

    @property
    def force_inputs(self) -> tuple:
        """Inputs that appear only in Π or the forces."""
        return self._force_inputs

    @property
    def inputs(self) -> tuple:
        """Motion inputs, then force inputs."""
        return self._motion_inputs + self._force_inputs

    # -- names and plain symbols -------------------------------------------------------
    @property
    def n_dof(self) -> int:
        """Number of generalized coordinates."""
        return len(self.q)

    @property
    def coordinate_names(self) -> tuple:
        """Names of the coordinates, e.g. ``("theta",)``."""
        return tuple(_name(qi) for qi in self.q)

    @cached_property
    def parameters(self) -> tuple:
        """The symbols of the model other than time, sorted by name."""
        exprs = (self.T, self.V, self.D, self.P, *self.forces)
        free = set().union(*(e.free_symbols for e in exprs)) - {self.t}
        return tuple(sorted(free, key=str))

    @cached_property
    def _plain(self) -> _Symbols:
        """Real symbols standing for the coordinates, rates, accelerations and inputs."""
        names = self.coordinate_names
        s = tuple(sp.Dummy(nm, real=True) for nm in names)
        v = tuple(sp.Dummy(nm + "_dot", real=True) for nm in names)
        a = tuple(sp.Dummy(nm + "_ddot", real=True) for nm in names)
        w = {}  # input derivative -> Channel, in the inputs' order, then by order
        for f in self.inputs:
            kind = "motion" if f in self.motion_inputs else "force"
            for k, suffix in enumerate(_SUFFIX):
                w[f.diff(self.t, k) if k else f] = Channel(
                    sp.Dummy(_name(f) + suffix, real=True), _name(f) + suffix, kind)
        forward = dict([*zip(self.qdd, a, strict=True), *zip(self.qd, v, strict=True),
                        *((k, ch.symbol) for k, ch in w.items()), *zip(self.q, s, strict=True)])
        back = {sym: f for f, sym in forward.items()}
        return _Symbols(s, v, a, w, forward, back)

    @cached_property
    def _plain_energies(self):
        """T, V, Delta, Pi and the forces in the plain symbols."""
        return ([self._to_plain(e) for e in (self.T, self.V, self.D, self.P)],
                [self._to_plain(f) for f in self.forces])

    def _to_plain(self, expr):
        # xreplace works top-down, so a derivative is replaced whole before its function
        return sp.sympify(expr).xreplace(self._plain.forward)

    def _to_func(self, expr):
        return expr.xreplace(self._plain.back)

    def _key(self, key):
        """A value's key, a sympy object or a name, as the plain symbol or parameter."""
        p = self._plain
        if isinstance(key, str):
            for qi, si in zip(self.coordinate_names, p.coordinates, strict=True):
                if key == qi:
                    return si
            for ch in p.channels.values():
                if key == ch.name:
                    return ch.symbol
            for par in self.parameters:
                if key == str(par):
                    return par
            raise ValueError(f"{key!r} names no coordinate, input or parameter of the model; "
                             f"they are {list(self.coordinate_names)}, "
                             f"{[ch.name for ch in p.channels.values()]} and "
                             f"{[str(x) for x in self.parameters]}")
        key = sp.sympify(key)
        if key in p.channels:
            return p.channels[key].symbol
        if key in self.q:
            return p.coordinates[self.q.index(key)]
        return key

    def _values(self, *dicts):
        out = {}
        for d in dicts:
            if d is not None and not isinstance(d, dict):
                raise TypeError(f"parameters, inputs and equilibria are dicts of name or symbol "
                                f"-> value; got {type(d).__name__}")
            for k, val in dict(d or {}).items():
                try:
                    v = sp.sympify(val)
                except (sp.SympifyError, TypeError):
                    raise TypeError(f"{k} must be a number or a sympy expression; got "
                                    f"{val!r}") from None
                if v.has(sp.nan, sp.oo, -sp.oo, sp.zoo) or (
                        v.is_number and not v.free_symbols and not np.isfinite(complex(v))):
                    raise ValueError(f"{k} must be finite; got {val!r}")
                out[self._key(k)] = v
        return out

    # -- equations ------------------------------------------------------------------------
    @cached_property
    def _successor(self) -> dict:
        """Plain symbol -> the plain symbol of its time derivative (coordinate -> rate ->
        acceleration; an input channel -> its next derivative)."""
        p = self._plain
        nxt = dict(zip(p.coordinates, p.rates, strict=True))
        nxt.update(zip(p.rates, p.accelerations, strict=True))
        for f in self.inputs:
            for k in range(len(_SUFFIX) - 1):
                here = p.channels[f.diff(self.t, k) if k else f].symbol
                nxt[here] = p.channels[f.diff(self.t, k + 1)].symbol
        return nxt

    def _time_derivative(self, expr):
        """d/dt of a plain expression by the chain rule over the symbols it holds."""
        nxt = self._successor
        out = sp.diff(expr, self.t) if self.t in expr.free_symbols else sp.S.Zero
        for sym in expr.free_symbols:
            if sym in nxt:
                out += sp.diff(expr, sym) * nxt[sym]
            elif sym in self._plain.back:
                # an acceleration or a highest derivative: take the route through functions
                return self._to_plain(sp.diff(self._to_func(expr), self.t))
        return out

    def _inertial(self) -> sp.Matrix:
        """d/dt dT/dqd - dT/dq, in the plain symbols (the time derivative by the chain rule)."""
        p = self._plain
        T = self._plain_energies[0][0]
        rows = []
        for s, v in zip(p.coordinates, p.rates, strict=True):
            dTdv = sp.diff(T, v)
            ddt = self._time_derivative(dTdv) if dTdv != 0 else 0
            rows.append(ddt - sp.diff(T, s))
        return sp.Matrix(rows)

    @cached_property
    def _plain_eom(self) -> sp.Matrix:
        p = self._plain
        (_, V, D, P), F = self._plain_energies
        inertial = self._inertial()
        return sp.Matrix([sp.expand(inertial[i] + sp.diff(V, s) + sp.diff(D, v) - sp.diff(P, v)
                                    - F[i])
                          for i, (s, v) in enumerate(zip(p.coordinates, p.rates, strict=True))])

    def equations_of_motion(self) -> sp.Matrix:
        r"""Left-hand sides that vanish along motions (Eq. 1.22).

        Returns
        -------
        sympy.Matrix
            :math:`\frac{d}{dt}\frac{\partial T}{\partial\dot q_i} - \frac{\partial T}{\partial q_i}
            + \frac{\partial V}{\partial q_i} + \frac{\partial\Delta}{\partial\dot q_i}
            - \frac{\partial\Pi}{\partial\dot q_i} - \phi_i`, i = 1..n.
        """
        return self._to_func(self._plain_eom)

    def mass_matrix(self) -> sp.Matrix:
        r""":math:`\mathbf m(\mathbf q) = \partial^2T/\partial\dot{\mathbf q}^2`."""
        return sp.hessian(self.T, self.qd)

    def generalized_forces(self) -> GeneralizedForces:
        r"""The book's decomposition :math:`m\ddot q + h = \phi_p + \phi_m + \phi_f + \phi_d`
        (Eqs. 1.36 to 1.39); see :class:`GeneralizedForces`."""
        p = self._plain
        zero = {ch.symbol: 0 for ch in p.channels.values() if ch.kind == "motion"}
        (T, V, D, P), F = self._plain_energies
        m = sp.hessian(T, p.rates)
        rest = self._inertial() - m * sp.Matrix(p.accelerations)  # h plus the inertial part of phi_m
        gradV = sp.Matrix([sp.diff(V, si) for si in p.coordinates])
        gradD = sp.Matrix([sp.diff(D, vi) for vi in p.rates])
        h = rest.subs(zero)
        phi_p = -gradV.subs(zero)
        phi_d = -gradD.subs(zero)
        phi_f = sp.Matrix([sp.diff(P, vi) for vi in p.rates]) + sp.Matrix(F)
        phi_m = (-rest - gradV - gradD) - (-h + phi_p + phi_d)
        f = self._to_func
        return GeneralizedForces(f(m.subs(zero)), f(h.applyfunc(sp.expand)),
                                 f(phi_p), f(phi_m.applyfunc(sp.expand)), f(phi_f), f(phi_d))

    def static_equations(self, parameters=None, *, inputs=None) -> sp.Matrix:
        r"""The equations of motion at rest (:math:`\dot{\mathbf q} = \ddot{\mathbf q} = 0`),
        :math:`-\boldsymbol\phi(\mathbf q, 0) = 0` (Eq. 1.46), in the coordinates' symbols.

        Parameters
        ----------
        parameters : dict, optional
            Values of the symbols [SI]
        inputs : dict, optional
            Values of the inputs and their derivatives; inputs not given are zero [SI]
        """
        return self._to_func(self._static_plain(parameters, inputs))

    def _static_plain(self, parameters, inputs):
        p = self._plain
        values = self._values(parameters, inputs)
        for ch in p.channels.values():
            values.setdefault(ch.symbol, 0)
        return self._plain_eom.subs(p.at_rest).subs(values)

    # -- equilibria -----------------------------------------------------------------------
    def equilibria(self, parameters=None, *, inputs=None, search=(-np.pi, np.pi),
                   samples: int | None = None, method: str = "auto") -> list[Equilibrium]:
        r"""Equilibrium states: the roots of the equations of motion at rest (Eq. 1.46).

        Parameters
        ----------
        parameters : dict, optional
            Values of the symbols; with symbols left free the symbolic route is taken [SI]
        inputs : dict, optional
            Values of the inputs and their derivatives, e.g. ``{"u_ddot": 3.0}``; inputs not
            given are zero [SI]
        search : tuple or dict, optional
            Closed interval searched, for every coordinate or per coordinate name
            [unit of q]
        samples : int, optional
            One dof: grid points of the bracketing search (default 4001); n dof: starts
            per coordinate of the multistart Newton search (default 9) [-]
        method : {"auto", "symbolic", "numeric"}, optional
            ``"symbolic"``: :func:`sympy.solve <sympy.solvers.solvers.solve>`, which
            returns the principal solutions of periodic equations, not their
            repetitions; ``"numeric"``: a search of the interval; ``"auto"``: symbolic
            when symbols are left free, numeric otherwise

        Returns
        -------
        list of Equilibrium
            Sorted by the coordinates. Each says how it was found (``method``):

            * one dof, numeric: the roots of f''' are bracketed on the grid and added
              to it, then those of f'' on the refined grid, then those of f' (Rolle's
              theorem: between two roots of a function lies a root of its derivative), so
              the points split the interval into pieces on which f is monotonic unless
              f, f', f'' and f''' all have two roots in one grid cell; every sign change
              of f is refined by Brent's method, and the roots of f' and the ends where
              abs(f) is below 1e-13 of its largest value are roots of even multiplicity or
              end roots;
            * n dof, numeric: Newton's method (:func:`scipy.optimize.root`) from a grid of
              ``samples**n`` starts in the search box, roots outside the box dropped; a
              root whose basin contains no start can be missed.

        Raises
        ------
        ValueError
            If the equation is identically 0 = 0 (every configuration is an equilibrium:
            the indifferent case of Ex. 1.9.4 and 1.9.5), or symbols are left free for the
            numeric search.
        """
        if method not in ("auto", "symbolic", "numeric"):
            raise ValueError(f"method must be 'auto', 'symbolic' or 'numeric'; got {method!r}")
        f = self._static_plain(parameters, inputs)
        p = self._plain
        if all(sp.expand(fi) == 0 for fi in f):
            raise ValueError("the equilibrium equation is identically 0 = 0: every "
                             "configuration is an equilibrium (indifferent equilibrium, "
                             "Sect. 1.9), and any constant rate too when L does not depend on "
                             "the coordinates")
        left = set().union(*(fi.free_symbols for fi in f)) - set(p.coordinates)
        if self.t in left:
            raise ValueError("the static equations depend on time explicitly; give the inputs' "
                             "values with inputs=")
        if method == "symbolic" or (method == "auto" and left):
            return self._equilibria_symbolic(f, parameters, inputs, left)
        if left:
            raise _unsubstituted(map(str, left))
        boxes = self._boxes(search)
        if self.n_dof == 1:
            roots, how = _roots_one_dof(f[0], p.coordinates[0], boxes[0], samples or 4001)
        else:
            roots, how = _roots_newton(f, p.coordinates, boxes, samples or 9)
        out = []
        for r in roots:
            eq = dict(zip(self.q, r, strict=True))
            lin = self.linearize(eq, parameters, inputs=inputs, check=False)
            out.append(Equilibrium(dict(zip(self.coordinate_names, map(float, r), strict=True)),
                                   lin.stiffness, lin.stability, how))
        return out

    def _boxes(self, search):
        if isinstance(search, dict):
            got = {self.coordinate_names[self.q.index(k)] if not isinstance(k, str) else k: v
                   for k, v in search.items()}
            missing = [nm for nm in self.coordinate_names if nm not in got]
            if missing:
                raise ValueError(f"search must give an interval for every coordinate; missing "
                                 f"{missing}")
            boxes = [got[nm] for nm in self.coordinate_names]
        else:
            boxes = [search] * self.n_dof
        out = []
        for b in boxes:
            lo, hi = (float(x) for x in b)
            if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
                raise ValueError(f"search must be a finite interval (lo, hi) with lo < hi; "
                                 f"got {b!r}")
            out.append((lo, hi))
        return out

    def _equilibria_symbolic(self, f, parameters, inputs, left):
        p = self._plain
        try:
            sols = sp.solve(list(f), p.coordinates, dict=True)
        except NotImplementedError as exc:
            raise ValueError(f"sympy cannot solve the equilibrium equations {list(f)}; give "
                             "numeric parameters for the numeric search") from exc
        out = []
        for sol in sols:
            if any(si not in sol for si in p.coordinates):
                continue
            coords = {nm: sol[si] for nm, si in zip(self.coordinate_names, p.coordinates, strict=True)}
            K = self.symbolic_linearization(coords, parameters, inputs=inputs)["stiffness"]
            stability = None
            if not left:
                eq = dict(zip(self.q, (float(sol[si]) for si in p.coordinates), strict=True))
                stability = self.linearize(eq, parameters, inputs=inputs, check=False).stability
            out.append(Equilibrium(coords, K, stability,
                                   "symbolic: sympy.solve (principal solutions only)"))
        return out

    # -- linearization -------------------------------------------------------------------
    def _energy_route_applies(self):
        """True when T, V and Delta have no inputs and no explicit time."""
        return not (self.motion_inputs
                    or any(self.t in e.free_symbols for e in self._plain_energies[0][:3]))

    def _channels(self, expr_matrix):
        """Input channels (symbol, name, kind) that appear in the given plain expressions."""
        free = set().union(*(e.free_symbols for e in expr_matrix))
        return [ch for ch in self._plain.channels.values() if ch.symbol in free]

    def _at(self, equilibrium, parameters, inputs):
        p = self._plain
        if isinstance(equilibrium, dict):
            eq = self._values(equilibrium)
        else:
            raise ValueError(f"equilibrium must be a dict coordinate -> value; got "
                             f"{equilibrium!r}")
        for k in eq:
            if k not in p.coordinates:
                raise ValueError(f"equilibrium names {self._to_func(k)}, not one of the "
                                 f"coordinates {self.q}")
        if len(eq) != self.n_dof:
            raise ValueError(f"equilibrium must give every coordinate {self.q}; got "
                             f"{[str(self._to_func(k)) for k in eq]}")
        values = self._values(parameters, inputs)
        return eq, values

    def _check_numeric(self, *mats):
        p = self._plain
        left = set().union(*(e.free_symbols for m in mats for e in m))
        left -= {*p.coordinates, *p.rates, *p.accelerations}
        if left:
            raise _unsubstituted(str(self._to_func(x)) for x in left)

    @cached_property
    def _equations_compiled(self):
        """M, C, K, the input matrix and the static terms as functions of the symbols,
        taken from the full equations at rest and lambdified once (the equations route)."""
        p = self._plain
        f = self._plain_eom
        chans = self._channels(f)
        rest = p.at_rest
        M, C, K = (f.jacobian(x).subs(rest) for x in (p.accelerations, p.rates, p.coordinates))
        E = (sp.Matrix.hstack(*[-sp.diff(f, ch.symbol) for ch in chans]).subs(rest) if chans
             else sp.zeros(self.n_dof, 0))
        odd = [m for m in (M, C, K, E) if m.has(sp.DiracDelta)]  # d sgn(v)/dv at v = 0
        terms = [list(sp.Add.make_args(fi)) for fi in f.subs(rest)]
        free = set().union(*(e.free_symbols for m in (M, C, K, E) for e in m),
                           *(x.free_symbols for row in terms for x in row)) - set(p.coordinates)
        args = sorted(free, key=lambda x: str(self._to_func(x)))
        fun = sp.lambdify([args, p.coordinates], [M.tolist(), C.tolist(), K.tolist(), E.tolist(),
                                           terms], "numpy")
        return fun, args, chans, bool(odd)

    def _linearize_equations(self, eq, values):
        p = self._plain
        fun, args, chans, odd = self._equations_compiled
        if odd:
            raise _not_differentiable()
        inputs = {ch.symbol for ch in p.channels.values()}
        missing = [a for a in args if a not in values and a not in inputs]
        if missing:
            raise _unsubstituted(str(self._to_func(x)) for x in missing)
        try:
            vals = [float(values.get(a, 0)) for a in args]
        except TypeError as exc:
            raise _unsubstituted(str(v) for a, v in values.items()
                                 if a in args and v.free_symbols) from exc
        M, C, K, E, terms = fun(vals, [float(eq[s]) for s in p.coordinates])
        n = self.n_dof
        M, C, K = (np.array(m, dtype=float).reshape(n, -1) for m in (M, C, K))
        E = np.array(E, dtype=float).reshape(n, len(chans))
        return _Linearization(M, C, K, E, chans, _residual(terms))

    def _not_equilibrium(self, residual, K, eq):
        """None if the point is an equilibrium, else the relative size of the residual.

        It is when every static equation vanishes to 1e-6 of the sum of its terms'
        magnitudes, or when the Newton step K^+ f that would reach a root is below 1e-9 of
        max(1, abs(q)) (which accepts the rounding of sin(pi) and the like).
        """
        vals, scales = residual
        rel = np.divide(vals, scales, out=np.zeros_like(vals), where=scales > 0)
        if np.all(rel <= _RESIDUAL_TOL):
            return None
        q = np.array([float(eq[si]) for si in self._plain.coordinates])
        step = np.linalg.pinv(K) @ vals
        if np.all(np.abs(step) <= 1e-9 * np.maximum(1.0, np.abs(q))):
            return None
        return float(np.max(rel))

    def _linearize_energies(self, eq, values):
        """M, C, K as second derivatives of the energies at the equilibrium (fast path).

        With T = T2 + T1 + T0 (quadratic, linear and free of the rates), at rest:
        M = d2T/dqd2, C = d2(Delta)/dqd2 + G - dphi/dqd, K = d2(V - T0)/dq2 - dphi/dq, with the
        gyroscopic G_ij = da_i/dq_j - da_j/dq_i of T1 = a(q).qd. The rates' derivatives are
        taken after the coordinates and parameters are replaced by numbers, so that they act
        on polynomials with numeric coefficients.
        """
        n = self.n_dof
        p = self._plain
        s_, v_ = p.coordinates, p.rates
        zero_v = {v: 0 for v in v_}
        params = {k: v for k, v in values.items()
                  if k not in {ch.symbol for ch in p.channels.values()}}
        inputs = {k: v for k, v in values.items() if k not in params}

        def plain(e):  # rates -> v, coordinates -> s, parameters -> numbers
            return e.subs(params) if params else e

        (T, V, D, P), F = self._plain_energies
        T, V, D, P = plain(T), plain(V), plain(D), plain(P)
        phi_sym = [sp.diff(P, v) + plain(fi) for v, fi in zip(v_, F, strict=True)]
        chans = self._channels(sp.Matrix(phi_sym))
        op = {ch.symbol: inputs.get(ch.symbol, 0) for ch in p.channels.values()}
        phi = [f.subs(op) for f in phi_sym]
        self._check_numeric([T, V, D, *phi])
        Tq, Dq = T.subs(eq), D.subs(eq)  # numeric polynomials in the rates
        T0 = T.subs(zero_v)
        a = [sp.diff(T, v).subs(zero_v) for v in v_]  # T1 = a(q).v
        W = V - T0

        def num(e):
            return float(e.subs(zero_v).subs(eq))

        def quadratic_form(e):  # Hessian in the rates of a numeric polynomial, via its terms
            if e == 0:
                return np.zeros((n, n))
            poly = sp.Poly(sp.expand(e), *v_)
            H = np.zeros((n, n))
            for powers, coef in poly.terms():
                if sum(powers) != 2:
                    continue
                idx = [i for i, pw in enumerate(powers) for _ in range(pw)]
                i, j = idx
                if i == j:
                    H[i, i] += 2.0 * float(coef)
                else:
                    H[i, j] += float(coef)
                    H[j, i] += float(coef)
            return H

        if any(e.has(sp.Abs, sp.sign) and (e.free_symbols & set(v_)) for e in (Tq, Dq)):
            raise _not_differentiable()
        M = quadratic_form(Tq)
        C = quadratic_form(Dq) + np.array(
            [[num(sp.diff(a[i], s_[j]) - sp.diff(a[j], s_[i]) - sp.diff(phi[i], v_[j]))
              for j in range(n)] for i in range(n)])
        K = np.array([[num(sp.diff(W, s_[i], s_[j]) - sp.diff(phi[i], s_[j]))
                       for j in range(n)] for i in range(n)])
        E = np.array([[num(sp.diff(phi_sym[i], ch.symbol).subs(op)) for ch in chans]
                      for i in range(n)]).reshape(n, len(chans))
        static = sp.Matrix([sp.diff(W, s_[i]) - phi[i] for i in range(n)]).subs(zero_v)
        terms = [[term.subs(eq) for term in sp.Add.make_args(fi)] for fi in static]
        return _Linearization(M, C, K, E, chans, _residual(terms))

    def _linearize_jets(self, eq, values):
        """The energies route by second-order forward differentiation (:mod:`mechlti._jets`).

        The same M, C, K and input matrix as :meth:`_linearize_energies`, from one walk
        over each term of T, V, Δ, Π and the forces at the point, with the coordinates, the
        rates and the input channels as the variables; the parameters are numbers first.
        Raises ``_jets.Unsupported`` for an expression it cannot walk.
        """
        from . import _jets

        n = self.n_dof
        p = self._plain
        s_, v_ = p.coordinates, p.rates
        chan_syms = {ch.symbol for ch in p.channels.values()}
        params = {k: v for k, v in values.items() if k not in chan_syms}
        inputs = {k: v for k, v in values.items() if k in chan_syms}
        (T, V, D, P), F = self._plain_energies
        T, V, D, P = (e.xreplace(params) for e in (T, V, D, P))
        F = [f.xreplace(params) for f in F]
        phi_sym = [sp.diff(P, v) + fi for v, fi in zip(v_, F, strict=True)]
        chans = self._channels(sp.Matrix(phi_sym))
        op = {ch.symbol: inputs.get(ch.symbol, 0) for ch in p.channels.values()}
        self._check_numeric([T.subs(op), V, D, *[f.subs(op) for f in phi_sym]])
        if any(e.has(sp.Abs, sp.sign) and (e.free_symbols & set(v_)) for e in (T, D)):
            raise _not_differentiable()
        # variables: coordinates, rates, the channels in the forces; other inputs are numbers
        k = 2 * n + len(chans)
        var = {sym: (i, float(eq[sym])) for i, sym in enumerate(s_)}
        var.update({sym: (n + i, 0.0) for i, sym in enumerate(v_)})
        var.update({ch.symbol: (2 * n + j, float(op[ch.symbol])) for j, ch in enumerate(chans)})
        fixed = {sym: val for sym, val in op.items() if sym not in var}
        memo = {}

        def terms(e):
            e = e.xreplace(fixed) if fixed else e
            return [_jets.evaluate(a, var, k, memo) for a in sp.Add.make_args(e) if a != 0]

        def total(js):
            out = _jets.Jet.constant(0.0, k)
            for j in js:
                out = out + j
            return out

        tT, tV, tD, tP = terms(T), terms(V), terms(D), terms(P)
        tF = [terms(f) for f in F]
        JT, JV, JD, JP = total(tT), total(tV), total(tD), total(tP)
        JF = [total(t) for t in tF]
        S, R, W = slice(0, n), slice(n, 2 * n), slice(2 * n, k)
        dF_s = np.array([j.g[S] for j in JF]).reshape(n, n)
        dF_v = np.array([j.g[R] for j in JF]).reshape(n, n)
        dF_w = np.array([j.g[W] for j in JF]).reshape(n, len(chans))
        A = JT.h[R, S]  # d a_i / d q_j, a = dT/dv at v = 0
        M = JT.h[R, R]
        C = JD.h[R, R] + (A - A.T) - (JP.h[R, R] + dF_v)
        K = JV.h[S, S] - JT.h[S, S] - (JP.h[R, S] + dF_s)
        E = JP.h[R, W] + dF_w
        # the static equations' terms, for the equilibrium check
        rows = []
        for i in range(n):
            row = [j.g[i] for j in tV] + [-j.g[i] for j in tT] + [-j.g[n + i] for j in tP]
            row += [-j.v for j in tF[i]]
            rows.append(row or [0.0])
        return _Linearization(M, C, K, E, chans, _residual(rows))

    def linearize(self, equilibrium, parameters=None, *, inputs=None, method: str = "auto",
                  check: bool = True) -> LinearModel:
        r"""Linear model about an equilibrium (Eqs. 1.47 to 1.53).

        Parameters
        ----------
        equilibrium : dict
            Coordinate (or its name) -> value at the equilibrium [unit of q]
        parameters : dict, optional
            Values of the symbols, by symbol or name [SI]
        inputs : dict, optional
            Values of the inputs and their derivatives at the equilibrium; inputs not given
            are zero [SI]
        method : {"auto", "energies", "equations"}, optional
            ``"energies"``: second derivatives of T, V and Δ at the equilibrium, the fast
            path (T, V and Δ free of inputs and of explicit time); ``"equations"``: the
            Jacobian of the full equations of motion; ``"auto"``: the first when it applies
        check : bool, optional
            Check that the point is an equilibrium: the static equations must vanish to
            1e-6 of the sum of their terms' magnitudes, or the Newton step to a root be
            below 1e-9 of max(1, abs(q)) [-]

        Returns
        -------
        LinearModel
            :math:`\mathbf M = \partial\mathbf f/\partial\ddot{\mathbf q}`,
            :math:`\mathbf C = \partial\mathbf f/\partial\dot{\mathbf q}`,
            :math:`\mathbf K = \partial\mathbf f/\partial\mathbf q` at rest at the equilibrium,
            and the input matrix :math:`\partial\boldsymbol\phi/\partial\mathbf w` (Eqs. 1.49
            to 1.53; :math:`c_E = -\partial\phi/\partial\dot q`,
            :math:`k_E = -\partial\phi/\partial q` with the book's signs).

        Raises
        ------
        ValueError
            If symbols are left unsubstituted, the point is not an equilibrium, or the mass
            matrix is neither positive definite nor zero (a first-order model).
        """
        if method not in ("auto", "energies", "equations"):
            raise ValueError(f"method must be 'auto', 'energies' or 'equations'; got {method!r}")
        applies = self._energy_route_applies()
        if method == "energies" and not applies:
            raise ValueError("the energies route needs T, V and Delta without inputs or explicit "
                             "time dependence; use method='equations'")
        eq, values = self._at(equilibrium, parameters, inputs)
        if applies and method != "equations":
            from ._jets import Unsupported

            try:
                with np.errstate(all="ignore"):  # non-finite results are refused below
                    lin = self._linearize_jets(eq, values)
            except Unsupported:
                lin = self._linearize_energies(eq, values)
        else:
            lin = self._linearize_equations(eq, values)
        M, C, K, E = lin.mass, lin.damping, lin.stiffness, lin.input_matrix
        for a, what in ((M, "mass"), (C, "damping"), (K, "stiffness"), (E, "input")):
            if not np.all(np.isfinite(np.asarray(a, dtype=float))):
                raise ValueError(f"the {what} matrix at the equilibrium {self._describe(eq)} is "
                                 "not finite: the energies or the equilibrium overflow there "
                                 "(rescale the parameters or the coordinates)")
        off = self._not_equilibrium(lin.residual, K, eq) if check else None
        if off is not None:
            raise ValueError(f"the point {self._describe(eq)} is not an equilibrium: the static "
                             f"equations leave {off:.2g} of their terms' size (use "
                             "equilibria() to find the roots, or check=False)")
        sym = 0.5 * M + 0.5 * M.T  # halves first: M + M.T may overflow
        if np.any(M) and np.any(np.linalg.eigvalsh(sym) <= 0):
            raise ValueError(f"the mass matrix at the equilibrium is not positive definite: "
                             f"{M.tolist()}")
        if not np.any(M) and (C.shape != (self.n_dof,) * 2 or abs(np.linalg.det(C)) == 0):
            raise ValueError(f"a first-order model (zero mass) needs an invertible damping "
                             f"matrix; got {C.tolist()}")
        return LinearModel(M, C, K, self._describe(eq), E, tuple(ch.name for ch in lin.channels),
                           tuple(ch.kind for ch in lin.channels), self.coordinate_names)

    def _describe(self, eq):
        return {nm: float(eq[si]) for nm, si in zip(self.coordinate_names, self._plain.coordinates,
                                                     strict=True)}

    def symbolic_linearization(self, equilibrium, parameters=None, *, inputs=None) -> dict:
        r"""M, C, K and the input matrix about an equilibrium, as sympy matrices.

        Parameters
        ----------
        equilibrium : dict
            Coordinate (or name) -> value or expression of the parameters [unit of q]
        parameters : dict, optional
            Values for some of the symbols [SI]
        inputs : dict, optional
            Values or expressions of the inputs at the equilibrium; zero if not given [SI]

        Returns
        -------
        dict
            ``mass``, ``damping``, ``stiffness``, ``input_matrix`` (sympy matrices) and
            ``input_names``.
        """
        p = self._plain
        eq, values = self._at(equilibrium, parameters, inputs)
        chans = self._channels(self._plain_eom)
        f = self._plain_eom
        rest = p.at_rest
        op = {ch.symbol: values.get(ch.symbol, 0) for ch in p.channels.values()}
        params = {k: v for k, v in values.items() if k not in op}

        def at(m):
            return self._to_func(m.subs(rest).subs(params).subs(op).subs(eq))

        B = (sp.Matrix.hstack(*[-sp.diff(f, ch.symbol) for ch in chans]) if chans
             else sp.zeros(self.n_dof, 0))
        return {"mass": at(f.jacobian(p.accelerations)), "damping": at(f.jacobian(p.rates)),
                "stiffness": at(f.jacobian(p.coordinates)), "input_matrix": at(B),
                "input_names": tuple(ch.name for ch in chans)}

    def linearizer(self, equilibrium, *, inputs=None):
        r"""A compiled function of the parameters that returns the linear models of a sweep.

        The symbolic M, C, K and input matrix about the equilibrium are lambdified once
        (numpy); calling the result with parameter values (scalars or arrays, broadcast
        together) evaluates every point of the sweep at once.

        Parameters
        ----------
        equilibrium : dict
            Coordinate (or name) -> value, or expression of symbols (which become arguments
            of the sweep) [unit of q]
        inputs : dict, optional
            Inputs at the equilibrium, values or expressions; zero if not given [SI]

        Returns
        -------
        callable
            ``sweep(**values) -> LinearSweep``, keyword arguments named after the symbols;
            its ``arguments`` attribute lists them.

        Examples
        --------
        >>> import sympy as sp
        >>> from sympy.physics.mechanics import dynamicsymbols
        >>> th, t = dynamicsymbols("theta"), dynamicsymbols._t
        >>> m, l, g = sp.symbols("m l g", positive=True)
        >>> pend = LagrangeModel([th], m * l**2 * th.diff(t)**2 / 2, -m * g * l * sp.cos(th))
        >>> sweep = pend.linearizer({"theta": 0})
        >>> sweep.arguments
        ('g', 'l', 'm')
        >>> sweep(m=1.0, g=9.81, l=[1.0, 4.0]).natural_frequency
        array([3.13209195, 1.56604598])
        """
        lin = self.symbolic_linearization(equilibrium, inputs=inputs)
        mats = [lin["mass"], lin["damping"], lin["stiffness"], lin["input_matrix"]]
        free = set().union(*(e.free_symbols for m in mats for e in m)) - {self.t}
        args = tuple(sorted(free, key=str))
        names = tuple(str(a) for a in args)
        if len(set(names)) != len(names):
            raise ValueError(f"two symbols share a name among {list(names)}")
        fun = sp.lambdify(args, [m.tolist() for m in mats], "numpy")
        n, nin = self.n_dof, len(lin["input_names"])

        def sweep(**values):
            missing = [nm for nm in names if nm not in values]
            extra = [nm for nm in values if nm not in names]
            if missing or extra:
                raise ValueError(f"the sweep takes the arguments {list(names)}; missing "
                                 f"{missing}, unknown {extra}")
            arrays = [np.asarray(values[nm], dtype=float) for nm in names]
            shape = np.broadcast_shapes(*(a.shape for a in arrays))
            res = fun(*arrays)
            out = []
            for rows, cols in zip(res, (n, n, n, nin), strict=True):
                arr = np.empty(shape + (n, cols))
                for i in range(n):
                    for j in range(cols):
                        arr[..., i, j] = np.broadcast_to(np.asarray(rows[i][j], float), shape)
                out.append(arr)
            return LinearSweep(*out, lin["input_names"])

        sweep.arguments = names
        return sweep

    # -- python-control -----------------------------------------------------------------
    def nonlinear_system(self, parameters=None, *, name: str | None = None):
        r"""The nonlinear model as a python-control ``NonlinearIOSystem``.

        States are the coordinates and their rates (``theta``, ``theta_dot``), inputs the
        input channels of the equations (``tau``, ``u``, ``u_dot``, ``u_ddot``: each derivative
        of a motion input is its own input), outputs the coordinates. The accelerations
        come from :math:`\mathbf m(\mathbf q)\ddot{\mathbf q} = -\mathbf f(\mathbf q,
        \dot{\mathbf q}, \mathbf w, t)|_{\ddot{\mathbf q}=0}`.

        Parameters
        ----------
        parameters : dict, optional
            Values of all the symbols [SI]
        name : str, optional
            System name [-]
        """
        import control as ct

        p = self._plain
        values = self._values(parameters)
        f = self._plain_eom.subs(values)
        chans = self._channels(self._plain_eom)
        self._check_numeric(f.subs({ch.symbol: 0 for ch in chans}).subs({self.t: 0}))
        M = f.jacobian(p.accelerations)
        if not any(M):
            raise ValueError("nonlinear_system needs a mass matrix; this is a first-order model")
        f0 = f.subs({x: 0 for x in p.accelerations})
        args = [self.t, p.coordinates, p.rates, [ch.symbol for ch in chans]]
        Mf = sp.lambdify(args, M.tolist(), "numpy")
        ff = sp.lambdify(args, list(f0), "numpy")
        n = self.n_dof

        def update(t, x, u, params):
            a = (t, x[:n], x[n:], np.atleast_1d(u)[:len(chans)])
            acc = np.linalg.solve(np.array(Mf(*a), dtype=float),
                                  -np.array(ff(*a), dtype=float))
            return np.concatenate([x[n:], acc])

        names = list(self.coordinate_names)
        return ct.nlsys(update, lambda t, x, u, params: x[:n],
                        states=names + [nm + "_dot" for nm in names],
                        inputs=[ch.name for ch in chans] or ["none"], outputs=names, name=name)
