"""The tour: a worked design study from the book, printed, with its figures.

The study is Angeles' landing-gear design (Ex. 2.3.2): identify the equivalent
stiffness and damping of a landing gear from a damped frequency of 1 Hz and a second
peak 5 % of the first, then find the peak force on the ground at touchdown. The
closed forms of :mod:`mechlti.sdof` are checked against python-control on the way.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

import numpy as np
from scipy import optimize

from . import damping
from ._constants import G
from ._result import Result
from .systems import SecondOrderSystem

__all__ = ["LandingGearStudy", "landing_gear_study", "run_tour"]



@dataclass(frozen=True, eq=False)
class LandingGearStudy(Result):
    """Results of the landing-gear study (Ex. 2.3.2); SI units."""

    system: SecondOrderSystem
    decrement: float
    static_deflection: float
    touchdown_velocity: float
    peak_time: float
    peak_displacement: float
    peak_force: float
    peak_force_over_weight: float

    _units = {"static_deflection": "m", "touchdown_velocity": "m/s", "peak_time": "s",
              "peak_displacement": "m", "peak_force": "N"}


def landing_gear_study(weight=1.0e6, damped_frequency_hz=1.0, peak_ratio=20.0,
                       touchdown_velocity=10.0) -> LandingGearStudy:
    """Angeles Ex. 2.3.2: landing-gear stiffness, damping and peak ground force.

    Parameters
    ----------
    weight : float, optional
        Weight carried by the gear [N]
    damped_frequency_hz : float, optional
        Damped natural frequency of the bounce [Hz]
    peak_ratio : float, optional
        Ratio of two successive peaks of the free decay [-]
    touchdown_velocity : float, optional
        Sink speed at touchdown [m/s]

    Returns
    -------
    LandingGearStudy

    Notes
    -----
    The decrement :math:`\\delta = \\ln 20` gives ζ (Eq. 2.27); :math:`\\omega_n = \\omega_d /
    \\sqrt{1-\\zeta^2}`; k and c follow from the mass. At touchdown the spring is
    unloaded, :math:`x_0 = -mg/k`, and the ground force is
    :math:`f_T = c\\dot x + kx + mg`; its maximum is found as the root of
    :math:`\\dot f_T = 0` on the closed-form response.
    """
    mass = weight / G
    delta = math.log(peak_ratio)
    zeta = damping.damping_ratio_from_decrement(delta)
    wn = 2 * math.pi * damped_frequency_hz / math.sqrt((1 - zeta) * (1 + zeta))
    system = SecondOrderSystem.from_natural_frequency(wn, zeta, mass=mass)
    x0, v0 = -weight / system.stiffness, touchdown_velocity
    c, k = system.damping, system.stiffness

    def force(t):
        x = system.free_response(t, x0, v0)
        v = system.free_response(t, x0, v0, derivative=1)
        return c * v + k * x + weight

    def dforce(t):  # c a + k v, with a = -(c v + k x)/m
        x = system.free_response(t, x0, v0)
        v = system.free_response(t, x0, v0, derivative=1)
        return c * (-(c * v + k * x) / mass) + k * v

    half_period = math.pi / system.damped_frequency
    grid = np.linspace(0.0, half_period, 2001)
    i = int(np.argmax(force(grid)))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, grid.size - 1)]
    t_peak = optimize.brentq(dforce, lo, hi, xtol=1e-14) if dforce(lo) * dforce(hi) < 0 else grid[i]
    f_peak = float(force(t_peak))
    return LandingGearStudy(
        system=system, decrement=delta, static_deflection=weight / k,
        touchdown_velocity=v0, peak_time=float(t_peak),
        peak_displacement=float(system.free_response(t_peak, x0, v0)),
        peak_force=f_peak, peak_force_over_weight=f_peak / weight,
    )


def _figures(study: LandingGearStudy, folder: str) -> list[str]:
    from .plotting import new_axes, plot_time_responses, plot_unit_family, save_figure

    s = study.system
    written = []
    # 1. touchdown response and ground force
    t = np.linspace(0.0, 3.0, 1501)
    x0, v0 = -study.static_deflection, study.touchdown_velocity
    x = s.free_response(t, x0, v0)
    v = s.free_response(t, x0, v0, derivative=1)
    force = s.damping * v + s.stiffness * x + s.mass * G
    ax1, ax2 = new_axes(2, figsize=(6.4, 6.0))
    ax1.plot(t, x)
    ax1.set_ylabel("x [m]")
    ax1.set_title("Landing gear at touchdown (Angeles Ex. 2.3.2)")
    ax2.plot(t, force / 1e3)
    ax2.plot([study.peak_time], [study.peak_force / 1e3], "o",
             label=f"peak {study.peak_force / 1e3:.0f} kN at {study.peak_time:.4f} s")
    ax2.set_ylabel("ground force [kN]")
    ax2.set_xlabel("t [s]")
    ax2.legend()
    for ax in (ax1, ax2):
        ax.grid(True, alpha=0.3)
    written.append(_save(ax1.figure, folder, "landing_gear_touchdown.png", save_figure))
    # 2. the identified system's free, impulse and step responses
    lines = plot_time_responses(s)
    written.append(_save(lines["free"].figure, folder, "landing_gear_responses.png", save_figure))
    # 3. unit-response families of the book's Figs. 2.22, 2.31 and 2.32 (omega_n = 2 pi)
    zetas = (0.01, 0.05, 0.1, 0.2, 0.4, 0.6, 0.8)
    tt = np.linspace(0.0, 3.0, 1201)
    for kind, name in (("impulse", "fig_2_22_impulse.png"), ("doublet", "fig_2_31_doublet.png"),
                       ("step", "fig_2_32_step.png")):
        lines = plot_unit_family(kind, 2 * np.pi, zetas, tt)
        written.append(_save(lines[0].figure, folder, name, save_figure))
    return written


def _design_figures(acc, iso, folder: str) -> list[str]:
    from .plotting import plot_design, plot_magnification_family, save_figure

    written = []
    for kind, name in (("displacement", "fig_2_38_magnification.png"),
                       ("transmissibility", "fig_2_40_transmissibility.png"),
                       ("velocity meter", "fig_2_43_velocity_meter.png"),
                       ("seismograph", "fig_2_45_seismograph.png")):
        lines = plot_magnification_family(kind)
        written.append(_save(lines["magnitude"][0].figure, folder, name, save_figure))
    for design, name in ((acc, "accelerometer_design.png"), (iso, "isolator_design.png")):
        lines = plot_design(design)
        written.append(_save(lines["magnitude"].figure, folder, name, save_figure))
    return written


def _save(fig, folder, name, save_figure) -> str:
    path = os.path.join(folder, name)
    save_figure(fig, path)
    return path


def _landing_gear_section(study: LandingGearStudy, echo) -> None:
    """Part 1: the landing-gear numbers beside the book's."""
    s = study.system
    echo("mechlti tour: landing-gear design (Angeles, Ex. 2.3.2)")
    echo("")
    echo("Specification: weight 1000 kN, bounce at 1 Hz (damped), second peak 5 % of the first,")
    echo("touchdown at 10 m/s with the spring unloaded.")
    echo("")
    echo(f"  logarithmic decrement  delta = ln 20      = {study.decrement:.4f}")
    echo(f"  damping ratio          zeta  (Eq. 2.27)   = {s.damping_ratio:.5f}")
    echo(f"  natural frequency      omega_n            = {s.natural_frequency:.5f} rad/s")
    echo(f"  equivalent stiffness   k                  = {s.stiffness / 1e3:.2f} kN/m")
    echo(f"  equivalent damping     c                  = {s.damping / 1e3:.2f} kN s/m")
    echo(f"  static deflection      x_U = mg/k         = {study.static_deflection:.5f} m")
    echo(f"  peak ground force      f_M                = {study.peak_force / 1e3:.1f} kN "
         f"at t = {study.peak_time:.5f} s ({study.peak_force_over_weight:.2f} x weight)")
    echo(f"  displacement at peak   x(t_M)             = {study.peak_displacement:.5f} m")
    echo("  (book: zeta 0.4304, omega_n 6.9609 rad/s, k 4939 kN/m, c 610.8 kN s/m,")
    echo("   f_M 6636 kN, x(t_M) 0.2956 m)")
    echo("")


