r"""Damping identification (Angeles, Section 2.3.2.1).

The logarithmic decrement of a free decay is :math:`\delta = \ln(x_k/x_{k+1})`, the
logarithm of the ratio of two successive peaks one damped period apart.
"""

from __future__ import annotations

import numpy as np

from . import _validation as _v

__all__ = ["decrement_from_damping_ratio", "damping_ratio_from_decrement"]

_TWO_PI = 2.0 * np.pi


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
    Angeles (2011), Eqs. 2.27 to 2.29; Examples 2.3.2 and 2.4.2.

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
