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

__all__ = [
    "new_axes",
    "save_figure",
    "plot_time_responses",
    "plot_unit_family",
    "plot_magnification_family",
    "plot_design",
    "plot_decay_fit",
    "plot_frf_fit",
    "plot_stabilisation",
    "plot_mode_shapes",
    "plot_frf_matrix",
]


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
    axes[0].figure.suptitle(  # two short lines, so that the title fits the figure's width
        f"m = {system.mass:.4g} kg, c = {system.damping:.4g} N s/m, k = {system.stiffness:.4g} N/m"
        f"\n{system.regime}, ζ = {system.damping_ratio:.4g}", fontsize="medium")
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
    # displacement per unit input of force per unit mass, with its unit
    units = {"impulse": "s", "step": "s²", "ramp": "s³", "doublet": "-"}
    if kind not in funcs:
        raise ValueError(f"kind must be one of {tuple(funcs)}; got {kind!r}")
    t = np.asarray(t, dtype=float)
    if ax is None:
        (ax,) = new_axes(1)
    lines = [ax.plot(t, funcs[kind](natural_frequency, z, t), label=f"ζ = {z:g}")[0]
             for z in damping_ratios]
    ax.set_xlabel("t [s]")
    ax.set_ylabel(f"x per unit {kind} of F/m [{units[kind]}]")
    ax.set_title(f"{kind} response, ωn = {natural_frequency:g} rad/s")
    # beside the axes, never over the curves
    ax.legend(fontsize="small", loc="center left", bbox_to_anchor=(1.02, 0.5))
    ax.grid(True, alpha=0.3)
    return lines


# Figures of Section 2.7: which normalised magnification, and its phase
_FAMILIES = {
    "displacement": ("magnification factor μ (Fig. 2.38)", 0),
    "accelerometer": ("accelerometer μ_A (Fig. 2.38)", 0),
    "velocity meter": ("velocity meter μ_V (Fig. 2.43)", 1),
    "seismograph": ("seismograph μ_Y (Fig. 2.45)", 2),
    "transmissibility": ("transmissibility μ_F (Fig. 2.40)", None),
}
BOOK_DAMPING_RATIOS = (0.0, 0.1, 0.2, 0.5, 0.707, 1.0)


def _family_curves(kind, r, zeta):
    from . import harmonic

    _, power = _FAMILIES[kind]
    if power is None:
        return harmonic.transmissibility(r, zeta), harmonic.transmissibility_phase(r, zeta)
    with np.errstate(divide="ignore"):
        mag = r**power * np.asarray(harmonic.magnification_factor(r, zeta))
    return mag, np.asarray(harmonic.phase_angle(r, zeta)) + power * np.pi / 2


def plot_magnification_family(kind: str = "displacement", damping_ratios=BOOK_DAMPING_RATIOS,
                              frequency_ratio=None, *, db: bool = False, axes=None):
    """Bode-style magnitude and phase against frequency ratio, one curve per damping ratio.

    Parameters
    ----------
    kind : {"displacement", "accelerometer", "velocity meter", "seismograph", "transmissibility"}
        Which normalised magnification factor (Figs. 2.38, 2.40, 2.43, 2.45).
    damping_ratios : sequence of float, optional
        One curve each; by default the book's 0, 0.1, 0.2, 0.5, 0.707, 1 [-]
    frequency_ratio : array_like, optional
        Frequency ratios, by default 0.1 to 10 on a log scale [-]
    db : bool, optional
        Magnitude in decibels (20 log10) instead of a linear log-scale axis.
    axes : sequence of two matplotlib.axes.Axes, optional
        Magnitude and phase axes; new ones by default.

    Returns
    -------
    dict
        ``{"magnitude": [Line2D, ...], "phase": [Line2D, ...]}``, one per damping ratio.
    """
    if kind not in _FAMILIES:
        raise ValueError(f"kind must be one of {tuple(_FAMILIES)}; got {kind!r}")
    r = np.logspace(-1, 1, 801) if frequency_ratio is None else np.asarray(frequency_ratio, float)
    if axes is None:
        axes = new_axes(2, figsize=(6.4, 6.4))
    ax_m, ax_p = axes
    lines = {"magnitude": [], "phase": []}
    for z in damping_ratios:
        mag, ph = _family_curves(kind, r, z)
        with np.errstate(divide="ignore"):
            y = 20 * np.log10(mag) if db else mag
        lines["magnitude"].append(ax_m.plot(r, y, label=f"ζ = {z:g}")[0])
        lines["phase"].append(ax_p.plot(r, np.degrees(ph))[0])
    title, _ = _FAMILIES[kind]
    ax_m.set_xscale("log")
    if not db:
        ax_m.set_yscale("log")
    ax_m.set_ylabel("magnitude [dB]" if db else "magnitude [-]")
    ax_m.set_title(title)
    ax_m.legend(fontsize="small", ncols=2)
    ax_p.set_xscale("log")
    ax_p.set_ylabel("phase [deg]")
    ax_p.set_xlabel("frequency ratio r = ω/ωn [-]")
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
    return lines


