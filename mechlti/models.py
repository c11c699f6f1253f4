r"""Ready-made Lagrange models of the systems of Angeles, Chapter 1.

Each function returns a :class:`mechlti.lagrange.LagrangeModel` built from the kinematics
(positions of the mass centres, rolling constraints, spring lengths), not from the book's
printed energies, so that the tests can hold the book's equations against them. Parameters
are positive sympy symbols, addressed by name in the dicts the model's methods take:

>>> from mechlti import models
>>> crane = models.overhead_crane()
>>> [str(p) for p in crane.parameters]
['M', 'c', 'g', 'l', 'm']
>>> crane.coordinate_names, [str(u) for u in crane.inputs]
(('theta',), ['u(t)'])

This module uses sympy; ``import mechlti`` does not import it.

======================  ====================================  =============================
function                system                                book examples
======================  ====================================  =============================
crank_dashpot           crank with a dashpot (first order)    1.6.2 (and 1.5.1's geometry)
epicyclic_train         arm and planet in a fixed ring gear   1.6.3, 1.9.5
locomotive_wheels       two wheels and a coupler bar          1.6.4
overhead_crane          rod hanging from a moving cart        1.6.5, 1.6.6, 1.9.1, 1.10.1
eccentric_plate         plate rolling on a pin                1.6.1, 1.6.7, 1.9.3, 1.10.3
actuator                link lifted by a spring-dashpot-ram   1.6.8, 1.9.2, 1.10.2
control_surface         bar on a slider, spring and dashpot   1.6.9
hydraulic_clutch        fluid clutch on an elastic shaft      1.6.10
clutch_rotor            fluid clutch driving a rotor          1.6.11
motor_cam               cam on an elastic shaft, dry contact  1.8.1, 1.8.2
rack_and_pinion         pinion rolling on a rack              1.9.4
hanging_mass            mass on a spring and dashpot          1.10.4
======================  ====================================  =============================
"""

from __future__ import annotations

import sympy as sp
from sympy.physics.mechanics import dynamicsymbols

from .lagrange import LagrangeModel

__all__ = ["crank_dashpot", "epicyclic_train", "locomotive_wheels", "overhead_crane",
           "eccentric_plate", "actuator", "control_surface", "hydraulic_clutch",
           "clutch_rotor", "motor_cam", "rack_and_pinion", "hanging_mass"]

t = dynamicsymbols._t


def _positive(names: str):
    return sp.symbols(names, positive=True)


def _speed2(x, y):
    return sp.diff(x, t) ** 2 + sp.diff(y, t) ** 2


def crank_dashpot() -> LagrangeModel:
    r"""Massless crank of length l whose tip is tied to a dashpot c anchored a distance l
    from the pivot, driven by a torque τ(t) (Ex. 1.6.2; the geometry of Ex. 1.5.1).

    The dashpot's length is :math:`s = 2l\cos(\theta/2)`, so :math:`\Delta = \tfrac12 c\dot s^2`
    and the damping depends on the configuration. No mass: a first-order model in θ.
    """
    th = dynamicsymbols("theta")
    tau = dynamicsymbols("tau")
    ell, c = _positive("l c")
    s = 2 * ell * sp.cos(th / 2)
    return LagrangeModel([th], 0, 0, c * sp.diff(s, t) ** 2 / 2, power=tau * th.diff(t))


def epicyclic_train() -> LagrangeModel:
    r"""Arm of length a - b (slender rod, mass m) carrying a planet disk (mass M, radius b)
    that rolls inside a fixed ring gear of radius a; horizontal plane, no gravity
    (Ex. 1.6.3 and 1.9.5).

    Rolling at the contact point gives the planet's rate :math:`\omega_P = -(a-b)\dot\theta/b`
    and its rate relative to the arm :math:`-a\dot\theta/b`. The joint dampers are
    :math:`c_C` on the arm's rate and :math:`c_O` on the planet's relative rate, the labels
    as the book prints them.
    """
    th = dynamicsymbols("theta")
    m, M, a, b, cO, cC = _positive("m M a b c_O c_C")
    thd = th.diff(t)
    wP = -(a - b) / b * thd
    T = (m * (a - b) ** 2 / 3 * thd**2 / 2 + M * ((a - b) * thd) ** 2 / 2
         + (M * b**2 / 2) * wP**2 / 2)
    D = cC * thd**2 / 2 + cO * (wP - thd) ** 2 / 2
    return LagrangeModel([th], T, 0, D)


