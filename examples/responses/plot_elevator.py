"""
Elevator cable arrested suddenly: the undamped mass-spring (Angeles, Ex. 2.3.1)
===================================================================================

A cab of 14,000 N (the weight the book's solution uses; its statement adds up to
13,734 N) hangs on a cable of stiffness 1000 kN/m. If the hoist stops dead while the
cab moves at speed w, the cab oscillates about its static position and the cable
tension swings by k w / omega_n. The tension must stay below five times the weight
and must not go slack: w1 = 4 g / omega_n and w2 = g / omega_n.
"""

import sys

import numpy as np

from mechlti import SecondOrderSystem
from mechlti.plotting import new_axes, save_figure

g, k = 9.81, 1.0e6
cab = SecondOrderSystem(mass=14000 / g, damping=0.0, stiffness=k)
wn = cab.natural_frequency
x_static = cab.mass * g / k
print(f"omega_n = {wn:.2f} rad/s = {wn / (2 * np.pi):.3f} Hz")
print(f"largest speed before 5 x weight: {4 * g / wn:.4f} m/s")
print(f"largest speed before the cable goes slack: {g / wn:.4f} m/s")

t = np.linspace(0.0, 3 * 2 * np.pi / wn, 1201)
(ax,) = new_axes(1)
for w in (0.2, g / wn, 4 * g / wn):
    tension = k * (x_static + cab.free_response(t, 0.0, w))
    ax.plot(t, tension / (cab.mass * g), label=f"w = {w:.3f} m/s")
ax.axhline(5, ls="--", color="k", lw=0.8)
ax.axhline(0, ls="--", color="k", lw=0.8)
ax.set_xlabel("t [s]")
ax.set_ylabel("cable tension / weight [-]")
ax.set_title("Sudden arrest of an elevator (Ex. 2.3.1)")
ax.legend()
save_figure(ax.figure, sys.argv[1] if len(sys.argv) > 1 else "elevator.png")