def plot_design(design, *, axes=None):
    """Bode plot of a designed instrument or isolator, with its band or design point marked.

    Parameters
    ----------
    design : InstrumentDesign or IsolatorDesign
        A result of :mod:`mechlti.instruments`.
    axes : sequence of two matplotlib.axes.Axes, optional
        Magnitude and phase axes; new ones by default.

    Returns
    -------
    dict
        ``{"magnitude": Line2D, "phase": Line2D, "marks": [artists]}``.
    """
    from . import harmonic
    from .instruments import InstrumentDesign, IsolatorDesign

    if not isinstance(design, (InstrumentDesign, IsolatorDesign)):
        raise TypeError(f"design must be an InstrumentDesign or IsolatorDesign; got "
                        f"{type(design).__name__}")
    if axes is None:
        axes = new_axes(2, figsize=(6.4, 6.4))
    ax_m, ax_p = axes
    wn = design.natural_frequency
    w = wn * np.logspace(-2, 2, 2001)
    marks = []
    if isinstance(design, InstrumentDesign):
        inst = design.instrument
        g = np.asarray(inst.magnification(w / wn))
        nominal = inst.nominal_magnification
        ph = np.asarray(inst.phase(w / wn))
        (m_line,) = ax_m.plot(w, g / nominal)
        eps = design.amplitude_error
        marks += [ax_m.axhline(1 + eps, ls="--", lw=0.8, color="k"),
                  ax_m.axhline(1 - eps, ls="--", lw=0.8, color="k")]
        hi = design.band.high if np.isfinite(design.band.high) else w[-1]
        lo = design.band.low if design.band.low > 0 else w[0]
        marks.append(ax_m.axvspan(lo, hi, alpha=0.15, label="usable band"))
        ax_m.set_ylabel("reading / nominal [-]")
        ax_m.set_title(f"{design.kind}: ωn = {wn:.4g} rad/s, ζ = {design.damping_ratio:.4g}")
    else:  # IsolatorDesign
        z = design.damping_ratio
        with np.errstate(divide="ignore"):
            g = np.asarray(harmonic.transmissibility(w / wn, z))
        ph = np.asarray(harmonic.transmissibility_phase(w / wn, z))
        (m_line,) = ax_m.plot(w, g)
        marks.append(ax_m.plot([design.excitation_frequency], [design.transmissibility], "o",
                               label="design point")[0])
        marks.append(ax_m.axhline(design.max_transmissibility, ls="--", lw=0.8, color="k"))
        ax_m.set_yscale("log")
        ax_m.set_ylabel("transmissibility [-]")
        ax_m.set_title(f"isolator: k = {design.stiffness:.4g} N/m, c = {design.damping:.4g} N s/m")
    (p_line,) = ax_p.plot(w, np.degrees(ph))
    ax_m.set_xscale("log")
    ax_p.set_xscale("log")
    ax_p.set_xlabel("ω [rad/s]")
    ax_p.set_ylabel("phase [deg]")
    ax_m.legend(fontsize="small")
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
    return {"magnitude": m_line, "phase": p_line, "marks": marks}


def plot_decay_fit(t, x, fit, *, ax=None):
    """A free-decay record with the fitted closed-form response over it.

    Parameters
    ----------
    t : array_like
        Times of the record [s]
    x : array_like
        The record [unit of x]
    fit : FreeDecayFit
        Result of :func:`mechlti.identify.fit_free_decay`.
    ax : matplotlib.axes.Axes, optional
        Where to draw; a new figure by default.

    Returns
    -------
    dict
        ``{"record": Line2D, "fit": Line2D}``.
    """
    t = np.asarray(t, dtype=float)
    if ax is None:
        (ax,) = new_axes(1)
    (rec,) = ax.plot(t, x, ".", ms=2, label="record")
    (model,) = ax.plot(t, fit.model(t - t[0]), label=(
        f"fit: ωn = {fit.natural_frequency:.5g} rad/s, ζ = {fit.damping_ratio:.4g}"))
    ax.set_xlabel("t [s]")
    ax.set_ylabel("x")
    ax.set_title("Free decay and its fitted closed form")
    ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)
    return {"record": rec, "fit": model}