def _control_section(study: LandingGearStudy, echo) -> None:
    """Part 2: the closed form against python-control's simulation of the same StateSpace."""
    import control as ct

    s = study.system
    sys = s.ss(["displacement", "velocity"], name="landing_gear")
    t = np.linspace(0.0, 2.0, 2001)
    x0 = [-study.static_deflection, study.touchdown_velocity]
    sim = ct.initial_response(sys, t, X0=x0)
    closed = np.stack([s.free_response(t, *x0), s.free_response(t, *x0, derivative=1)])
    diff = float(np.max(np.abs(sim.outputs - closed)))
    echo(f"python-control: {sys.name} with inputs {sys.input_labels}, outputs "
         f"{sys.output_labels}, states {sys.state_labels}")
    echo(f"  closed form vs control.initial_response over 2 s: max |difference| = {diff:.2e}")
    echo("")


def _design_section(echo):
    """Part 3: an accelerometer and an isolator designed to a specification (Section 2.7.7)."""
    from .instruments import design_accelerometer, design_isolator

    echo("Instrument design (Section 2.7.7): an accelerometer flat to 2 % up to 1 kHz,")
    echo("and a mount isolating a 50 kg machine running at 30 Hz to 10 % transmissibility.")
    acc = design_accelerometer(2 * math.pi * 1000.0, 0.02, mass=0.005)
    echo(f"  accelerometer: zeta = {acc.damping_ratio:.5f} (resonant peak exactly 1.02), "
         f"omega_n = {acc.natural_frequency:.1f} rad/s,")
    echo(f"    usable band 0 to {acc.band.high:.1f} rad/s (r <= {acc.band.high_ratio:.5f}), "
         f"k = {acc.stiffness:.4g} N/m, c = {acc.damping:.4g} N s/m for 5 g")
    iso = design_isolator(2 * math.pi * 30.0, 0.1, 50.0, damping_ratio=0.1)
    echo(f"  isolator: r = {iso.frequency_ratio:.4f} (> sqrt 2), k = {iso.stiffness:.4g} N/m, "
         f"c = {iso.damping:.4g} N s/m,")
    echo(f"    static deflection {1e3 * iso.static_deflection:.2f} mm, peak transmissibility "
         f"{iso.resonant_transmissibility:.3f} when passing resonance")
    echo("")
    return acc, iso


