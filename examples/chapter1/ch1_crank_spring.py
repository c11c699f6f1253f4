"""
A crank held by a spring, then by a dashpot: nonlinear elements (Ex. 1.5.1 and 1.6.2)
=====================================================================================

A massless crank of length l carries at its tip a spring anchored a distance l from the
pivot; the spring is unloaded when it is l long. The torque that holds the crank at the
angle theta is linear only near theta = 0, softens to a peak at 65 deg and vanishes at
120 deg. With a dashpot in place of the spring, the damping coefficient of the crank depends
on its configuration: c l^2 (1 - cos theta) / 2.
"""

import sys

import numpy as np
import sympy as sp

from mechlti import elements, models
from mechlti.plotting import new_axes, save_figure

theta = np.radians(np.linspace(-130, 130, 26001))  # 0.01 deg apart
tau = elements.crank_spring_torque(theta, 1.0, 1.0)  # in units of k l^2
i = np.argmax(tau)
print(f"tau / (k l^2) at 45 deg: {elements.crank_spring_torque(np.pi / 4, 1, 1):.6f} "
      f"(linear model {np.pi / 8:.6f})")
print(f"peak {tau[i]:.5f} k l^2 near {np.degrees(theta[i]):.2f} deg; zero at 120 deg")

dashpot = models.crank_dashpot()
gf = dashpot.generalized_forces()
print("Ex. 1.6.2, the dashpot's generalized force:", sp.simplify(gf.dissipative[0]))

ax1, ax2 = new_axes(2, figsize=(6.4, 6.4))
ax1.plot(np.degrees(theta), tau, label="spring (Ex. 1.5.1)")
ax1.plot(np.degrees(theta), theta / 2, "--", label="linear, k l² θ / 2")
ax1.set_ylabel("τ / (k l²)")
ax1.legend()
ax2.plot(np.degrees(theta), (1 - np.cos(theta)) / 2)
ax2.set_ylabel("damping / (c l²)")
ax2.set_xlabel("θ [deg]")
ax1.set_title("Crank with a spring or a dashpot")
save_figure(ax1.figure, sys.argv[1] if len(sys.argv) > 1 else "crank_spring.png")
