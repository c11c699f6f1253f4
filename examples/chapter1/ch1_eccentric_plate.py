"""
Eccentric plate rolling on a pin (Ex. 1.6.1, 1.6.7, 1.9.3 and 1.10.3)
=====================================================================

A plate with a bore of radius a rolls on a pin of radius b = a/2; its mass centre lies
d = 3a/2 from the bore's centre. The equilibria are psi = 0 and psi = pi (both stable while
d < d_C = 2a) and the two roots of cos(psi) = -d/(2a).

Book erratum (Ex. 1.9.3): the book says the last two roots, 138.59 and 221.41 deg, are not
equilibrium configurations. They are roots of the equilibrium equation, and equilibria of
the rolling model, where the mass centre lies on the vertical through the contact point;
they are unstable (k_E = -0.875 m g a), which is what the book's "maxima of the potential
energy" means. The search reports them, classified unstable.
"""

import sys

import numpy as np
import sympy as sp

from mechlti import models
from mechlti.plotting import new_axes, save_figure

plate = models.eccentric_plate()
par = {"m": 1.0, "I_C": 0.5, "a": 1.0, "b": 0.5, "d": 1.5, "g": 9.81}
mga = par["m"] * par["g"] * par["a"]
for eq in plate.equilibria(par, search=(-0.1, 2 * np.pi - 0.1)):
    lin = plate.linearize({"psi": eq["psi"]}, par)
    line = (f"psi_E = {np.degrees(eq['psi']):9.4f} deg: k_E = {lin.stiffness[0, 0] / mga:+.4f}"
            f" m g a, {eq.stability}")
    if lin.stiffness[0, 0] > 0:
        line += f", wn = {np.sqrt(lin.stiffness[0, 0] / lin.mass[0, 0]):.6f} rad/s"
    print(line)

# psi_E = pi over the eccentricity: stable below d_C = 2a
sweep = plate.linearizer({"psi": np.pi})
d = np.linspace(0.05, 2.5, 246)
res = sweep(**{**par, "d": d})
print(f"psi_E = pi loses its stiffness at d = "
      f"{d[np.flatnonzero(res.stiffness[:, 0, 0] <= 0)[0]]:.2f} m (d_C = 2a)")

psi = np.linspace(-0.1, 2 * np.pi - 0.1, 1000)
values = {x: par[str(x)] for x in plate.parameters}
V = sp.lambdify(plate.q[0], plate.V.subs(values), "numpy")(psi)  # the model's potential
ax1, ax2 = new_axes(2, figsize=(6.4, 6.4), sharex=False)
ax1.plot(np.degrees(psi), V)
ax1.set_xlabel("ψ [deg]")
ax1.set_ylabel("V [J]")
ax1.set_title("Eccentric plate: potential energy and stability of ψ = π")
ax2.plot(d, res.natural_frequency)
ax2.axvline(2.0, ls=":", color="gray")
ax2.set_xlabel("d [m]")
ax2.set_ylabel("ω_n at ψ = π [rad/s]")
save_figure(ax1.figure, sys.argv[1] if len(sys.argv) > 1 else "eccentric_plate.png")
