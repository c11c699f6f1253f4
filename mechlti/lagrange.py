r"""Lagrange's equations from energies, equilibria, and linear models (Angeles, Ch. 1).

This module uses sympy; ``import mechlti`` does not import it.

A :class:`LagrangeModel` holds the generalized coordinates :math:`\mathbf q(t)` (sympy
``dynamicsymbols``), the kinetic energy :math:`T(\mathbf q, \dot{\mathbf q}, t)`, the potential
energy :math:`V(\mathbf q)`, Rayleigh's dissipation function :math:`\Delta(\mathbf q, \dot{\mathbf q})`
and the generalized forces :math:`\boldsymbol\phi` of the inputs. The equations of motion are
Eq. 1.22,

.. math:: \frac{d}{dt}\frac{\partial T}{\partial\dot{\mathbf q}} - \frac{\partial T}{\partial\mathbf q}
          + \frac{\partial V}{\partial\mathbf q} + \frac{\partial\Delta}{\partial\dot{\mathbf q}}
          = \boldsymbol\phi,

and the linear model about an equilibrium is :math:`\mathbf M\delta\ddot{\mathbf q} +
\mathbf C\delta\dot{\mathbf q} + \mathbf K\delta\mathbf q = \delta\boldsymbol\phi` (Eqs. 1.47 to 1.53).

This is the first part of the modeling issue: equations of motion, numeric equilibria of
one-dof models, and linearization both from the energies' second derivatives (the fast
path) and from the full equations of motion. Symbolic equilibria, input matrices and the
Chapter 1 example gallery are still to come.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

__all__ = ["LagrangeModel", "LinearModel", "stability_class"]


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


@dataclass(frozen=True)
class LinearModel:
    """Linear model about an equilibrium (SI units of the coordinates).

    :math:`\\mathbf M\\ddot{\\mathbf q} + \\mathbf C\\dot{\\mathbf q} + \\mathbf K\\mathbf q =
    \\boldsymbol\\phi`.
    """

    mass: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    equilibrium: dict

    @property
    def stability(self) -> str:
        """Stability class of a one-dof model (Eq. 1.54, corrected); n-dof: from eigenvalues."""
        if self.mass.shape == (1, 1):
            return stability_class(self.damping[0, 0], self.stiffness[0, 0])
        n = self.mass.shape[0]
        A = np.block([[np.zeros((n, n)), np.eye(n)],
                      [-np.linalg.solve(self.mass, self.stiffness),
                       -np.linalg.solve(self.mass, self.damping)]])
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

        if self.mass.shape != (1, 1):
            raise ValueError(f"a SecondOrderSystem has one degree of freedom; this model has "
                             f"{self.mass.shape[0]}")
        return SecondOrderSystem(self.mass[0, 0], self.damping[0, 0], self.stiffness[0, 0])

    def to_multidof_system(self, input_matrix=None):
        """The model as a :class:`mechlti.MultiDofSystem`.

        Parameters
        ----------
        input_matrix : array_like, optional
            Input matrix E [-]
        """
        from .systems import MultiDofSystem

        return MultiDofSystem(self.mass, self.damping, self.stiffness, input_matrix)


class LagrangeModel:
    r"""A mechanical system given by its energies; equations of motion by Lagrange (Eq. 1.22).

    Parameters
    ----------
    coordinates : sequence of sympy functions of time
        Generalized coordinates, e.g. ``sympy.physics.mechanics.dynamicsymbols("theta")``.
    kinetic : sympy expression
        Kinetic energy :math:`T(\mathbf q, \dot{\mathbf q}, t)` [J]
    potential : sympy expression, optional
        Potential energy :math:`V(\mathbf q)` [J]
    dissipation : sympy expression, optional
        Rayleigh dissipation function :math:`\Delta(\mathbf q, \dot{\mathbf q})` [W]
    forces : sequence of sympy expressions, optional
        Generalized forces :math:`\boldsymbol\phi` of the force-driven inputs, one per
        coordinate [N or N·m]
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
    """

    def __init__(self, coordinates, kinetic, potential=0, dissipation=0, forces=None,
                 time=None):
        from sympy.physics.mechanics import dynamicsymbols

        self.t = dynamicsymbols._t if time is None else time
        q = list(coordinates)
        if not q:
            raise ValueError("coordinates must hold at least one generalized coordinate")
        for qi in q:
            if not (isinstance(qi, sp.Expr) and isinstance(qi, sp.core.function.AppliedUndef)
                    and qi.args == (self.t,)):
                raise ValueError(f"coordinates must be functions of time such as "
                                 f"dynamicsymbols('q'); got {qi!r}")
        self.q = q
        self.qd = [qi.diff(self.t) for qi in q]
        self.qdd = [qi.diff(self.t, 2) for qi in q]
        self.T = sp.sympify(kinetic)
        self.V = sp.sympify(potential)
        self.D = sp.sympify(dissipation)
        n = len(q)
        self.forces = sp.zeros(n, 1) if forces is None else sp.Matrix(list(forces))
        if self.forces.shape != (n, 1):
            raise ValueError(f"forces must hold one generalized force per coordinate ({n}); "
                             f"got {self.forces.shape[0]}")
        moving = set(q) | set(self.qd)
        if not (self.T.free_symbols | self.T.atoms(sp.core.function.AppliedUndef)
                | self.T.atoms(sp.Derivative)) & moving:
            raise ValueError("kinetic must depend on the coordinates' rates: the kinetic energy "
                             f"{self.T} does not involve {self.qd}")

    @property
    def n_dof(self) -> int:
        """Number of generalized coordinates."""
        return len(self.q)

    def equations_of_motion(self) -> sp.Matrix:
        r"""Left-hand sides that vanish along motions (Eq. 1.22).

        Returns
        -------
        sympy.Matrix
            :math:`\frac{d}{dt}\frac{\partial T}{\partial\dot q_i} - \frac{\partial T}{\partial q_i}
            + \frac{\partial V}{\partial q_i} + \frac{\partial\Delta}{\partial\dot q_i} - \phi_i`,
            i = 1..n.
        """
        rows = []
        for i, (qi, qdi) in enumerate(zip(self.q, self.qd, strict=True)):
            dTdqd = sp.diff(self.T, qdi)
            rows.append(sp.diff(dTdqd, self.t) - sp.diff(self.T, qi) + sp.diff(self.V, qi)
                        + sp.diff(self.D, qdi) - self.forces[i])
        return sp.Matrix(rows)

    def mass_matrix(self) -> sp.Matrix:
        r""":math:`\mathbf m(\mathbf q) = \partial^2T/\partial\dot{\mathbf q}^2`."""
        return sp.hessian(self.T, self.qd)

    def _static(self, parameters, inputs):
        """The equations of motion at rest, with parameters and inputs substituted."""
        eom = self.equations_of_motion().subs({d: 0 for d in self.qdd})
        return self._numeric(eom.subs({d: 0 for d in self.qd}), parameters, inputs)

    def _numeric(self, expr, parameters, inputs):
        values = dict(parameters or {})
        values.update(inputs or {})
        # inputs given as functions of time (u(t)) and their derivatives are replaced
        out = expr
        if values:
            derivs = {k: v for k, v in values.items() if isinstance(k, sp.Derivative)}
            out = out.subs(sorted(derivs.items(), key=lambda kv: -kv[0].derivative_count))
            out = out.subs({k: v for k, v in values.items() if not isinstance(k, sp.Derivative)})
        return out

    def equilibria(self, parameters=None, *, inputs=None, search=(-np.pi, np.pi),
                   samples=4001):
        r"""Equilibria of a one-dof model: the roots of the equation of motion at rest.

        Parameters
        ----------
        parameters : dict, optional
            Values of the symbols (sympy symbol -> number) [SI]
        inputs : dict, optional
            Values of inputs and their time derivatives, e.g. ``{u.diff(t, 2): 3.0}`` [SI]
        search : tuple of float, optional
            Interval of the coordinate to search [unit of q]
        samples : int, optional
            Grid points for bracketing the roots [-]

        Returns
        -------
        list of dict
            One per root, ``{"q": value, "stiffness": k_E, "stability": ...}``; each root is
            bracketed by a sign change on the grid and refined by Brent's method (roots of
            even multiplicity are found as grid minima of |f| and refined likewise).
        """
        from scipy import optimize

        if self.n_dof != 1:
            raise ValueError(f"equilibria searches one-dof models; this one has {self.n_dof} "
                             "(use linearize at a known equilibrium)")
        expr = self._static(parameters, inputs)[0]
        leftover = expr.free_symbols - {self.t}
        funcs = expr.atoms(sp.core.function.AppliedUndef) - {self.q[0]}
        if leftover or funcs:
            raise ValueError(f"parameters left unsubstituted: {sorted(map(str, leftover | funcs))}")
        x = sp.Symbol("x")
        f = sp.lambdify(x, expr.subs(self.q[0], x), "numpy")
        grid = np.linspace(search[0], search[1], int(samples))
        vals = np.asarray(f(grid), dtype=float) * np.ones_like(grid)
        roots = []
        for i in range(grid.size - 1):
            a, b = vals[i], vals[i + 1]
            if a == 0:
                roots.append(grid[i])
            elif a * b < 0:
                roots.append(optimize.brentq(f, grid[i], grid[i + 1], xtol=1e-14))
        out = []
        for r in roots:
            lin = self.linearize({self.q[0]: r}, parameters, inputs=inputs)
            out.append({"q": float(r), "stiffness": float(lin.stiffness[0, 0]),
                        "stability": lin.stability})
        return out

    def _energy_route_applies(self, inputs):
        """True when the energies have no explicit time dependence (no inputs in them)."""
        if inputs:
            return False
        syms = sp.symbols(f"_s0:{2 * self.n_dof}")
        swap = dict(zip(self.qd, syms[self.n_dof:], strict=True))
        coords = dict(zip(self.q, syms[:self.n_dof], strict=True))
        for e in (self.T, self.V, self.D):
            plain = e.subs(swap).subs(coords)
            if self.t in plain.free_symbols or plain.atoms(sp.core.function.AppliedUndef):
                return False
        return True

    def _linearize_equations(self, equilibrium, parameters, inputs):
        """M, C, K as the Jacobian of the full equations of motion at rest."""
        eom = self.equations_of_motion()
        xs = sp.symbols(f"_q0:{self.n_dof}")
        vs = sp.symbols(f"_v0:{self.n_dof}")
        acc = sp.symbols(f"_a0:{self.n_dof}")
        f = (eom.subs(dict(zip(self.qdd, acc, strict=True)))  # second derivatives first
             .subs(dict(zip(self.qd, vs, strict=True)))
             .subs(dict(zip(self.q, xs, strict=True))))
        at = {**{v: 0 for v in vs}, **{a: 0 for a in acc}}
        for qi, val in dict(equilibrium).items():
            at[xs[self.q.index(qi)]] = val
        whole = self._numeric(f, parameters, inputs)
        left = (whole.free_symbols - {self.t} - set(xs) - set(vs) - set(acc)
                | whole.atoms(sp.core.function.AppliedUndef))
        if left:
            raise ValueError(f"parameters left unsubstituted: {sorted(map(str, left))}")

        def jac(vars_):
            return np.array([[float(sp.diff(fi, v).subs(at)) for v in vars_] for fi in whole])

        return jac(acc), jac(vs), jac(xs)

    def _linearize_energies(self, equilibrium, parameters):
        """M, C, K as second derivatives of the energies at the equilibrium (fast path).

        With T = T2 + T1 + T0 (quadratic, linear and free of the rates), at rest:
        M = d2T/dqd2, C = d2(Delta)/dqd2 + G - dphi/dqd, K = d2(V - T0)/dq2 - dphi/dq, with the
        gyroscopic G_ij = da_i/dq_j - da_j/dq_i of T1 = a(q).qd. The rates' derivatives are
        taken after the coordinates and parameters are replaced by numbers, so that they act
        on polynomials with numeric coefficients.
        """
        n = self.n_dof
        s_ = sp.symbols(f"_s0:{n}")
        v_ = sp.symbols(f"_v0:{n}")
        values = {k: v for k, v in dict(parameters or {}).items()}
        at = {s_[self.q.index(k)]: v for k, v in dict(equilibrium).items()}
        zero_v = {v: 0 for v in v_}

        def plain(e):  # rates -> v, coordinates -> s, parameters -> numbers
            e = e.subs(dict(zip(self.qd, v_, strict=True))).subs(dict(zip(self.q, s_, strict=True)))
            return e.subs(values) if values else e

        T, V, D = plain(self.T), plain(self.V), plain(self.D)
        phi = [plain(f) for f in self.forces]
        left = set().union(*(e.free_symbols for e in (T, V, D, *phi))) - set(s_) - set(v_)
        if left:
            raise ValueError(f"parameters left unsubstituted: {sorted(map(str, left))}")
        Tq, Dq = T.subs(at), D.subs(at)  # numeric polynomials in the rates
        T0 = T.subs(zero_v)
        a = [sp.diff(T, v).subs(zero_v) for v in v_]  # T1 = a(q).v
        W = V - T0

        def num(e):
            return float(e.subs(zero_v).subs(at))

        def quadratic_form(e):  # Hessian in the rates of a numeric polynomial, via its terms
            poly = sp.Poly(sp.expand(e), *v_)
            H = np.zeros((n, n))
            for powers, coef in poly.terms():
                if sum(powers) != 2:
                    continue
                idx = [i for i, p in enumerate(powers) for _ in range(p)]
                i, j = idx
                if i == j:
                    H[i, i] += 2.0 * float(coef)
                else:
                    H[i, j] += float(coef)
                    H[j, i] += float(coef)
            return H

        M = quadratic_form(Tq)
        C = quadratic_form(Dq) + np.array(
            [[num(sp.diff(a[i], s_[j]) - sp.diff(a[j], s_[i]) - sp.diff(phi[i], v_[j]))
              for j in range(n)] for i in range(n)])
        K = np.array([[num(sp.diff(W, s_[i], s_[j]) - sp.diff(phi[i], s_[j]))
                       for j in range(n)] for i in range(n)])
        return M, C, K

    def linearize(self, equilibrium, parameters=None, *, inputs=None,
                  method: str = "auto") -> LinearModel:
        r"""Linear model about an equilibrium (Eqs. 1.47 to 1.53).

        Parameters
        ----------
        equilibrium : dict
            Coordinate -> value at the equilibrium [unit of q]
        parameters : dict, optional
            Values of the symbols [SI]
        inputs : dict, optional
            Values of the inputs and their derivatives at the equilibrium [SI]
        method : {"auto", "energies", "equations"}, optional
            ``"energies"``: second derivatives of T, V and Δ at the equilibrium, the fast
            path (energies without explicit time dependence); ``"equations"``: the Jacobian
            of the full equations of motion; ``"auto"``: the first when it applies

        Returns
        -------
        LinearModel
            :math:`\mathbf M = \partial\mathbf f/\partial\ddot{\mathbf q}`,
            :math:`\mathbf C = \partial\mathbf f/\partial\dot{\mathbf q}`,
            :math:`\mathbf K = \partial\mathbf f/\partial\mathbf q` at rest at the equilibrium
            (Eqs. 1.49 to 1.53; :math:`c_E = -\partial\phi/\partial\dot q`,
            :math:`k_E = -\partial\phi/\partial q` with the book's signs).

        Raises
        ------
        ValueError
            If symbols are left unsubstituted, or the mass matrix is not positive definite.
        """
        if method not in ("auto", "energies", "equations"):
            raise ValueError(f"method must be 'auto', 'energies' or 'equations'; got {method!r}")
        applies = self._energy_route_applies(inputs)
        if method == "energies" and not applies:
            raise ValueError("the energies route needs energies without inputs or explicit time "
                             "dependence; use method='equations'")
        for qi in dict(equilibrium):
            if qi not in self.q:
                raise ValueError(f"equilibrium names {qi}, not one of the coordinates {self.q}")
        if len(dict(equilibrium)) != self.n_dof:
            raise ValueError(f"equilibrium must give every coordinate {self.q}; got "
                             f"{list(dict(equilibrium))}")
        if applies and method != "equations":
            M, C, K = self._linearize_energies(equilibrium, parameters)
        else:
            M, C, K = self._linearize_equations(equilibrium, parameters, inputs)
        sym = 0.5 * (M + M.T)
        if np.any(np.linalg.eigvalsh(sym) <= 0):
            raise ValueError(f"the mass matrix at the equilibrium is not positive definite: "
                             f"{M.tolist()}")
        return LinearModel(M, C, K, {str(k): float(v) for k, v in dict(equilibrium).items()})
