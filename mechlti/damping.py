r"""Damping: conversions between its measures, and equivalent viscous dashpots.

One home for the formulas that relate the logarithmic decrement, the damping ratio, the
energy dissipated per cycle and the equivalent viscous, hysteretic and Coulomb damping
(Angeles, Sections 1.7, 2.3.2.1, 2.7.5, 2.9), and for the classification of a damping
ratio into the four regimes. Every function that takes a frequency and an amplitude takes
them in that order. Estimation from measured records lives in :mod:`mechlti.identify`.
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np

from . import _validation as _v

__all__ = [
    "Regime",
    "regime",
    "decrement_from_damping_ratio",
    "damping_ratio_from_decrement",
    "energy_per_cycle",
    "damping_from_energy",
    "hysteretic_coefficient",
    "hysteretic_equivalent_damping",
    "coulomb_equivalent_damping",
]

#: The four damping regimes, as :func:`regime` names them.
Regime = Literal["undamped", "underdamped", "critically damped", "overdamped"]

_TWO_PI = 2.0 * np.pi
# damping ratios within this relative distance of 1 count as critically damped
CRITICAL_TOLERANCE = 4 * np.finfo(float).eps


def regime(damping_ratio) -> Regime:
    """The damping regime of a damping ratio.

    Parameters
    ----------
    damping_ratio : float
        Damping ratio, >= 0 [-]

    Returns
    -------
    str
        ``"undamped"`` (ζ = 0), ``"underdamped"``, ``"critically damped"`` (ζ within four
        rounding units of 1) or ``"overdamped"``.

    Examples
    --------
    >>> regime(0.0), regime(0.3), regime(1.0 + 1e-16), regime(2.0)
    ('undamped', 'underdamped', 'critically damped', 'overdamped')
    """
    z = _v.scalar(damping_ratio, "damping_ratio", _v.nonnegative)
    if z == 0.0:
        return "undamped"
    if abs(z - 1.0) <= CRITICAL_TOLERANCE:
        return "critically damped"
    return "underdamped" if z < 1 else "overdamped"


def fastest_rate(natural_frequency: float, damping_ratio: float) -> float:
    r"""Largest modulus of the two eigenvalues of a second-order system [rad/s].

    :math:`\omega_n` when ζ <= 1; :math:`(\zeta + \sqrt{\zeta^2-1})\,\omega_n` otherwise.
    Private to the package (no validation).
    """
    z = damping_ratio
    if z <= 1.0:
        return natural_frequency
    return (z + math.sqrt(z - 1.0) * math.sqrt(z + 1.0)) * natural_frequency


def decrement_from_damping_ratio(damping_ratio, *, approximate: bool = False):
    r"""Logarithmic decrement of an underdamped system.

    Parameters
    ----------
    damping_ratio : array_like
        Damping ratio :math:`\zeta`, in [0, 1) [-]
    approximate : bool, optional
        Use the small-damping form :math:`\delta \approx 2\pi\zeta` (Eq. 2.28).

    Returns
    -------
    float or numpy.ndarray
        Logarithmic decrement :math:`\delta` [-]

    Notes
    -----
    :math:`\delta = \zeta\omega_n T_d = 2\pi\zeta/\sqrt{1-\zeta^2}` (Eq. 2.26): it depends
    on neither :math:`\omega_n` nor the initial conditions. A system with
    :math:`\zeta \ge 1` does not oscillate and has no decrement.

    References
    ----------
    Angeles (2011), Eqs. 2.26, 2.28.

    Examples
    --------
    >>> round(decrement_from_damping_ratio(0.1), 10)
    0.6314838834
    """
    z0 = _v.nonnegative(damping_ratio, "damping_ratio")
    if np.any(z0 >= 1):
        bad = z0[z0 >= 1] if z0.ndim else z0
        raise ValueError(
            "damping_ratio must be < 1 for a logarithmic decrement (a system with "
            f"damping_ratio >= 1 does not oscillate); got {float(np.ravel(bad)[0])!r}"
        )
    if approximate:
        out = _TWO_PI * z0  # Eq. 2.28
    else:
        out = _TWO_PI * z0 / np.sqrt((1.0 - z0) * (1.0 + z0))  # Eq. 2.26
    return _v.finish(np.asarray(out), z0)


def damping_ratio_from_decrement(decrement, *, approximate: bool = False):
    r"""Damping ratio from a logarithmic decrement.

    Parameters
    ----------
    decrement : array_like
        Logarithmic decrement :math:`\delta`, >= 0 [-]
    approximate : bool, optional
        Use the small-damping form :math:`\zeta \approx \delta/(2\pi)` (Eq. 2.28).

    Returns
    -------
    float or numpy.ndarray
        Damping ratio :math:`\zeta` [-]

    Notes
    -----
    :math:`\zeta = \delta/\sqrt{(2\pi)^2 + \delta^2}` (Eq. 2.27). With peaks N cycles
    apart, :math:`\delta = \ln(x_k/x_{k+N})/N` (Eq. 2.29).

    References
    ----------
    Angeles (2011), Eqs. 2.27 to 2.29; Ex. 2.3.2 and 2.4.2.

    Examples
    --------
    Landing gear, Ex. 2.3.2: the second peak is 5 % of the first.

    >>> round(damping_ratio_from_decrement(np.log(20.0)), 4)
    0.4304
    """
    d0 = _v.nonnegative(decrement, "decrement")
    if approximate:
        out = d0 / _TWO_PI  # Eq. 2.28
    else:
        out = d0 / np.hypot(_TWO_PI, d0)  # Eq. 2.27
    return _v.finish(np.asarray(out), d0)


def hysteretic_coefficient(energy_per_cycle, amplitude):
    r"""Hysteretic damping coefficient :math:`\alpha = E/A^2` from measured energy per cycle.

    Parameters
    ----------
    energy_per_cycle : array_like
        Energy dissipated per cycle, >= 0 [J]
    amplitude : array_like
        Deformation amplitude, > 0 [m]

    Returns
    -------
    float or numpy.ndarray
        α in :math:`E_c = \alpha A^2` [N/m]; the equivalent dashpot at frequency ω is
        :math:`\alpha/(\pi\omega)` (:func:`hysteretic_equivalent_damping`).

    References
    ----------
    Angeles (2011), Section 1.7, Eqs. 1.40a, 1.41.

    Examples
    --------
    >>> hysteretic_coefficient(0.5, 0.1)
    50.0
    """
    e = _v.nonnegative(energy_per_cycle, "energy_per_cycle")
    a = _v.positive(amplitude, "amplitude")
    e, a = _v.broadcast(energy_per_cycle=e, amplitude=a)
    out = _v.in_range("hysteretic_coefficient", lambda e, a: e / a / a,
                      energy_per_cycle=e, amplitude=a)
    return _v.finish(out, e, a)


def energy_per_cycle(damping, frequency, amplitude):
    r"""Energy a dashpot dissipates per cycle of harmonic motion, :math:`E = \pi c\omega M^2`.

    Parameters
    ----------
    damping : array_like
        Viscous damping coefficient c, >= 0 [N·s/m]
    frequency : array_like
        Angular frequency ω of the motion, >= 0 [rad/s]
    amplitude : array_like
        Displacement amplitude M, >= 0 [m]

    Returns
    -------
    float or numpy.ndarray
        Energy per cycle [J]

    References
    ----------
    Angeles (2011), Eqs. 1.40b, 2.150 to 2.155.

    Examples
    --------
    >>> round(energy_per_cycle(2.0, 3.0, 0.1), 7)
    0.1884956
    """
    c = _v.nonnegative(damping, "damping")
    w = _v.nonnegative(frequency, "frequency")
    m = _v.nonnegative(amplitude, "amplitude")
    c, w, m = _v.broadcast(damping=c, frequency=w, amplitude=m)
    out = _v.in_range("energy_per_cycle", lambda c, w, m: np.pi * c * w * m * m,  # Eq. 2.155
                      damping=c, frequency=w, amplitude=m)
    return _v.finish(out, c, w, m)


def damping_from_energy(energy_per_cycle, frequency, amplitude):
    r"""Equivalent viscous damping from measured energy per cycle, :math:`c = E/(\pi\omega M^2)`.

    Parameters
    ----------
    energy_per_cycle : array_like
        Energy dissipated per cycle, >= 0 [J]
    frequency : array_like
        Angular frequency of the motion, > 0 [rad/s]
    amplitude : array_like
        Displacement amplitude, > 0 [m]

    Returns
    -------
    float or numpy.ndarray
        Equivalent damping coefficient [N·s/m]

    Notes
    -----
    The book's damping-identification formula, Eq. 2.155 solved for c.

    References
    ----------
    Angeles (2011), Eq. 2.155.

    Examples
    --------
    >>> round(damping_from_energy(0.1884955592, 3.0, 0.1), 9)
    2.0
    """
    e = _v.nonnegative(energy_per_cycle, "energy_per_cycle")
    w = _v.positive(frequency, "frequency")
    m = _v.positive(amplitude, "amplitude")
    e, w, m = _v.broadcast(energy_per_cycle=e, frequency=w, amplitude=m)
    out = _v.in_range("damping", lambda e, w, m: e / (np.pi * w) / m / m,
                      energy_per_cycle=e, frequency=w, amplitude=m)
    return _v.finish(out, e, w, m)


def hysteretic_equivalent_damping(hysteretic_coefficient, frequency):
    r"""Dashpot equivalent to hysteretic damping :math:`E = \alpha A^2`: :math:`c = \alpha/(\pi\omega)`.

    Parameters
    ----------
    hysteretic_coefficient : array_like
        :math:`\alpha` in :math:`E_c = \alpha A^2`, measured, >= 0 [N/m]
    frequency : array_like
        Angular frequency of the motion, > 0 [rad/s]

    Returns
    -------
    float or numpy.ndarray
        Equivalent viscous damping coefficient [N·s/m]

    References
    ----------
    Angeles (2011), Section 1.7, Eqs. 1.40a, 1.41.

    Examples
    --------
    >>> import numpy as np
    >>> round(hysteretic_equivalent_damping(np.pi * 6.0, 3.0), 12)
    2.0
    """
    a = _v.nonnegative(hysteretic_coefficient, "hysteretic_coefficient")
    w = _v.positive(frequency, "frequency")
    a, w = _v.broadcast(hysteretic_coefficient=a, frequency=w)
    out = _v.in_range("equivalent damping", lambda a, w: a / np.pi / w,  # Eq. 1.41
                      hysteretic_coefficient=a, frequency=w)
    return _v.finish(out, a, w)



def coulomb_equivalent_damping(friction_force, frequency, amplitude):
    r"""Viscous damping that dissipates as much per cycle as Coulomb friction, :math:`4\mu N/(\pi\omega A)`.

    Parameters
    ----------
    friction_force : array_like
        Friction force :math:`\mu N`, >= 0 [N]
    frequency : array_like
        Angular frequency of the motion, > 0 [rad/s]
    amplitude : array_like
        Amplitude of the motion, > 0 [m]

    Returns
    -------
    float or numpy.ndarray
        Equivalent damping coefficient [N·s/m]

    Notes
    -----
    Friction dissipates :math:`4\mu N A` per cycle; a dashpot :math:`\pi c\omega A^2`
    (Eq. 2.155). Equating them gives :math:`c_{eq}`, which grows as the amplitude falls.

    Examples
    --------
    >>> import numpy as np
    >>> round(coulomb_equivalent_damping(1.0, 10.0, 0.1) * np.pi, 12)
    4.0
    """
    fr = _v.nonnegative(friction_force, "friction_force")
    w = _v.positive(frequency, "frequency")
    a = _v.positive(amplitude, "amplitude")
    fr, w, a = _v.broadcast(friction_force=fr, frequency=w, amplitude=a)
    out = _v.in_range("equivalent damping", lambda f, w, a: 4.0 * f / (np.pi * w) / a,
                      friction_force=fr, frequency=w, amplitude=a)
    return _v.finish(out, fr, w, a)

