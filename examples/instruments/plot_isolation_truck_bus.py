"""
Vibration isolation: the pneumatic hammer, and the truck against the bus (Section 2.7.7.1)
==========================================================================================

The force a vibrating tool passes to the operator's hands, and the motion a road passes to
a vehicle body, are both scaled by the transmissibility mu_F(r, zeta). It is 1 at
r = sqrt(2) for every damping ratio, so isolation needs the operating frequency well
above sqrt(2) omega_n. Damping lowers the resonant peak (the lightly damped truck, zeta
0.1, peaks 3.5 times higher than the bus, zeta 0.5; the book says "around four") but
raises the transmissibility in the isolation range.
"""

import sys

import numpy as np

from mechlti import harmonic, instruments
from mechlti.plotting import new_axes, plot_magnification_family, save_figure

r = np.linspace(0, 3, 30001)
truck = harmonic.transmissibility(r, 0.1).max()
bus = harmonic.transmissibility(r, 0.5).max()
print(f"peak transmissibility: truck {truck:.4f}, bus {bus:.4f}, ratio {truck / bus:.3f}")
print(f"at r = 3: truck {harmonic.transmissibility(3.0, 0.1):.4f}, "
      f"bus {harmonic.transmissibility(3.0, 0.5):.4f}")

# a 3 kg pneumatic hammer beating at 25 Hz: mounts for 10 % transmitted force
for zeta in (0.05, 0.2, 0.5):
    d = instruments.design_isolator(2 * np.pi * 25.0, 0.10, 3.0, damping_ratio=zeta)
    print(f"hammer mount, zeta = {zeta}: k <= {d.stiffness:.0f} N/m "
          f"(f_n = {d.natural_frequency / (2 * np.pi):.2f} Hz), "
          f"peak transmissibility at start-up {d.resonant_transmissibility:.2f}")

axes = new_axes(2, figsize=(6.4, 6.4))
plot_magnification_family("transmissibility", (0.0, 0.1, 0.2, 0.5, 0.707, 1.0), axes=axes)
axes[0].axvline(np.sqrt(2), color="k", lw=0.8, ls="--")
save_figure(axes[0].figure, sys.argv[1] if len(sys.argv) > 1 else "isolation.png")
