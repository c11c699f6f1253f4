"""
Zero-order hold of the landing gear, against python-control
===========================================================

The landing gear of Ex. 2.3.2 (ζ = 0.43, ωn = 6.96 rad/s) sampled with a zero-order
hold (Section 2.6): the transition matrix Φ = e^(AT) and the input matrix Γ from the
closed forms of Eqs. 2.22 to 2.25, against ``control.c2d(sys, T, "zoh")`` over sampling
times from 1 ms to one damped period. Then :func:`mechlti.discrete.simulate` runs the
touchdown as a sampled record, against ``control.forced_response`` of the same
discrete-time system.
"""

import sys

import control as ct
import numpy as np

from mechlti import SecondOrderSystem, damping, discrete
from mechlti.plotting import new_axes, save_figure

zeta = damping.damping_ratio_from_decrement(np.log(100 / 5))  # Ex. 2.3.2
wn = 2 * np.pi / np.sqrt(1 - zeta**2)
gear = SecondOrderSystem.from_natural_frequency(wn, zeta, mass=1.0e6 / 9.81)

periods = np.geomspace(1e-3, 1.0, 31)  # sampling times [s]
reports = [discrete.compare_c2d(gear, T) for T in periods]
phi_diff = [r.phi_control_rel for r in reports]
gamma_diff = [r.gamma_control_rel for r in reports]
print(f"largest relative difference from control.c2d: Phi {max(phi_diff):.1e}, "
      f"Gamma {max(gamma_diff):.1e}")

T = 0.005
force = np.full(401, 1.0e6)  # the weight, applied at touchdown [N]
ours = discrete.simulate(gear, T, force)
theirs = ct.forced_response(ct.c2d(gear.ss(), T, "zoh"), T=ours.time, U=force)
print(f"simulate against control.forced_response: max |difference| "
      f"{np.max(np.abs(ours.outputs - theirs.outputs)):.1e} m of "
      f"{np.max(np.abs(ours.outputs)):.3f} m")

ax1, ax2 = new_axes(2, figsize=(6.4, 6.4), sharex=False)
ax1.loglog(periods, np.maximum(phi_diff, 1e-18), "o-", label="Φ")
ax1.loglog(periods, np.maximum(gamma_diff, 1e-18), "s-", label="Γ")
ax1.set_xlabel("sampling time T [s]")
ax1.set_ylabel("relative difference [-]")
ax1.set_title("closed-form ZOH against control.c2d")
ax1.legend()
ax2.plot(ours.time, ours.outputs * 1e3, label="mechlti.discrete.simulate")
ax2.plot(theirs.time, theirs.outputs * 1e3, "--", label="control.forced_response")
ax2.set_xlabel("t [s]")
ax2.set_ylabel("x [mm]")
ax2.set_title(f"response to the weight, T = {T * 1e3:g} ms")
ax2.legend()
for ax in (ax1, ax2):
    ax.grid(True, alpha=0.3)
save_figure(ax1.figure, sys.argv[1] if len(sys.argv) > 1 else "zoh_landing_gear.png")
