"""
Damping of a test pad identified from an impulse test (Angeles, Ex. 2.4.2)
==============================================================================

A ball dropped from 1 m bounces elastically off a pad of 100 times its mass. The pad's
recorded response peaks at 0.022 m and, five cycles later, at 0.005 m; the period is
2 s. Eq. 2.29 gives the decrement, Eq. 2.27 the damping ratio, and the impulse response
the largest excursion.
"""

import sys

import numpy as np
from scipy import optimize

from mechlti import damping, sdof
from mechlti.plotting import new_axes, save_figure

g, h, alpha = 9.81, 1.0, 0.01
v1 = 2 * alpha / (1 + alpha) * np.sqrt(2 * g * h)  # pad velocity just after impact
delta = np.log(0.022 / 0.005) / 5
zeta = damping.damping_ratio_from_decrement(delta)
wn = np.pi / np.sqrt(1 - zeta**2)
t1 = optimize.brentq(lambda t: sdof.doublet_response(wn, zeta, t), 0.1, 1.0)
x_max = v1 * sdof.impulse_response(wn, zeta, t1)
print(f"v1(0+) = {v1:.5f} m/s, delta = {delta:.5f}, zeta = {zeta:.5f}, omega_n = {wn:.4f} rad/s")
print(f"largest excursion {x_max:.5f} m at t = {t1:.4f} s")

t = np.linspace(0.0, 12.0, 2401)
(ax,) = new_axes(1)
ax.plot(t, v1 * sdof.impulse_response(wn, zeta, t))
ax.plot(t1, x_max, "o")
ax.set_xlabel("t [s]")
ax.set_ylabel("pad displacement [m]")
ax.set_title("Test pad after the impact (Ex. 2.4.2)")
save_figure(ax.figure, sys.argv[1] if len(sys.argv) > 1 else "test_pad.png")
