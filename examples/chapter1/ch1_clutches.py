"""
Hydraulic clutches: a first-order model and a rotor with no stiffness (Ex. 1.6.10, 1.6.11)
==========================================================================================

A disk driven at the rate omega(t) drags, through a fluid dashpot c, a disk on an elastic
shaft k: with no inertia the model is first order, thetadot = -(k/c) theta + omega. Driving
a rotor J on a rigid shaft instead gives J thetaddot + c thetadot = c omega: no stiffness, so
the rotor's angle drifts and the model is marginally stable. (Book erratum, Eq. 1.54: the
book calls c > 0, k = 0 asymptotically stable.)
"""

import sys

import control as ct
import numpy as np

from mechlti import models
from mechlti.plotting import new_axes, save_figure

clutch = models.hydraulic_clutch()
print("Ex. 1.6.10:", clutch.equations_of_motion()[0], "= 0")
lin = clutch.linearize({"theta": 0.0}, {"k": 30.0, "c": 2.0})
fo = lin.to_first_order_system()
print(f"first order: time constant {fo.time_constant:.4f} s, {lin.stability}")
rotor = models.clutch_rotor()
print("Ex. 1.6.11:", rotor.equations_of_motion()[0], "= 0")
lin2 = rotor.linearize({"theta": 0.0}, {"J": 0.02, "c": 0.5})
print(f"rotor: k_E = {lin2.stiffness[0, 0]}, {lin2.stability}")

t = np.linspace(0.0, 0.5, 501)
r1 = ct.step_response(lin.ss(), t)  # omega steps to 1 rad/s
r2 = ct.step_response(lin2.ss(["displacement", "velocity"]), t)
ax1, ax2 = new_axes(2, figsize=(6.4, 6.4))
ax1.plot(t, r1.outputs.ravel(), label="elastic shaft: θ → ω c / k")
ax1.set_ylabel("θ [rad]")
ax1.legend()
ax2.plot(t, r2.outputs[1].ravel(), label="rotor rate θ̇ → ω")
ax2.plot(t, r2.outputs[0].ravel(), "--", label="rotor angle θ (drifts)")
ax2.set_xlabel("t [s]")
ax2.set_ylabel("rotor")
ax2.legend()
ax1.set_title("Clutches: responses to a unit step of the driving rate")
save_figure(ax1.figure, sys.argv[1] if len(sys.argv) > 1 else "clutches.png")
