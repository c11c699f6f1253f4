"""
A thruster testbed fired for a short time: response to a rectangular pulse (Ex. 2.5.1)
======================================================================================

The pulse F0 [u(t) - u(t - T)] is the difference of two shifted steps, so the response
is (F0/m) [j_S(t) - j_S(t - T)]. The closed form is compared with python-control's
simulation of the same system; python-control interpolates the input linearly between
samples, so it smears the pulse edges over one sample.
"""

import sys

import control as ct
import numpy as np

from mechlti import SecondOrderSystem, sdof
from mechlti.plotting import new_axes, save_figure

wn, zeta, T = 2 * np.pi, 0.1, 0.3
bed = SecondOrderSystem.from_natural_frequency(wn, zeta)  # unit mass: F0/m = 1
t = np.linspace(0.0, 3.0, 3001)
x = sdof.pulse_response(wn, zeta, t, T)
u = np.where(t < T, 1.0, 0.0)
sim = ct.forced_response(bed.ss(normalized=True), t, U=u).outputs
print(f"peak displacement {x.max():.7f} m (per unit F0/m)")
print(f"largest difference from control.forced_response: {np.max(np.abs(x - sim)):.1e} m")

(ax,) = new_axes(1)
ax.plot(t, x, label="closed form")
ax.plot(t, sim, "--", label="control.forced_response")
ax.set_xlabel("t [s]")
ax.set_ylabel("x [m]")
ax.set_title("Rectangular pulse, zeta = 0.1, T = 0.3 s (Ex. 2.5.1)")
ax.legend()
save_figure(ax.figure, sys.argv[1] if len(sys.argv) > 1 else "thruster_pulse.png")
