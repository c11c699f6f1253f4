"""
Free vibration with Coulomb friction: a linear decay to a stop (Section 2.9)
============================================================================

Between stops the mass is an undamped oscillator about +-mu N / k; each half cycle loses
2 mu N / k of amplitude, and the motion ends at the first stop inside the stick band
-mu N / k <= x <= mu N / k. Compared with the exponential decay of the viscous damper
that dissipates as much energy in the first cycle.
"""

import sys

import numpy as np

from mechlti import coulomb, damping, sdof
from mechlti.plotting import new_axes, save_figure

m, k, friction = 1.0, 100.0, 1.0
x0 = 0.105
t = np.linspace(0, 2.5, 2501)
r = coulomb.coulomb_response(m, k, friction, t, x0)
print(f"rest positions {np.round(r.rest_positions, 4).tolist()} m, "
      f"{r.half_cycles} half cycles, stops at t = {r.stop_time:.4f} s "
      f"at x = {r.final_position:.4f} m")
wn = np.sqrt(k / m)
c_eq = damping.coulomb_equivalent_damping(friction, wn, x0)
zeta = c_eq / (2 * np.sqrt(k * m))
print(f"equivalent viscous damping at the first amplitude: c = {c_eq:.4f} N s/m, "
      f"zeta = {zeta:.4f}")

(ax,) = new_axes(1)
ax.plot(t, r.displacement, label="Coulomb friction")
ax.plot(t, sdof.free_response(wn, zeta, t, x0, 0.0), "--", label=f"viscous, ζ = {zeta:.3f}")
delta = friction / k
ax.axhspan(-delta, delta, alpha=0.15, label="stick band")
ax.set_xlabel("t [s]")
ax.set_ylabel("x [m]")
ax.set_title("Mass-spring with Coulomb friction (Section 2.9)")
ax.legend()
save_figure(ax.figure, sys.argv[1] if len(sys.argv) > 1 else "coulomb_decay.png")
