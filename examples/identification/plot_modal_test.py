"""
A modal test on a three-storey frame: from force and response records to modes
===============================================================================

A shaker drives the first floor of a three-dof chain (Rayleigh damping, 2 % at 40 and
160 rad/s) with random force; accelerometers would give the three floors' responses, here
simulated with the exact zero-order hold. :func:`mechlti.frf.estimate_frf` forms H1 and
the coherence from the records (Welch averaging, Hann segments), the stabilisation
diagram shows the poles that persist as the LSCF model order grows, and
:func:`mechlti.identify.fit_modes` fits the three modes at once. The identified natural
frequencies, damping ratios and mode shapes (MAC) are compared with the structure's own
normal modes. A design study beyond the book, on its identification of Section 2.4 taken
to several modes.
"""

import sys

import numpy as np

from mechlti import MultiDofSystem, discrete, frf, identify, modal
from mechlti.plotting import new_axes, plot_stabilisation, save_figure

M = np.diag([2.0, 1.5, 1.0])  # floor masses [kg]
K = 1e4 * np.array([[2.0, -1.0, 0.0], [-1.0, 2.0, -1.0], [0.0, -1.0, 1.0]])  # [N/m]
alpha, beta = modal.rayleigh_coefficients([40.0, 160.0], [0.02, 0.02])
frame = MultiDofSystem(M, modal.rayleigh_damping(M, K, alpha, beta), K, input_matrix=[1, 0, 0])
truth = frame.modes()

T, N = 2e-3, 2**18  # 500 Hz, 524 s of random force
force = np.random.default_rng(10).standard_normal(N)
response = discrete.simulate(frame, T, force).outputs
estimate = frf.estimate_frf(np.arange(N) * T, force, response, segment=8192)
H = estimate.frf[:, :, 0]  # the column of the FRF matrix for the force at floor 1

band = (20.0, 200.0)
diagram = identify.stabilisation_diagram(estimate.frequency, H, max_order=32, band=band)
fit = identify.fit_modes(estimate.frequency, H, 3, band=band)
mac = np.diag(fit.mac(truth.shapes))
for j in range(3):
    print(f"mode {j + 1}: wn = {fit.natural_frequencies[j]:.3f} rad/s "
          f"(exact {truth.natural_frequencies[j]:.3f}), zeta = {fit.damping_ratios[j]:.4f} "
          f"(exact {truth.damping_ratios[j]:.4f}), MAC {mac[j]:.5f}")
wn_error = np.max(np.abs(fit.natural_frequencies / truth.natural_frequencies - 1))
zeta_error = np.max(np.abs(fit.damping_ratios / truth.damping_ratios - 1))
print(f"largest error: wn {wn_error:.1e}, zeta {zeta_error:.1e} (the leakage of the Hann "
      "segments biases zeta up)")

ax1, ax2 = new_axes(2, figsize=(7.0, 7.6), sharex=False)
plot_stabilisation(diagram, estimate.frequency, H, fit=fit, ax=ax1)
keep = (estimate.frequency >= band[0]) & (estimate.frequency <= band[1])
ax2.plot(estimate.frequency[keep], estimate.coherence[keep])
ax2.set_xlabel("ω [rad/s]")
ax2.set_ylabel("coherence [-]")
ax2.legend([f"floor {i + 1}" for i in range(3)], fontsize="small")
ax2.grid(True, alpha=0.3)
ax2.set_title("coherence of H1: dips at the resonances (leakage), and at floor 1's "
              "antiresonance")
save_figure(ax1.figure, sys.argv[1] if len(sys.argv) > 1 else "modal_test.png")
