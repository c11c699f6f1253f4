"""
Overhead crane: a rod hanging from a cart whose motion is prescribed (Ex. 1.6.5, 1.6.6, 1.9.1 and 1.10.1)
=========================================================================================================

A constant cart acceleration a tilts the rod to tan(theta_E) = a / g; about that rod-down
equilibrium the undamped rod oscillates at wn = sqrt(3 sqrt(a^2 + g^2) / (2 l)), and the
rod-up equilibrium is unstable. The lambdified linearizer evaluates the whole sweep at once.
"""

import sys

import numpy as np
import sympy as sp

from mechlti import models
from mechlti.plotting import new_axes, save_figure

crane = models.overhead_crane(motor=True)
print("equation of motion:", sp.simplify(crane.equations_of_motion()[0]), "= 0")
print("inputs:", [str(u) for u in crane.motion_inputs], "(motion),",
      [str(u) for u in crane.force_inputs], "(force)")
par = {"M": 500.0, "m": 50.0, "l": 1.0, "c": 0.0, "g": 9.81}
for a in (0.0, 3.0, 9.81):
    down, up = crane.equilibria(par, inputs={"u_ddot": a}, search=(-1.5, 4.5))
    lin = crane.linearize({"theta": down["theta"]}, par, inputs={"u_ddot": a})
    wn = np.sqrt(lin.stiffness[0, 0] / lin.mass[0, 0])
    print(f"a = {a:5.2f} m/s²: rod down at {np.degrees(down['theta']):8.4f} deg "
          f"({down.stability}, wn = {wn:.6f} rad/s); rod up {up.stability}")
print("found by", down.method)

a, g = sp.symbols("a g", positive=True)
sweep = crane.linearizer({"theta": sp.atan(a / g)}, inputs={"u_ddot": a})
acc = np.linspace(0.0, 20.0, 201)
res = sweep(a=acc, g=9.81, l=1.0, m=50.0, c=0.0)
lin = crane.linearize({"theta": 0.0}, {**par, "c": 5.0})
sys_ = lin.ss(name="crane")
print("state space:", sys_.state_labels, "inputs", sys_.input_labels)

ax1, ax2 = new_axes(2, figsize=(6.4, 6.4))
ax1.plot(acc, np.degrees(np.arctan(acc / 9.81)))
ax1.set_ylabel("θ_E [deg]")
ax2.plot(acc, res.natural_frequency)
ax2.set_ylabel("ω_n [rad/s]")
ax2.set_xlabel("cart acceleration a [m/s²]")
ax1.set_title("Overhead crane: tilt and frequency of the rod")
save_figure(ax1.figure, sys.argv[1] if len(sys.argv) > 1 else "overhead_crane.png")