def plot_frf_fit(frequency, frf, fit, *, axes=None):
    """An FRF (magnitude and phase) with a fitted single-dof model over it.

    Parameters
    ----------
    frequency : array_like
        Angular frequencies [rad/s]
    frf : array_like
        Complex FRF values [unit of the FRF]
    fit : FRFFit
        Result of :func:`mechlti.identify.fit_frf`.
    axes : sequence of two matplotlib.axes.Axes, optional
        Magnitude and phase axes; new ones by default.

    Returns
    -------
    dict
        ``{"data": [Line2D, Line2D], "fit": [Line2D, Line2D]}``.
    """
    w = np.asarray(frequency, dtype=float)
    H = np.asarray(frf)
    if axes is None:
        axes = new_axes(2, figsize=(6.4, 6.4))
    ax_m, ax_p = axes
    model = fit.model(w)
    data = [ax_m.plot(w, np.abs(H), ".", ms=3, label="data")[0],
            ax_p.plot(w, np.degrees(np.angle(H)), ".", ms=3)[0]]
    fitted = [ax_m.plot(w, np.abs(model), label=(
        f"fit: ωn = {fit.natural_frequency:.5g} rad/s, ζ = {fit.damping_ratio:.4g}"))[0],
        ax_p.plot(w, np.degrees(np.angle(model)))[0]]
    ax_m.set_yscale("log")
    ax_m.set_ylabel(f"|{fit.kind}|")
    ax_m.legend(fontsize="small")
    ax_p.set_ylabel("phase [deg]")
    ax_p.set_xlabel("ω [rad/s]")
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
    return {"data": data, "fit": fitted}


def plot_stabilisation(diagram, frequency=None, frf=None, *, fit=None, ax=None):
    """A stabilisation diagram: poles against model order, over the FRF's magnitude.

    Parameters
    ----------
    diagram : StabilisationDiagram
        Result of :func:`mechlti.identify.stabilisation_diagram`.
    frequency : array_like, optional
        Angular frequencies of an FRF to draw behind the poles [rad/s]
    frf : array_like, optional
        The FRF (F,) or (F, p); its magnitude (summed over the responses) is drawn on a
        second y axis [unit of the FRF]
    fit : ModalFit, optional
        Result of :func:`mechlti.identify.fit_modes`: its natural frequencies are marked.
    ax : matplotlib.axes.Axes, optional
        Where to draw; a new figure by default.

    Returns
    -------
    dict
        ``{"new": PathCollection, "frequency": PathCollection, "stable": PathCollection}``
        (poles unstable, stable in frequency only, stable in frequency and damping), and
        ``"frf"`` (Line2D) and ``"modes"`` (list of Line2D) when those were given.
    """
    if ax is None:
        (ax,) = new_axes(1, figsize=(7.0, 4.8))
    d = diagram
    only_f = d.stable_frequency & ~d.stable_damping
    unstable = ~d.stable_frequency
    out = {
        "new": ax.scatter(d.natural_frequencies[unstable], d.orders[unstable], marker="x",
                          s=12, c="0.6", label="new or moved"),
        "frequency": ax.scatter(d.natural_frequencies[only_f], d.orders[only_f], marker="o",
                                s=14, facecolors="none", edgecolors="tab:orange",
                                label="stable frequency"),
        "stable": ax.scatter(d.natural_frequencies[d.stable], d.orders[d.stable], marker="o",
                             s=14, c="tab:blue", label="stable frequency and damping"),
    }
    ax.set_xlabel("ω [rad/s]")
    ax.set_ylabel("model order [-]")
    ax.set_xlim(d.low, d.high)
    if frequency is not None and frf is not None:
        w = np.asarray(frequency, dtype=float)
        H = np.asarray(frf)
        mag = np.abs(H) if H.ndim == 1 else np.abs(H).sum(axis=1)
        keep = (w >= d.low) & (w <= d.high)
        twin = ax.twinx()
        (out["frf"],) = twin.semilogy(w[keep], mag[keep], color="0.3", lw=0.8, label="|FRF|")
        twin.set_ylabel("|FRF| [unit of the FRF]")
    if fit is not None:
        out["modes"] = [ax.axvline(x, color="tab:red", lw=0.8, ls="--")
                        for x in fit.natural_frequencies]
    ax.legend(fontsize="small", loc="upper left")
    ax.grid(True, alpha=0.3)
    ax.set_title("stabilisation diagram (LSCF)")
    return out


