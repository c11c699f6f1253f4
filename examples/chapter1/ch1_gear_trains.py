"""
Epicyclic train and rack and pinion: indifferent equilibria (Ex. 1.6.3, 1.9.4, 1.9.5)
=====================================================================================

An arm carries a planet that rolls inside a fixed ring gear, in a horizontal plane; a pinion
rolls on a rack. Neither has a potential energy that depends on its angle, so every
configuration is an equilibrium and the search says so. Only the relative rates of the
bodies at a joint dissipate energy: the planet turns at -a thetadot / b relative to the arm.
With damping, a spin decays and the angle settles wherever it ends up.
"""

import sys

import control as ct
import numpy as np
import sympy as sp

from mechlti import models
from mechlti.plotting import new_axes, save_figure

train = models.epicyclic_train()
print("T =", sp.factor(sp.simplify(train.T)))
print("Delta =", sp.factor(sp.simplify(train.D)))
par = {"m": 0.5, "M": 1.2, "a": 0.2, "b": 0.05, "c_O": 1e-3, "c_C": 2e-3}
try:
    train.equilibria(par)
except ValueError as exc:
    print("equilibria:", exc)
rack = models.rack_and_pinion()
print("rack and pinion:", rack.equations_of_motion()[0], "= 0")

lin = train.linearize({"theta": 0.0}, par)
t = np.linspace(0.0, 30.0, 601)
r = ct.initial_response(lin.ss(["displacement", "velocity"]), t, [0.0, 5.0])
print(f"spun at 5 rad/s, the arm stops at theta = {r.outputs[0, -1]:.3f} rad "
      f"({lin.stability})")
ax1, ax2 = new_axes(2, figsize=(6.4, 6.4))
ax1.plot(t, r.outputs[1])
ax1.set_ylabel("θ̇ [rad/s]")
ax2.plot(t, r.outputs[0])
ax2.set_ylabel("θ [rad]")
ax2.set_xlabel("t [s]")
ax1.set_title("Epicyclic train: a spin decays, the angle stays where it stops")
save_figure(ax1.figure, sys.argv[1] if len(sys.argv) > 1 else "gear_trains.png")