def locomotive_wheels() -> LagrangeModel:
    r"""Two wheels (uniform disks, mass m, radius a) rolling on a rail, joined by a coupler
    bar (mass M) pinned at a distance b from their centres; viscous pins c (Ex. 1.6.4).

    θ is the wheels' angle, the pins above the centres at θ = 0. The bar translates with
    the pins, at :math:`(a\theta + b\sin\theta,\ b\cos\theta)`; each pin turns at -θ̇
    relative to the bar.
    """
    th = dynamicsymbols("theta")
    m, M, a, b, c, g = _positive("m M a b c g")
    thd = th.diff(t)
    wheel = m * (a * thd) ** 2 / 2 + (m * a**2 / 2) * thd**2 / 2
    T = 2 * wheel + M * _speed2(a * th + b * sp.sin(th), b * sp.cos(th)) / 2
    V = M * g * b * sp.cos(th)
    return LagrangeModel([th], T, V, 2 * (c * thd**2 / 2))


def overhead_crane(motor: bool = False) -> LagrangeModel:
    r"""Slender rod (mass m, length l) pinned to a cart (mass M) whose position u(t) is
    prescribed; a rotational dashpot c at the pin (Ex. 1.6.5), and with ``motor`` a torque
    τ(t) there too (Ex. 1.6.6).

    The rod's centre is at :math:`(u - \tfrac l2\sin\theta,\ -\tfrac l2\cos\theta)`, the sign
    of x following the book's figure (its :math:`-l\cos\theta\,\dot u\dot\theta` term).

    Parameters
    ----------
    motor : bool, optional
        Add the motor torque τ(t), a force-driven input [-]
    """
    th, u = dynamicsymbols("theta u")
    M, m, ell, c, g = _positive("M m l c g")
    x, y = u - ell / 2 * sp.sin(th), -ell / 2 * sp.cos(th)
    T = M * u.diff(t) ** 2 / 2 + m * _speed2(x, y) / 2 + (m * ell**2 / 12) * th.diff(t) ** 2 / 2
    power = dynamicsymbols("tau") * th.diff(t) if motor else 0
    return LagrangeModel([th], T, m * g * y, c * th.diff(t) ** 2 / 2, power=power)


def eccentric_plate() -> LagrangeModel:
    r"""Plate (mass m, centroidal inertia :math:`I_C`) with a circular bore of radius a,
    rolling without slip on a fixed pin of radius b < a; its mass centre C lies a distance
    d from the bore's centre O (Ex. 1.6.7; Ex. 1.6.1 for the kinematics).

    ψ is the plate's angle, θ that of the line from the pin's centre to O. Rolling gives
    :math:`a\dot\psi = (a-b)\dot\theta` (Ex. 1.6.1), so :math:`\theta = a\psi/(a-b)`, and C is
    at :math:`((a-b)\sin\theta + d\sin\psi,\ -(a-b)\cos\theta - d\cos\psi)`. Friction at the
    contact does no work.
    """
    psi = dynamicsymbols("psi")
    m, IC, a, b, d, g = _positive("m I_C a b d g")
    th = a / (a - b) * psi
    x = (a - b) * sp.sin(th) + d * sp.sin(psi)
    y = -(a - b) * sp.cos(th) - d * sp.cos(psi)
    T = m * _speed2(x, y) / 2 + IC * psi.diff(t) ** 2 / 2
    return LagrangeModel([psi], T, m * g * y)


def actuator() -> LagrangeModel:
    r"""Slender link AB (mass m, length a) turning about A, lifted by a spring k, a dashpot c
    and a hydraulic ram F(t) in parallel along a line of length :math:`s = 2a\sin(\theta/2)`;
    the spring is unloaded at s = a (Ex. 1.6.8).
    """
    th = dynamicsymbols("theta")
    F = dynamicsymbols("F")
    m, a, k, c, g = _positive("m a k c g")
    s = 2 * a * sp.sin(th / 2)
    sd = sp.diff(s, t)
    T = (m * a**2 / 3) * th.diff(t) ** 2 / 2
    V = m * g * a / 2 * sp.cos(th) + k * (s - a) ** 2 / 2
    return LagrangeModel([th], T, V, c * sd**2 / 2, power=F * sd)


