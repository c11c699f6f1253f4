"""Figures of mechlti's responses.

matplotlib is imported only here, and only through :class:`matplotlib.figure.Figure`:
no pyplot state machine, no backend selection, no rcParams or style changes. Every
function takes ``ax=None`` (or ``axes=None``), draws into a new figure when none is
given, and returns what it drew.
"""

from __future__ import annotations

import numpy as np

from . import sdof
from .systems import SecondOrderSystem

__all__ = ["new_axes", "save_figure", "plot_time_responses", "plot_unit_family"]


def new_axes(nrows: int = 1, *, figsize=(6.4, 4.8), sharex: bool = True):
    """A new figure with ``nrows`` stacked axes, made without pyplot.

    Parameters
    ----------
    nrows : int, optional
        Number of stacked axes.
    figsize : tuple of float, optional
        Figure size [in]
    sharex : bool, optional
        Share the time axis.

    Returns
    -------
    list of matplotlib.axes.Axes
    """
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, layout="constrained")
    axes = fig.subplots(nrows, 1, sharex=sharex, squeeze=False)[:, 0]
    return list(axes)


def _default_time(system: SecondOrderSystem) -> np.ndarray:
    """Three damped periods, cut to six time constants of the slowest mode."""
    z, wn = system.damping_ratio, system.natural_frequency
    if z < 1:
        horizon = 3 * 2 * np.pi / (wn * np.sqrt((1 - z) * (1 + z)))
        if z > 0:
            horizon = min(horizon, 6.0 / (z * wn))
    else:
        slow = 1.0 / (z + np.sqrt((z - 1) * (z + 1)))
        horizon = 6.0 / (slow * wn)
    return np.linspace(0.0, horizon, 1001)


def save_figure(figure, path) -> None:
    """Write a figure as PNG, atomically: the file is whole or absent.

    Parameters
    ----------
    figure : matplotlib.figure.Figure
        The figure.
    path : str or os.PathLike
        Target file; its folder must exist.
    """
    import os
    import tempfile

    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(suffix=".png", prefix=".mechlti-", dir=folder)
    try:
        with os.fdopen(fd, "wb") as fh:
            figure.savefig(fh, format="png", dpi=100)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def plot_time_responses(system: SecondOrderSystem, t=None, *, x0: float = 1.0, v0: float = 0.0,
                        axes=None):
    """Free, impulse and step responses of a second-order system, one panel each.

    Parameters
    ----------
    system : SecondOrderSystem
        The system.
    t : array_like, optional
        Times; by default three damped periods or six time constants of the slowest
        mode [s]
    x0 : float, optional
        Initial displacement of the free response [m]
    v0 : float, optional
        Initial velocity of the free response [m/s]
    axes : sequence of three matplotlib.axes.Axes, optional
        Where to draw; new axes in a new figure by default.

    Returns
    -------
    dict
        ``{"free": Line2D, "impulse": Line2D, "step": Line2D}``.
    """
    t = _default_time(system) if t is None else np.asarray(t, dtype=float)
    if axes is None:
        axes = new_axes(3, figsize=(6.4, 7.2))
    if len(axes) != 3:
        raise ValueError(f"axes must hold three Axes (free, impulse, step); got {len(axes)}")
    data = {
        "free": (system.free_response(t, x0, v0), f"free response, x0={x0:g} m, v0={v0:g} m/s",
                 "x [m]"),
        "impulse": (system.impulse_response(t), "unit impulse response", "x [m/(N s)]"),
        "step": (system.step_response(t), "unit step response", "x [m/N]"),
    }
    lines = {}
    for ax, (key, (y, title, ylabel)) in zip(axes, data.items(), strict=True):
        (lines[key],) = ax.plot(t, y)
        ax.set_title(title)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
    axes[0].figure.suptitle(
        f"m={system.mass:g} kg, c={system.damping:g} N s/m, k={system.stiffness:g} N/m "
        f"({system.regime}, zeta={system.damping_ratio:.4g})"
    )
    axes[-1].set_xlabel("t [s]")
    return lines


def plot_unit_family(kind: str, natural_frequency: float, damping_ratios, t, *, ax=None):
    """One unit response (impulse, step, ramp or doublet) for several damping ratios.

    Parameters
    ----------
    kind : {"impulse", "step", "ramp", "doublet"}
        Which unit response of :mod:`mechlti.sdof`.
    natural_frequency : float
        Undamped natural frequency [rad/s]
    damping_ratios : sequence of float
        Damping ratios, one curve each [-]
    t : array_like
        Times [s]
    ax : matplotlib.axes.Axes, optional
        Where to draw; a new figure by default.

    Returns
    -------
    list of matplotlib.lines.Line2D
    """
    funcs = {"impulse": sdof.impulse_response, "step": sdof.step_response,
             "ramp": sdof.ramp_response, "doublet": sdof.doublet_response}
    if kind not in funcs:
        raise ValueError(f"kind must be one of {tuple(funcs)}; got {kind!r}")
    t = np.asarray(t, dtype=float)
    if ax is None:
        (ax,) = new_axes(1)
    lines = [ax.plot(t, funcs[kind](natural_frequency, z, t), label=f"zeta = {z:g}")[0]
             for z in damping_ratios]
    ax.set_xlabel("t [s]")
    ax.set_ylabel(f"unit {kind} response")
    ax.set_title(f"{kind} response, omega_n = {natural_frequency:g} rad/s")
    ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)
    return lines
