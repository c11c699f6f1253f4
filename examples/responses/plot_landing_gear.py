"""
Landing-gear design from a bounce specification (Angeles, Ex. 2.3.2)
========================================================================

A 1000 kN aircraft should bounce at 1 Hz (damped) with the second peak 5 % of the
first. The logarithmic decrement gives the damping ratio, the damped frequency the
natural frequency, and the mass the equivalent stiffness and damping. At touchdown
(10 m/s, spring unloaded) the ground force peaks at about 6.6 times the weight.
"""

import sys

import numpy as np

from mechlti import SecondOrderSystem, damping
from mechlti.plotting import new_axes, save_figure

weight, g = 1.0e6, 9.81
mass = weight / g
zeta = damping.damping_ratio_from_decrement(np.log(100 / 5))  # Eq. 2.27
wn = 2 * np.pi / np.sqrt(1 - zeta**2)  # damped frequency 2 pi rad/s
gear = SecondOrderSystem.from_natural_frequency(wn, zeta, mass=mass)
print(f"zeta = {gear.damping_ratio:.4f}, omega_n = {gear.natural_frequency:.4f} rad/s")
print(f"k = {gear.stiffness / 1e3:.0f} kN/m, c = {gear.damping / 1e3:.1f} kN s/m")

t = np.linspace(0.0, 2.0, 4001)
x0, v0 = -weight / gear.stiffness, 10.0
x = gear.free_response(t, x0, v0)
v = gear.free_response(t, x0, v0, derivative=1)
force = gear.damping * v + gear.stiffness * x + weight  # force on the ground
i = int(np.argmax(force))
print(f"peak ground force {force[i] / 1e3:.0f} kN at t = {t[i]:.4f} s")

(ax,) = new_axes(1)
ax.plot(t, force / 1e3)
ax.plot(t[i], force[i] / 1e3, "o")
ax.set_xlabel("t [s]")
ax.set_ylabel("ground force [kN]")
ax.set_title("Landing gear at touchdown (Ex. 2.3.2)")
save_figure(ax.figure, sys.argv[1] if len(sys.argv) > 1 else "landing_gear.png")
