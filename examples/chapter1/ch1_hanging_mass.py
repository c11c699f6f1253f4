"""
Mass hanging on a spring and a dashpot: where the coordinate starts (Ex. 1.10.4)
================================================================================

Measured from the unloaded spring, xi obeys m xi'' + c xi' + k xi = m g, a constant input,
and the equilibrium xi_E = m g / k comes out of the symbolic route. Measured from that
equilibrium, x = xi - m g / k obeys the homogeneous m x'' + c x' + k x = 0: constant forces
drop out when the coordinate starts at the equilibrium.
"""

import sys

import numpy as np
import sympy as sp

from mechlti import models, sdof
from mechlti.plotting import new_axes, save_figure

unloaded = models.hanging_mass("unloaded")
fromeq = models.hanging_mass("equilibrium")
print("from the unloaded spring:  ", sp.expand(unloaded.equations_of_motion()[0]), "= 0")
print("from the static equilibrium:", sp.expand(fromeq.equations_of_motion()[0]), "= 0")
(eq,) = unloaded.equilibria()
print("symbolic equilibrium: xi_E =", eq["xi"], f"({eq.method})")
par = {"m": 2.0, "k": 800.0, "c": 8.0, "g": 9.81}
s = unloaded.linearize({"xi": 2.0 * 9.81 / 800.0}, par).to_second_order_system()
print(f"wn = {s.natural_frequency:.4f} rad/s, zeta = {s.damping_ratio:.4f}, static deflection "
      f"{1000 * 2.0 * 9.81 / 800.0:.3f} mm")

t = np.linspace(0.0, 1.5, 1501)
x = sdof.free_response(s.natural_frequency, s.damping_ratio, t, 0.01, 0.0)
(ax,) = new_axes(1)
ax.plot(t, 1000 * (x + 2.0 * 9.81 / 800.0), label="ξ, from the unloaded spring")
ax.plot(t, 1000 * x, label="x, from the equilibrium")
ax.set_xlabel("t [s]")
ax.set_ylabel("displacement [mm]")
ax.legend()
ax.set_title("Hanging mass released 10 mm below its equilibrium")
save_figure(ax.figure, sys.argv[1] if len(sys.argv) > 1 else "hanging_mass.png")