def control_surface() -> LagrangeModel:
    r"""Aircraft control surface: slender bar (mass m, length l) on a massless slider whose
    position u(t) a stepper motor prescribes, a torque τ(t) on the bar, and a spring k and
    dashpot c in parallel of length :math:`s = u - l\sin\theta`, unloaded at u = l, θ = 0
    (Ex. 1.6.9). The kinematics are those of :func:`overhead_crane` with M = 0.
    """
    th, u, tau = dynamicsymbols("theta u tau")
    m, ell, k, c, g = _positive("m l k c g")
    x, y = u - ell / 2 * sp.sin(th), -ell / 2 * sp.cos(th)
    T = m * _speed2(x, y) / 2 + (m * ell**2 / 12) * th.diff(t) ** 2 / 2
    s = u - ell * sp.sin(th)
    V = m * g * y + k * (s - ell) ** 2 / 2
    return LagrangeModel([th], T, V, c * sp.diff(s, t) ** 2 / 2, power=tau * th.diff(t))


def hydraulic_clutch() -> LagrangeModel:
    r"""Fluid clutch (dashpot c) between a disk driven at the rate ω(t) and a disk on an
    elastic shaft (torsional stiffness k) clamped to a wall; no inertia (Ex. 1.6.10). A
    first-order model: :math:`c\dot\theta + k\theta = c\,\omega(t)`.
    """
    th, w = dynamicsymbols("theta omega")
    k, c = _positive("k c")
    return LagrangeModel([th], 0, k * th**2 / 2, c * (w - th.diff(t)) ** 2 / 2)


def clutch_rotor() -> LagrangeModel:
    r"""Fluid clutch (dashpot c) driving a rotor of inertia J on a rigid shaft from a disk
    turning at ω(t) (Ex. 1.6.11): :math:`J\ddot\theta + c\dot\theta = c\,\omega(t)`.
    """
    th, w = dynamicsymbols("theta omega")
    J, c = _positive("J c")
    return LagrangeModel([th], J * th.diff(t) ** 2 / 2, 0, c * (th.diff(t) - w) ** 2 / 2)


def motor_cam() -> LagrangeModel:
    r"""Eccentric circular cam (radius a, eccentricity e, inertia :math:`J_O`) driven
    through an elastic shaft (stiffness k) whose far end turns by the prescribed θ(t),
    against a massless flat-faced follower pressed with the constant force N; dry friction
    μ at the contact (Ex. 1.8.1 and 1.8.2).

    The follower sits at :math:`s = a + e\sin\psi`; the sliding speed at the contact is
    :math:`(a + e\sin\psi)\dot\psi`, so the Coulomb dissipation function is
    :math:`\mu N(a + e\sin\psi)|\dot\psi|` (a > e keeps the factor positive).
    """
    psi, th = dynamicsymbols("psi theta")
    J, k, N, e, a, mu = _positive("J_O k N e a mu")
    s = a + e * sp.sin(psi)
    return LagrangeModel([psi], J * psi.diff(t) ** 2 / 2, k * (psi - th) ** 2 / 2,
                         mu * N * s * sp.Abs(psi.diff(t)), power=-N * sp.diff(s, t))


def rack_and_pinion() -> LagrangeModel:
    r"""Pinion (mass m, centroidal inertia I, radius a) rolling on a horizontal rack
    (Ex. 1.9.4): every configuration is an equilibrium.
    """
    th = dynamicsymbols("theta")
    m, inertia, a = _positive("m I a")
    return LagrangeModel([th], (m * a**2 + inertia) * th.diff(t) ** 2 / 2)


def hanging_mass(coordinate: str = "unloaded") -> LagrangeModel:
    r"""Mass m hanging from a ceiling on a spring k and a dashpot c, coordinate downward
    (Ex. 1.10.4).

    Parameters
    ----------
    coordinate : {"unloaded", "equilibrium"}, optional
        Measure the displacement from the unloaded spring (ξ; the equilibrium is
        ξ = mg/k) or from the static equilibrium (x; the weight drops out) [-]
    """
    m, k, c, g = _positive("m k c g")
    if coordinate == "unloaded":
        q = dynamicsymbols("xi")
        V = k * q**2 / 2 - m * g * q
    elif coordinate == "equilibrium":
        q = dynamicsymbols("x")
        V = k * (q + m * g / k) ** 2 / 2 - m * g * (q + m * g / k)
    else:
        raise ValueError(f"coordinate must be 'unloaded' or 'equilibrium'; got {coordinate!r}")
    return LagrangeModel([q], m * q.diff(t) ** 2 / 2, V, c * q.diff(t) ** 2 / 2)
