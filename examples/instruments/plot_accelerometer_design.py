"""
Designing an accelerometer from a specification (Section 2.7.7.3)
=================================================================

The reading z of a seismic accelerometer follows the base acceleration to within a
fraction eps of its static sensitivity 1/omega_n^2 up to a frequency ratio r_max. The
damping ratio that makes r_max largest puts the resonant peak at exactly 1 + eps; the
natural frequency then follows from the highest frequency to be measured. The design is
checked on its python-control transfer function.
"""

import sys

import control as ct
import numpy as np

from mechlti import instruments
from mechlti.plotting import new_axes, plot_design, save_figure

f_max = 2000.0  # [Hz]
for eps in (0.01, 0.02, 0.05):
    d = instruments.design_accelerometer(2 * np.pi * f_max, eps, mass=0.002)
    w = np.linspace(0, 2 * np.pi * f_max, 2001)
    g = ct.frequency_response(d.instrument.tf(), w).complex
    worst = np.max(np.abs(np.abs(g) * d.natural_frequency**2 - 1))
    print(f"eps = {eps:.0%}: zeta = {d.damping_ratio:.5f}, f_n = "
          f"{d.natural_frequency / (2 * np.pi):.0f} Hz, k = {d.stiffness:.4g} N/m, "
          f"c = {d.damping:.4g} N s/m, worst error on the tf {worst:.4%}")

# the same tolerance with the Butterworth damping 1/sqrt(2) needs a stiffer sensor
flat = instruments.design_accelerometer(2 * np.pi * f_max, 0.02, damping_ratio=2**-0.5)
print(f"zeta = 0.7071 instead: f_n = {flat.natural_frequency / (2 * np.pi):.0f} Hz")

axes = new_axes(2, figsize=(6.4, 6.4))
plot_design(instruments.design_accelerometer(2 * np.pi * f_max, 0.02), axes=axes)
save_figure(axes[0].figure, sys.argv[1] if len(sys.argv) > 1 else "accelerometer_design.png")
