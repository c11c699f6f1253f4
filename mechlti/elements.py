r"""Mechanical elements: springs, dashpots, their arrays, and friction (Angeles, Sections 1.5, 1.7, 1.8).

Plain broadcasting functions. Series and parallel arrays follow the same rules for
translational and torsional springs and for dashpots (Eqs. 1.15 to 1.18), so one pair of
functions serves them all.
"""

from __future__ import annotations

import numpy as np

from . import _validation as _v

__all__ = [
    "axial_stiffness",
    "cantilever_stiffness",
    "torsional_stiffness",
    "circular_shaft_stiffness",
    "belleville_force",
    "belleville_stiffness",
    "crank_spring_torque",
    "in_series",
    "in_parallel",
    "coulomb_friction",
    "coulomb_friction_saturated",
]


def _positives(**named):
    arrays = {k: _v.positive(v, k) for k, v in named.items()}
    return arrays, _v.broadcast(**arrays)


def axial_stiffness(area, youngs_modulus, length):
    r"""Stiffness of a rod or cable in tension, :math:`k = AE/l` (Eq. 1.9).

    Parameters
    ----------
    area : array_like
        Cross-section area A, > 0 [m²]
    youngs_modulus : array_like
        Young's modulus E, > 0 [Pa]
    length : array_like
        Length l, > 0 [m]

    Returns
    -------
    float or numpy.ndarray
        Axial stiffness [N/m]

    Examples
    --------
    >>> axial_stiffness(1e-4, 200e9, 2.0)
    10000000.0
    """
    named, (A, E, L) = _positives(area=area, youngs_modulus=youngs_modulus, length=length)
    out = _v.in_range("axial stiffness", lambda A, E, L: A * E / L, **named)
    return _v.finish(out, *named.values())


def cantilever_stiffness(youngs_modulus, second_moment, length):
    r"""Tip stiffness of a cantilever beam, :math:`k = 3EI/l^3` (Eq. 1.10).

    Parameters
    ----------
    youngs_modulus : array_like
        Young's modulus E, > 0 [Pa]
    second_moment : array_like
        Area moment of inertia I of the cross-section, > 0 [m⁴]
    length : array_like
        Length l, > 0 [m]

    Returns
    -------
    float or numpy.ndarray
        Stiffness against a transverse tip load [N/m]

    Examples
    --------
    >>> round(cantilever_stiffness(200e9, 1e-8, 1.0), 9)
    6000.0
    """
    named, (E, inertia, L) = _positives(youngs_modulus=youngs_modulus,
                                        second_moment=second_moment, length=length)
    out = _v.in_range("cantilever stiffness", lambda E, i, L: 3.0 * E * i / L / L / L, **named)
    return _v.finish(out, *named.values())


def torsional_stiffness(shear_modulus, torsion_constant, length):
    r"""Torsional stiffness of a shaft, :math:`k_t = GJ/l` (Eq. 1.11).

    Parameters
    ----------
    shear_modulus : array_like
        Shear modulus G, > 0 [Pa]
    torsion_constant : array_like
        Torsion constant J, > 0 [m⁴]
    length : array_like
        Length l, > 0 [m]

    Returns
    -------
    float or numpy.ndarray
        Torsional stiffness [N·m/rad]

    Examples
    --------
    >>> torsional_stiffness(80e9, 1e-8, 2.0)
    400.0
    """
    named, (G, J, L) = _positives(shear_modulus=shear_modulus, torsion_constant=torsion_constant,
                                  length=length)
    out = _v.in_range("torsional stiffness", lambda G, J, L: G * J / L, **named)
    return _v.finish(out, *named.values())


def circular_shaft_stiffness(shear_modulus, radius, length):
    r"""Torsional stiffness of a solid circular shaft, :math:`k_t = \pi Ga^4/(2l)` (Eq. 1.12).

    Parameters
    ----------
    shear_modulus : array_like
        Shear modulus G, > 0 [Pa]
    radius : array_like
        Shaft radius a, > 0 [m]
    length : array_like
        Length l, > 0 [m]

    Returns
    -------
    float or numpy.ndarray
        Torsional stiffness [N·m/rad]; the polar moment is :math:`J = \pi a^4/2`.

    Examples
    --------
    >>> round(circular_shaft_stiffness(80e9, 0.01, 1.0), 3)
    1256.637
    """
    named, (G, a, L) = _positives(shear_modulus=shear_modulus, radius=radius, length=length)
    out = _v.in_range("torsional stiffness",
                      lambda G, a, L: np.pi * G * a * a * a * a / (2.0 * L), **named)
    return _v.finish(out, *named.values())


