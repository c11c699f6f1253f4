"""
An accelerometer flat to 2 % up to 1 kHz on a random vibration test
===================================================================

The test is 0.04 g²/Hz from 80 to 350 Hz with +3 and -3 dB/octave ramps from 20 Hz and
to 2000 Hz (6.06 g rms). The accelerometer of ``design_accelerometer`` (ζ = 0.6336) is
checked against a 10 µm stroke: its seismic mass's rms travel, and the expected peak over
a one-minute test (Davenport's peak factor). The figure shows the specification, the
response PSD of the relative displacement, and its cumulative rms. A design study beyond
the book's examples: the accelerometer of Section 2.7.7.3 under a random environment.
"""

import sys

import numpy as np

from mechlti import SecondOrderSystem, instruments, shock
from mechlti.plotting import new_axes, save_figure

g2 = 9.81**2
spec = shock.PSDSpec.from_slopes([20, 80, 350, 2000], [3.0, 0.0, -3.0], (80, 0.04 * g2))
acc = instruments.design_accelerometer(2 * np.pi * 1000, 0.02, mass=0.005)
print(f"specification: {spec.rms / 9.81:.3f} g rms")
rms = acc.check(spec, 10e-6)
peak = acc.check(spec, 10e-6, duration=60.0)
print(f"rms travel {rms.value * 1e6:.4f} um; expected peak over 60 s "
      f"{peak.value * 1e6:.4f} um against a 10 um stroke: "
      f"{'passes' if peak.passes else 'fails'} (margin {peak.margin:.2f})")

s = SecondOrderSystem(1.0, 2 * acc.damping_ratio * acc.natural_frequency,
                      acc.natural_frequency**2)
f = np.geomspace(20, 2000, 2000)
w = 2 * np.pi * f
H = -1.0 / (s.stiffness - w * w + 1j * s.damping * w)  # relative displacement / base accel.
response = np.abs(H) ** 2 * spec(f)
cumulative = np.sqrt(np.concatenate([[0.0], np.cumsum(0.5 * (response[1:] + response[:-1])
                                                       * np.diff(f))]))
ax1, ax2 = new_axes(2, figsize=(6.4, 6.4))
(l1,) = ax1.loglog(f, spec(f) / g2, label="base acceleration [g²/Hz] (left)")
ax1.set_ylabel("PSD [g²/Hz]")
ax1.set_title("Accelerometer on a 6.06 g rms random test")
ax1b = ax1.twinx()
(l2,) = ax1b.loglog(f, response * 1e12, color="C1", label="relative displacement [µm²/Hz]")
ax1.legend(handles=[l1, l2], loc="lower center", fontsize="small")
ax1b.set_ylabel("response PSD [µm²/Hz]")
ax2.semilogx(f, cumulative * 1e6)
ax2.axhline(rms.value * 1e6, ls="--", color="k", lw=0.8, label="rms (quadrature)")
ax2.set_ylabel("cumulative rms travel [µm]")
ax2.set_xlabel("f [Hz]")
ax2.legend()
for ax in (ax1, ax2):
    ax.grid(True, which="both", alpha=0.3)
save_figure(ax1.figure, sys.argv[1] if len(sys.argv) > 1 else "random_accelerometer.png")
