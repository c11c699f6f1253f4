"""
Aircraft control surface driven by motion and by torque (Ex. 1.6.9)
===================================================================

A bar hangs from a slider positioned by a stepper motor, u(t), and a second motor applies a
torque tau(t); a spring and a dashpot tie the bar to a second slider. The generalized force
splits into the book's four parts, and the linear model keeps every input channel apart:
the slider's position, velocity and acceleration (motion-driven) and the torque
(force-driven).
"""

import sys

import control as ct
import numpy as np
import sympy as sp

from mechlti import models
from mechlti.plotting import new_axes, save_figure

surface = models.control_surface()
gf = surface.generalized_forces()
for label, part in [("(i) force-controlled", gf.force), ("(ii) motion-controlled", gf.motion),
                    ("(iii) potential", gf.potential), ("(iv) dissipative", gf.dissipative)]:
    print(f"{label:24s}", sp.factor(part[0]))

par = {"m": 0.8, "l": 0.4, "k": 50.0, "c": 0.6, "g": 9.81}
(eq,) = surface.equilibria(par, inputs={"u": 0.4}, search=(-1.5, 1.5))
lin = surface.linearize({"theta": eq["theta"]}, par, inputs={"u": 0.4})
print(f"with the slider at u = l: theta_E = {np.degrees(eq['theta']):.4f} deg, {eq.stability}")
print("input channels:", list(zip(lin.input_names, lin.input_kinds, strict=True)))
sys_ = lin.ss(name="surface")
w = np.logspace(0, 3, 400)
(ax,) = new_axes(1)
for name in ("tau", "u"):
    g = ct.frequency_response(sys_[0, lin.input_names.index(name)], w)
    ax.loglog(w, np.abs(g.complex).ravel(), label=f"θ / {name}")
ax.set_xlabel("ω [rad/s]")
ax.set_ylabel("|G|")
ax.legend()
ax.set_title("Control surface: response to torque and to slider position")
save_figure(ax.figure, sys.argv[1] if len(sys.argv) > 1 else "control_surface.png")
