"""
An electronics box on a mount, designed against a 50 g, 11 ms half-sine shock
=============================================================================

The box (20 kg) may see at most 10 g. ``design_isolator_for`` finds the stiffest mount
(10 % damping) whose exact peak transmitted acceleration is 10 g; the figure shows the
base pulse, the box's absolute acceleration and the mount's travel, from the closed-form
pulse response (Section 2.5: the half-sine as two shifted unilateral sines), and the
shock response spectrum of the pulse with the design's natural frequency marked. A design
study beyond the book's examples, on its isolator of Section 2.7.7.1.
"""

import sys

import numpy as np

from mechlti import instruments, shock
from mechlti.plotting import new_axes, save_figure

g = 9.81
pulse = shock.HalfSine(50 * g, 0.011)
design = instruments.design_isolator_for(pulse, 10 * g, 20.0, damping_ratio=0.1)
fn = design.natural_frequency / (2 * np.pi)
print(f"mount: fn = {fn:.4f} Hz, k = {design.stiffness:.1f} N/m, c = {design.damping:.2f} N s/m")
print(f"peak transmitted acceleration {design.transmitted / g:.4f} g, travel "
      f"{1e3 * design.travel:.2f} mm")

t = np.linspace(0.0, 0.25, 5001)
acc = pulse.response(design.natural_frequency, 0.1, t, output="acceleration")
travel = pulse.response(design.natural_frequency, 0.1, t, output="displacement")
sr = 100_000.0
tt = np.arange(0.0, 0.011, 1 / sr)
freq = np.geomspace(1.0, 1000.0, 200)
srs = shock.shock_response_spectrum(tt, pulse(tt), freq, 0.1)
print(f"SRS (Q = 5) at the mount's frequency: {np.interp(fn, freq, srs.maximax) / g:.4f} g")

ax1, ax2, ax3 = new_axes(3, figsize=(6.4, 8.0), sharex=False)
ax1.plot(t * 1e3, pulse(t) / g, label="base (half-sine)")
ax1.plot(t * 1e3, acc / g, label="box")
ax1.set_ylabel("acceleration [g]")
ax1.set_xlabel("t [ms]")
ax1.legend()
ax2.plot(t * 1e3, travel * 1e3)
ax2.set_ylabel("mount travel [mm]")
ax2.set_xlabel("t [ms]")
ax3.loglog(freq, srs.maximax / g, label="maximax")
ax3.loglog(freq, srs.residual / g, "--", label="residual")
ax3.axvline(fn, color="k", lw=0.8, label=f"mount {fn:.2f} Hz")
ax3.set_xlabel("natural frequency [Hz]")
ax3.set_ylabel("SRS, Q = 5 [g]")
ax3.legend()
for ax in (ax1, ax2, ax3):
    ax.grid(True, which="both", alpha=0.3)
ax1.set_title("Shock isolation of a 20 kg box: 50 g, 11 ms half-sine to 10 g")
save_figure(ax1.figure, sys.argv[1] if len(sys.argv) > 1 else "shock_isolator.png")
