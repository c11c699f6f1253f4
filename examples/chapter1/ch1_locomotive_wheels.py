"""
Locomotive wheels and coupler bar: a configuration-dependent mass (Ex. 1.6.4)
=============================================================================

Two wheels roll on a rail, joined by a bar pinned a distance b from their centres. The
generalized mass 3 m a^2 + M (a^2 + 2 a b cos theta + b^2) changes with the angle, and the
centrifugal term -M a b sin(theta) thetadot^2 appears. About theta = pi (bar below the
centres) the linear model oscillates at sqrt(M g b / (3 m a^2 + M (a - b)^2)); the
nonlinear model (python-control's nlsys) follows it for small swings.
"""

import sys

import control as ct
import numpy as np
import sympy as sp

from mechlti import models
from mechlti.plotting import new_axes, save_figure

loco = models.locomotive_wheels()
gf = loco.generalized_forces()
print("m(theta) =", sp.simplify(gf.mass[0]))
print("h =", sp.simplify(gf.h[0]), "; phi_p =", gf.potential[0], "; phi_d =", gf.dissipative[0])
par = {"m": 400.0, "M": 150.0, "a": 0.5, "b": 0.3, "c": 20.0, "g": 9.81}
lin = loco.linearize({"theta": np.pi}, par)
s = lin.to_second_order_system()
print(f"about theta = pi: wn = {s.natural_frequency:.5f} rad/s, zeta = {s.damping_ratio:.5f}, "
      f"{lin.stability}")

t = np.linspace(0.0, 20.0, 2001)
nl = loco.nonlinear_system(par)
fig_axes = new_axes(1)
ax = fig_axes[0]
for swing in (0.1, 1.0):
    x0 = [np.pi + swing, 0.0]
    full = ct.input_output_response(nl, t, 0.0, x0)
    small = ct.initial_response(lin.ss(), t, [swing, 0.0])
    ax.plot(t, full.outputs - np.pi, label=f"nonlinear, {swing} rad")
    ax.plot(t, small.outputs, "--", label=f"linear, {swing} rad")
    print(f"swing {swing} rad: largest gap between the models "
          f"{np.max(np.abs(full.outputs - np.pi - small.outputs)):.2e} rad")
ax.set_xlabel("t [s]")
ax.set_ylabel("θ - π [rad]")
ax.legend()
ax.set_title("Locomotive wheels: nonlinear and linear swings")
save_figure(ax.figure, sys.argv[1] if len(sys.argv) > 1 else "locomotive_wheels.png")
