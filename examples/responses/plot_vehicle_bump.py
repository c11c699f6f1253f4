"""
A vehicle crossing a half-sine bump (Section 2.7.8, Ex. 2.7.1 and 2.7.2)
=============================================================================

The bump is the sum of two unilateral sines, the second delayed by half a period, so the
response is the superposition of two total harmonic responses. Undamped at r = 0.5 the
body overshoots to sqrt(3) B; at r = 1 (resonance) it stays bounded at pi B / 2; a damped
suspension (zeta = 0.707) peaks at 1.14 B and settles.
"""

import sys

import numpy as np

from mechlti import harmonic
from mechlti.plotting import new_axes, save_figure

wn = 2 * np.pi  # 1 Hz suspension
t = np.linspace(0.0, 4.0, 4001)
(ax,) = new_axes(1)
for zeta, wavelength, label in ((0.0, 2.0, "undamped, r = 0.5"), (0.0, 1.0, "undamped, r = 1"),
                                (0.707, 2.0, "zeta = 0.707, r = 0.5")):
    z = harmonic.bump_response(wn, zeta, t, wavelength, speed=1.0)
    print(f"{label:>22}: max z/B = {z.max():.6f} at t = {t[np.argmax(z)]:.3f} s")
    ax.plot(t, z, label=label)
ax.set_xlabel("t [s]")
ax.set_ylabel("z / B [-]")
ax.set_title("Vehicle over a half-sine bump (Exs. 2.7.1, 2.7.2)")
ax.legend()
save_figure(ax.figure, sys.argv[1] if len(sys.argv) > 1 else "vehicle_bump.png")