def _zoh_section(study: LandingGearStudy, echo) -> None:
    """Part 4: the book's zero-order hold against python-control's and scipy's."""
    from .discrete import compare_c2d

    echo("Zero-order hold from the book's transition matrix against python-control and scipy:")
    for label, system, T in (("landing gear, T = 10 ms", study.system, 0.01),
                             ("critically damped, T = 1 ms",
                              SecondOrderSystem.from_natural_frequency(50.0, 1.0), 1e-3),
                             ("overdamped zeta = 20, T = 0.1 s",
                              SecondOrderSystem.from_natural_frequency(3.0, 20.0), 0.1)):
        d = compare_c2d(system, T)
        echo(f"  {label}: relative differences of Phi, Gamma {d.phi_control_rel:.1e}, "
             f"{d.gamma_control_rel:.1e} (control); {d.phi_scipy_rel:.1e}, "
             f"{d.gamma_scipy_rel:.1e} (scipy)")
    echo("")
    echo("More studies (periodic response, Coulomb friction, the Chapter 1 models) are the")
    echo("scripts in examples/, one per worked example.")
    echo("")


def run_tour(output_dir="mechlti-tour", *, echo=print) -> list[str]:
    """Print a tour of mechlti and write its figures into ``output_dir``.

    The tour prints, in order: the landing-gear design study of Ex. 2.3.2 beside the
    book's numbers; the closed-form response against python-control's simulation of the
    same ``StateSpace``; an accelerometer and an isolator designed to a specification
    (Section 2.7.7); and the book's zero-order hold against :func:`control.sample_system` and
    ``scipy.signal.cont2discrete``. It writes the landing gear's figures, the unit-response
    families of Figs. 2.22, 2.31 and 2.32, the magnification families of Figs. 2.38, 2.40,
    2.43 and 2.45, and the two designs.

    Parameters
    ----------
    output_dir : str or os.PathLike, optional
        Folder for the PNG files; created if missing.
    echo : callable, optional
        Where the text goes, one line per call.

    Returns
    -------
    list of str
        Paths of the figures written.
    """
    study = landing_gear_study()
    _landing_gear_section(study, echo)
    _control_section(study, echo)
    acc, iso = _design_section(echo)
    _zoh_section(study, echo)
    os.makedirs(output_dir, exist_ok=True)
    written = _figures(study, os.fspath(output_dir))
    written += _design_figures(acc, iso, os.fspath(output_dir))
    echo(f"Figures written to {os.path.abspath(output_dir)}:")
    for path in written:
        echo(f"  {os.path.basename(path)}")
    return written
