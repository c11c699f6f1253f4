"""
Simplified actuator: a link lifted by a spring, a dashpot and a hydraulic ram (Ex. 1.6.8, 1.9.2 and 1.10.2)
===========================================================================================================

With m g / (k a) = 2 - sqrt(2) and the ram idle, the link rests at 90, 180 and 270 deg.
The two outer equilibria are asymptotically stable with wn = 1.029884 sqrt(k/m) and
zeta = 0.728238 c / sqrt(k m); the middle one is unstable.

Book erratum: the book's damping term reads -c a thetadot cos(theta/2) and its zeta carries
an extra 1/a, which is not dimensionless; from the book's own dissipation function
Delta = c a^2 thetadot^2 cos^2(theta/2) / 2 the term is -c a^2 thetadot cos^2(theta/2),
which gives the zeta above.
"""

import sys

import numpy as np
import sympy as sp

from mechlti import models
from mechlti.plotting import new_axes, save_figure

act = models.actuator()
k, m, a, c = 400.0, 3.0, 0.5, 5.0
par = {"m": m, "a": a, "k": k, "c": c, "g": (2 - np.sqrt(2)) * k * a / m}
for eq in act.equilibria(par, search=(0.0, 2 * np.pi - 1e-3)):
    lin = act.linearize({"theta": eq["theta"]}, par)
    line = f"theta_E = {np.degrees(eq['theta']):6.2f} deg: {eq.stability}"
    if eq.stability == "asymptotically stable":
        s = lin.to_second_order_system()
        line += (f", wn = {s.natural_frequency / np.sqrt(k / m):.6f} sqrt(k/m), zeta = "
                 f"{s.damping_ratio * np.sqrt(k * m) / c:.6f} c/sqrt(km), ram gain "
                 f"{lin.input_matrix[0, 0]:.4f} m")
    else:
        line += f", k_E/m_E = {lin.stiffness[0, 0] / lin.mass[0, 0] / (k / m):.6f} k/m"
    print(line)

theta = np.linspace(0, 2 * np.pi, 721)
values = {x: par[str(x)] for x in act.parameters}
potential = act.generalized_forces().potential[0].subs(values)  # phi_p, from the model
phi_p = sp.lambdify(act.q[0], potential, "numpy")(theta)
(ax,) = new_axes(1)
ax.plot(np.degrees(theta), phi_p)
ax.axhline(0.0, color="k", lw=0.5)
for x in (90, 180, 270):
    ax.axvline(x, ls=":", color="gray")
ax.set_xlabel("θ [deg]")
ax.set_ylabel("φ_p [N m]")
ax.set_title("Actuator: the restoring moment and its equilibria")
save_figure(ax.figure, sys.argv[1] if len(sys.argv) > 1 else "actuator.png")
