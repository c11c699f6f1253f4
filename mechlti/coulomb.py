r"""Mass and spring with Coulomb (dry) friction (Angeles, Section 2.9).

:math:`m\ddot x + kx = -\mu N\,\mathrm{sgn}(\dot x)` (Eq. 2.215) is piecewise linear: between
two stops the mass is an undamped oscillator about the shifted centre
:math:`-\Delta\,\mathrm{sgn}(\dot x)`, :math:`\Delta = \mu N/k`. Each half cycle takes
:math:`\pi/\omega_n`; started from rest, the stops are at
:math:`x_i = (-1)^i(x_0 - 2i\Delta)` (end of Section 2.9): the amplitude falls by :math:`4\Delta` per
cycle, linearly, not exponentially. Motion ends at the first stop inside the stick band
:math:`|x| \le \Delta`, where the spring can no longer overcome friction (one friction
coefficient, static equal to kinetic, as in the book).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from . import _validation as _v
from ._result import Result

__all__ = [
    "CoulombResponse",
    "coulomb_response",
    "coulomb_rest_positions",
    "coulomb_decay_per_cycle",
]


@dataclass(frozen=True, eq=False)
class CoulombResponse(Result):
    """Response of the mass-spring with Coulomb friction.

    Attributes
    ----------
    t : numpy.ndarray
        Times [s]
    displacement : numpy.ndarray
        x(t) [m]
    velocity : numpy.ndarray
        x'(t) [m/s]
    rest_positions : numpy.ndarray
        Positions at the successive stops, the final one last [m]
    rest_times : numpy.ndarray
        Times of the stops [s]
    half_cycles : int
        Number of half cycles of motion before the final rest [-]
    final_position : float
        Where the mass stays, inside the stick band [m]
    stop_time : float
        When it stops for good (0 if it never moves) [s]
    """

    t: np.ndarray
    displacement: np.ndarray
    velocity: np.ndarray
    rest_positions: np.ndarray
    rest_times: np.ndarray
    half_cycles: int
    final_position: float
    stop_time: float

    _units = {"final_position": "m", "stop_time": "s"}


def _parameters(mass, stiffness, friction_force, x0, v0):
    m = _v.scalar(mass, "mass", _v.positive)
    k = _v.scalar(stiffness, "stiffness", _v.positive)
    fr = _v.scalar(friction_force, "friction_force", _v.nonnegative)
    return m, k, fr, _v.scalar(x0, "x0"), _v.scalar(v0, "v0")


_MAX_HALF_CYCLES = 10_000_000


class _Motion(NamedTuple):
    """The half cycles of a Coulomb-damped motion and where it ends."""

    natural_frequency: float
    stick_half_width: float  # friction_force / stiffness
    segments: list  # (start time, start x, start v, centre) of each half cycle
    stops: np.ndarray
    stop_times: np.ndarray
    end_time: float
    end_position: float


def _segments(m, k, fr, x0, v0) -> _Motion:
    """Half cycles: (start time, start x, start v, centre), then the final rest."""
    wn = math.sqrt(k / m)
    delta = fr / k
    t, x, v = 0.0, x0, v0
    segments = []
    stops, times = [], []
    while True:
        if v == 0.0:
            if abs(x) <= delta:  # the spring cannot overcome friction
                break
            direction = -math.copysign(1.0, x)
        else:
            direction = math.copysign(1.0, v)
        centre = -direction * delta  # friction -mu N sgn(v) shifts the equilibrium
        if delta == 0.0 and len(segments) > 0:
            break  # no friction: one segment describes the whole motion
        amp = math.hypot(x - centre, v / wn)
        phi = math.atan2(v / wn, x - centre)  # x - centre = amp cos(wn s - phi)
        # next zero of the velocity -wn amp sin(wn s - phi), s > 0
        if phi > 0:
            dur = phi / wn
        elif phi < 0:
            dur = (phi + math.pi) / wn
        else:
            dur = math.pi / wn
        segments.append((t, x, v, centre))
        if delta == 0.0:
            break
        t += dur
        x = centre + direction * amp  # the extreme reached in this direction
        v = 0.0
        stops.append(x)
        times.append(t)
        if len(stops) > _MAX_HALF_CYCLES:
            raise ValueError("friction_force is too small for the motion to stop within "
                             f"{_MAX_HALF_CYCLES} half cycles")
    return _Motion(wn, delta, segments, np.array(stops), np.array(times), t, x)


def coulomb_response(mass, stiffness, friction_force, t, x0, v0=0.0) -> CoulombResponse:
    r"""Exact, piecewise-linear response of :math:`m\ddot x + kx = -\mu N\,\mathrm{sgn}(\dot x)`.

    Parameters
    ----------
    mass : float
        Mass m, > 0 [kg]
    stiffness : float
        Stiffness k, > 0 [N/m]
    friction_force : float
        Friction force :math:`\mu N`, >= 0 [N]
    t : array_like
        Times; the response is the initial state for t <= 0 [s]
    x0 : float
        Initial displacement [m]
    v0 : float, optional
        Initial velocity [m/s]

    Returns
    -------
    CoulombResponse

    Notes
    -----
    Half cycle by half cycle: with direction :math:`s = \mathrm{sgn}(\dot x)` (or
    :math:`-\mathrm{sgn}(x)` from rest), :math:`x = c + (x_i - c)\cos\omega_n\tau +
    (v_i/\omega_n)\sin\omega_n\tau` about :math:`c = -s\Delta` (Eqs. 2.217 to 2.220), up to the
    next zero of the velocity; there the mass stays if :math:`|x| \le \Delta`. From rest the
    stops are :math:`x_i = (-1)^i(x_0 - 2i\Delta)` at :math:`t_i = i\pi/\omega_n` (end of Section 2.9); a
    non-zero initial velocity and starts inside the stick band are handled the same way.
    ``t`` comes before ``x0`` and ``v0`` so that ``v0`` can keep its default.

    References
    ----------
    Angeles (2011), Section 2.9, Eqs. 2.215 to 2.220.

    Examples
    --------
    m = 1 kg, k = 100 N/m, :math:`\mu N` = 1 N, x0 = 0.105 m: five half cycles, from the
    stop rule of Section 2.9.

    >>> r = coulomb_response(1.0, 100.0, 1.0, [0.0], 0.105)
    >>> r.rest_positions.round(6).tolist(), r.half_cycles, round(r.stop_time, 6)
    ([-0.085, 0.065, -0.045, 0.025, -0.005], 5, 1.570796)
    """
    m, k, fr, x0, v0 = _parameters(mass, stiffness, friction_force, x0, v0)
    t0 = _v.real(t, "t")
    motion = _segments(m, k, fr, x0, v0)
    wn, segments, stops, times = (motion.natural_frequency, motion.segments, motion.stops,
                                  motion.stop_times)
    t_end, x_end = motion.end_time, motion.end_position
    x = np.full(t0.shape, x0, dtype=float)
    v = np.full(t0.shape, v0 if segments else 0.0, dtype=float)
    if segments:
        starts = np.array([seg[0] for seg in segments])
        idx = np.searchsorted(starts, t0, side="right") - 1
        moving = (t0 > 0) & ((t0 < t_end) if fr > 0 else True)
        seg = np.array(segments)
        ts, xs, vs, cs = (seg[np.clip(idx, 0, None), j] for j in range(4))
        tau = t0 - ts
        xm = cs + (xs - cs) * np.cos(wn * tau) + vs / wn * np.sin(wn * tau)
        vm = -wn * (xs - cs) * np.sin(wn * tau) + vs * np.cos(wn * tau)
        x = np.where(moving, xm, x)
        v = np.where(moving, vm, v)
        if fr > 0:
            x = np.where(t0 >= t_end, x_end, x)
            v = np.where(t0 >= t_end, 0.0, v)
    return CoulombResponse(t0, x, v, stops, times, int(stops.size), float(x_end),
                           float(t_end if fr > 0 else math.inf) if segments else 0.0)


def coulomb_rest_positions(mass, stiffness, friction_force, x0, v0=0.0):
    r"""Stop positions and times of the mass-spring with Coulomb friction.

    Parameters
    ----------
    mass : float
        Mass, > 0 [kg]
    stiffness : float
        Stiffness, > 0 [N/m]
    friction_force : float
        Friction force :math:`\mu N`, > 0 [N]
    x0 : float
        Initial displacement [m]
    v0 : float, optional
        Initial velocity [m/s]

    Returns
    -------
    tuple of numpy.ndarray
        Positions [m] and times [s] of the successive stops, the final rest last; empty
        when the mass never moves.

    Notes
    -----
    From rest, :math:`x_i = (-1)^i(x_0 - 2i\Delta)`, :math:`t_i = i\pi/\omega_n`, for
    :math:`i = 1 .. F` with :math:`F = \lceil(|x_0|/\Delta - 1)/2\rceil` when
    :math:`|x_0| > \Delta` (the stop rule of Section 2.9, formalised).

    Examples
    --------
    >>> x, t = coulomb_rest_positions(1.0, 100.0, 1.0, 0.035)
    >>> x.round(6).tolist()
    [-0.015, -0.005]
    """
    m, k, fr, x0, v0 = _parameters(mass, stiffness, friction_force, x0, v0)
    if fr == 0.0:
        raise ValueError("friction_force must be > 0 for the motion to stop; got 0.0")
    motion = _segments(m, k, fr, x0, v0)
    stops, times = motion.stops, motion.stop_times
    return stops, times


def coulomb_decay_per_cycle(stiffness, friction_force):
    r"""Amplitude lost per full cycle, :math:`4\mu N/k` (2Δ per half cycle).

    Parameters
    ----------
    stiffness : array_like
        Stiffness, > 0 [N/m]
    friction_force : array_like
        Friction force :math:`\mu N`, >= 0 [N]

    Returns
    -------
    float or numpy.ndarray
        Amplitude decrement per cycle [m]

    Examples
    --------
    >>> coulomb_decay_per_cycle(100.0, 1.0)
    0.04
    """
    k = _v.positive(stiffness, "stiffness")
    fr = _v.nonnegative(friction_force, "friction_force")
    k, fr = _v.broadcast(stiffness=k, friction_force=fr)
    return _v.finish(4.0 * fr / k, k, fr)