def _belleville_args(deflection, cone_height, thickness, reference_force):
    x = _v.real(deflection, "deflection")
    h = _v.positive(cone_height, "cone_height")
    d = _v.positive(thickness, "thickness")
    f0 = _v.positive(reference_force, "reference_force")
    return (x, h, d, f0), _v.broadcast(deflection=x, cone_height=h, thickness=d,
                                       reference_force=f0)


def belleville_force(deflection, cone_height, thickness, reference_force):
    r"""Force of a Belleville (coned-disk) spring, Almen-László law (Section 1.5.1).

    Parameters
    ----------
    deflection : array_like
        Axial deflection x [m]
    cone_height : array_like
        Free cone height h, > 0 [m]
    thickness : array_like
        Disk thickness d, > 0 [m]
    reference_force : array_like
        :math:`F_0`, the force at x = h (flat disk), > 0 [N]

    Returns
    -------
    float or numpy.ndarray
        :math:`F = F_0\xi[(h/d)^2(\xi-1)(\xi/2-1) + 1]`, :math:`\xi = x/h` [N]

    Notes
    -----
    :math:`F_0 = \frac{4E}{1-\nu^2}\frac{hd^3}{KD_e^2}` with a factor K of the diameter ratio
    that the book does not give; pass :math:`F_0` directly. The book's remark that the spring
    is linear for h/d = 0.4 means nearly linear: the slope then runs from 1.16 to 0.92
    :math:`F_0/h` over :math:`0 \le \xi \le 1`; h/d = √2 gives zero slope at the flat position.

    Examples
    --------
    >>> round(belleville_force(0.5, 1.0, 2.5, 1.0), 12)   # h/d = 0.4, xi = 0.5
    0.53
    """
    args, (x, h, d, f0) = _belleville_args(deflection, cone_height, thickness, reference_force)
    xi = x / h
    r2 = (h / d) ** 2
    return _v.finish(f0 * xi * (r2 * (xi - 1.0) * (0.5 * xi - 1.0) + 1.0), *args)


def belleville_stiffness(deflection, cone_height, thickness, reference_force):
    r"""Local stiffness :math:`dF/dx` of a Belleville spring.

    Parameters
    ----------
    deflection : array_like
        Axial deflection x [m]
    cone_height : array_like
        Free cone height h, > 0 [m]
    thickness : array_like
        Disk thickness d, > 0 [m]
    reference_force : array_like
        Force at x = h, > 0 [N]

    Returns
    -------
    float or numpy.ndarray
        :math:`\frac{F_0}{h}[(h/d)^2(1.5\xi^2 - 3\xi + 1) + 1]` [N/m]

    Examples
    --------
    >>> belleville_stiffness(1.0, 1.0, 1.0 / 2 ** 0.5, 1.0)   # h/d = sqrt 2, flat
    0.0
    """
    args, (x, h, d, f0) = _belleville_args(deflection, cone_height, thickness, reference_force)
    xi = x / h
    r2 = (h / d) ** 2
    out = f0 / h * (r2 * (1.5 * xi * xi - 3.0 * xi + 1.0) + 1.0)
    return _v.finish(np.where(np.abs(out) < 1e-15 * f0 / h, 0.0, out), *args)


def crank_spring_torque(angle, stiffness, length):
    r"""Torque that holds a massless crank against a spring tied to its tip (Ex. 1.5.1).

    The crank (length l) and the spring's anchor are both a distance l from the pivot, and
    the spring is unloaded at length l. At the crank angle θ the spring is
    :math:`s = 2l\cos(\theta/2)` long and acts with the arm :math:`l\sin(\theta/2)`, so

    .. math:: \tau = kl^2\sin\frac\theta2\left(2\cos\frac\theta2 - 1\right),

    a nonlinear spring: :math:`kl^2\theta/2` near θ = 0, softening to its peak
    :math:`0.36901\,kl^2` at 65.07° and back to zero at 120°, where s = l.

    Parameters
    ----------
    angle : array_like
        Crank angle θ [rad]
    stiffness : array_like
        Spring stiffness k, > 0 [N/m]
    length : array_like
        Crank length l, > 0 [m]

    Returns
    -------
    float or numpy.ndarray
        The torque τ [N·m]

    Examples
    --------
    >>> round(crank_spring_torque(np.pi / 4, 1.0, 1.0), 6)
    0.324423
    """
    th = _v.real(angle, "angle")
    named, (k, ell) = _positives(stiffness=stiffness, length=length)
    th2, k2, l2 = _v.broadcast(angle=th, stiffness=k, length=ell)
    half = 0.5 * th2
    return _v.finish(k2 * l2**2 * np.sin(half) * (2.0 * np.cos(half) - 1.0), th, *named.values())


