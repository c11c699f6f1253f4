"""
Motor and cam with dry friction at the follower (Ex. 1.8.1 and 1.8.2)
=====================================================================

An eccentric cam, driven through an elastic shaft whose far end turns by the prescribed
angle theta(t), pushes a flat-faced follower loaded by N. Coulomb friction at the contact
gives the dissipation function mu N (a + e sin psi)|psidot| and the generalized force
-mu N (a + e sin psi) sgn(psidot); the load's force -N e cos(psi) drives the cam backward
for 90 < psi < 270 deg and loads it otherwise.
"""

import sys

import numpy as np
import sympy as sp

from mechlti import models
from mechlti.plotting import new_axes, save_figure

cam = models.motor_cam()
gf = cam.generalized_forces()
print("equation of motion:", cam.equations_of_motion()[0], "= 0")
print("phi_p =", gf.potential[0], "; phi_m =", gf.motion[0], "; phi_f =", gf.force[0])
print("phi_d =", gf.dissipative[0])
print("friction power check, phi_d psidot + Delta =",
      sp.simplify((gf.dissipative[0] * cam.qd[0] + cam.D).subs(cam.qd[0], 1.3)))

a, e, N, mu = 0.05, 0.02, 200.0, 0.1
x = np.linspace(0, 2 * np.pi, 721)
(ax,) = new_axes(1)
ax.plot(np.degrees(x), -N * e * np.cos(x), label="load, φ_f = -N e cos ψ")
ax.fill_between(np.degrees(x), -mu * N * (a + e * np.sin(x)), mu * N * (a + e * np.sin(x)),
                alpha=0.2, label="friction band ±μN(a + e sin ψ)")
ax.axvspan(90, 270, alpha=0.08, color="k", label="backward-driven")
ax.set_xlabel("ψ [deg]")
ax.set_ylabel("moment on the cam [N m]")
ax.legend(fontsize="small")
ax.set_title("Motor-cam: load and Coulomb friction moments")
save_figure(ax.figure, sys.argv[1] if len(sys.argv) > 1 else "motor_cam.png")
