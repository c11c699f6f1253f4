"""
Overhead transport with three links, Exercise 1.5 (Section 1.11)
================================================================

The exercise gives the model thetaddot + (12/5) c/(m l^2) thetadot
+ (2 g / (5 l)) (4 sin theta - 3 cos theta) = 0. Written as energies, the equilibria are
the roots of tan(theta) = 3/4, at 36.87 deg (stable, wn = sqrt(2 g / l)) and 216.87 deg
(unstable).
"""

import sys

import numpy as np
import sympy as sp
from sympy.physics.mechanics import dynamicsymbols

from mechlti.lagrange import LagrangeModel
from mechlti.plotting import new_axes, save_figure

t = dynamicsymbols._t
th = dynamicsymbols("theta")
c, m, ell, g = sp.symbols("c m l g", positive=True)
V = -2 * g / (5 * ell) * (4 * sp.cos(th) + 3 * sp.sin(th))  # per unit generalized mass
model = LagrangeModel([th], th.diff(t) ** 2 / 2, V,
                      sp.Rational(6, 5) * c / (m * ell**2) * th.diff(t) ** 2)
par = {c: 0.02, m: 1.5, ell: 0.5, g: 9.81}
for eq in model.equilibria(par, search=(0.0, 2 * np.pi)):
    lin = model.linearize({"theta": eq["theta"]}, par)
    line = f"theta_E = {np.degrees(eq['theta']):.4f} deg: {eq.stability}"
    if lin.stiffness[0, 0] > 0:
        s = lin.to_second_order_system()
        line += (f", wn = {s.natural_frequency:.5f} rad/s "
                 f"(sqrt(2g/l) = {np.sqrt(2 * 9.81 / 0.5):.5f}), zeta = {s.damping_ratio:.5f}")
    print(line)

x = np.linspace(0, 2 * np.pi, 721)
(ax,) = new_axes(1)
ax.plot(np.degrees(x), sp.lambdify(th, V.subs(par), "numpy")(x))
ax.axvline(np.degrees(np.arctan(0.75)), ls=":", color="gray")
ax.axvline(np.degrees(np.arctan(0.75)) + 180, ls=":", color="gray")
ax.set_xlabel("θ [deg]")
ax.set_ylabel("V per unit generalized mass [1/s²]")
ax.set_title("Exercise 1.5: potential and equilibria")
save_figure(ax.figure, sys.argv[1] if len(sys.argv) > 1 else "transport_links.png")