def plot_mode_shapes(modes, *, count: int | None = None, coordinates=None, ax=None):
    """Mode shapes of a chain-like system: each shape's components against their index.

    Parameters
    ----------
    modes : NormalModes
        Result of :meth:`mechlti.MultiDofSystem.modes`.
    count : int, optional
        Number of modes drawn, the lowest; all (at most 6) by default [-]
    coordinates : sequence of str, optional
        Tick labels of the degrees of freedom; their indices by default.
    ax : matplotlib.axes.Axes, optional
        Where to draw; a new figure by default.

    Returns
    -------
    list of matplotlib.lines.Line2D
        One line per mode, labelled with its natural frequency.
    """
    n = modes.n_modes
    k = min(n, 6) if count is None else count
    if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or not 1 <= k <= n:
        raise ValueError(f"count must be a whole number in [1, {n}]; got {count!r}")
    if ax is None:
        (ax,) = new_axes(1)
    x = np.arange(1, modes.shapes.shape[0] + 1)
    lines = []
    for j in range(int(k)):
        w = modes.natural_frequencies[j]
        label = (f"mode {j + 1}: {modes.kinds[j]}" if modes.kinds[j] != "elastic"
                 else f"mode {j + 1}: {w:.4g} rad/s ({w / (2 * np.pi):.4g} Hz)")
        (line,) = ax.plot(x, modes.shapes[:, j], "o-", ms=3, label=label)
        lines.append(line)
    ax.axhline(0.0, color="k", lw=0.6)
    if coordinates is not None:
        ax.set_xticks(x, list(coordinates))
    ax.set_xlabel("degree of freedom")
    ax.set_ylabel(f"shape ({modes.normalization}-normalised) [-]")
    ax.set_title("Mode shapes")
    ax.legend(fontsize="small")
    ax.grid(True, alpha=0.3)
    return lines


def plot_frf_matrix(frequency, frf, entries=None, *, kind: str = "receptance", axes=None):
    """Magnitude and phase of chosen entries of an FRF matrix.

    Parameters
    ----------
    frequency : array_like
        Angular frequencies, 1-D [rad/s]
    frf : array_like
        FRF matrix, (frequencies, outputs, inputs), complex, as from
        :meth:`mechlti.MultiDofSystem.frf` [m/N, (m/s)/N or (m/s²)/N]
    entries : sequence of (int, int), optional
        (output, input) index pairs to draw; the diagonal (at most 4) by default.
    kind : str, optional
        What the FRF is, for the axis label.
    axes : sequence of two matplotlib.axes.Axes, optional
        Magnitude and phase axes; new ones by default.

    Returns
    -------
    dict
        ``{"magnitude": [Line2D, ...], "phase": [Line2D, ...]}``, one line per entry.
    """
    w = np.asarray(frequency, dtype=float)
    H = np.asarray(frf)
    if H.ndim != 3 or H.shape[0] != w.size:
        raise ValueError(f"frf must have shape (len(frequency), outputs, inputs) = "
                         f"({w.size}, ., .); got {H.shape}")
    if entries is None:
        entries = [(i, i) for i in range(min(H.shape[1], H.shape[2], 4))]
    for o, i in entries:
        if not (0 <= o < H.shape[1] and 0 <= i < H.shape[2]):
            raise ValueError(f"entries must index outputs in [0, {H.shape[1]}) and inputs in "
                             f"[0, {H.shape[2]}); got {(o, i)!r}")
    if axes is None:
        axes = new_axes(2, figsize=(6.4, 6.4))
    ax_m, ax_p = axes
    mags, phases = [], []
    for o, i in entries:
        h = H[:, o, i]
        mags.append(ax_m.plot(w, np.abs(h), label=f"H[{o + 1},{i + 1}]")[0])
        phases.append(ax_p.plot(w, np.degrees(np.angle(h)))[0])
    ax_m.set_yscale("log")
    ax_m.set_ylabel(f"|{kind}| [SI]")
    ax_m.set_title(f"FRF matrix ({kind})")
    ax_m.legend(fontsize="small")
    ax_p.set_ylabel("phase [deg]")
    ax_p.set_xlabel("ω [rad/s]")
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
    return {"magnitude": mags, "phase": phases}