def _elements(values):
    if len(values) == 1 and np.ndim(values[0]) == 1:
        values = tuple(values[0])
    if len(values) == 0:
        raise ValueError("elements must hold at least one stiffness or damping coefficient; "
                         "got none")
    return [_v.nonnegative(v, f"element {i}") for i, v in enumerate(values)]


def in_series(*elements):
    r"""Equivalent of springs (or dashpots) in series, :math:`1/k = \sum 1/k_i`.

    Parameters
    ----------
    *elements : array_like
        Stiffnesses or damping coefficients, >= 0 (a 0 makes the array 0), or one 1-D
        sequence of them [N/m, N·m/rad, N·s/m or N·m·s/rad]

    Returns
    -------
    float or numpy.ndarray
        :math:`k_1k_2/(k_1+k_2)` for two (Eqs. 1.16, 1.18), in the elements' unit [same]

    Examples
    --------
    >>> in_series(1000.0, 3000.0)
    750.0
    """
    vals = np.broadcast_arrays(*_elements(elements))
    with np.errstate(divide="ignore"):
        inv = sum(1.0 / v for v in vals)
        out = np.where(np.any([v == 0 for v in vals], axis=0), 0.0, 1.0 / inv)
    return _v.finish(np.asarray(out), *vals)


def in_parallel(*elements):
    r"""Equivalent of springs (or dashpots) in parallel, :math:`k = \sum k_i` (Eqs. 1.17, 1.18).

    Parameters
    ----------
    *elements : array_like
        Stiffnesses or damping coefficients, >= 0, or one 1-D sequence of them
        [N/m, N·m/rad, N·s/m or N·m·s/rad]

    Returns
    -------
    float or numpy.ndarray
        The sum [same]

    Examples
    --------
    >>> in_parallel([1000.0, 3000.0])
    4000.0
    """
    vals = np.broadcast_arrays(*_elements(elements))
    return _v.finish(np.asarray(sum(vals)), *vals)


def coulomb_friction(relative_velocity, friction_force):
    r"""Coulomb friction force on a body, :math:`f = -\mu N\,\mathrm{sgn}(v_R)` (Section 1.8).

    Parameters
    ----------
    relative_velocity : array_like
        Sliding velocity :math:`v_R` of the body relative to the surface [m/s]
    friction_force : array_like
        :math:`\mu N`, >= 0 [N]

    Returns
    -------
    float or numpy.ndarray
        The friction force [N]; 0 at :math:`v_R = 0`, where the force is indeterminate in
        :math:`[-\mu N, \mu N]` (use :func:`coulomb_friction_saturated` for sticking).

    Examples
    --------
    >>> coulomb_friction(-0.2, 3.0)
    3.0
    """
    v = _v.real(relative_velocity, "relative_velocity")
    f = _v.nonnegative(friction_force, "friction_force")
    v2, f2 = _v.broadcast(relative_velocity=v, friction_force=f)
    return _v.finish(-f2 * np.sign(v2), v, f)


def coulomb_friction_saturated(applied_force, friction_force):
    r"""Friction that balances an applied force up to :math:`\mu N`: :math:`\mu N\,\mathrm{sat}(F/\mu N)`.

    Parameters
    ----------
    applied_force : array_like
        Tangential force trying to move the body F [N]
    friction_force : array_like
        :math:`\mu N`, >= 0 [N]

    Returns
    -------
    float or numpy.ndarray
        The friction force magnitude with the sign of F, opposing it (Eqs. 1.42, 1.43):
        F itself while :math:`|F| \le \mu N` (sticking), :math:`\mu N\,\mathrm{sgn}(F)` beyond [N]

    Examples
    --------
    >>> coulomb_friction_saturated([0.5, 2.0, -5.0], 1.0).tolist()
    [0.5, 1.0, -1.0]
    """
    F = _v.real(applied_force, "applied_force")
    f = _v.nonnegative(friction_force, "friction_force")
    F2, f2 = _v.broadcast(applied_force=F, friction_force=f)
    return _v.finish(np.clip(F2, -f2, f2), F, f)
