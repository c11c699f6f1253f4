"""
A five-storey shear building on a shaker table: modes, effective masses, FRF matrix
===================================================================================

Five equal floors (m = 2000 kg) on equal storey stiffnesses (k = 4e6 N/m), fixed at the
base and free at the roof: a fixed-free chain, whose natural frequencies are
:math:`\\omega_j = 2\\sqrt{k/m}\\sin((2j-1)\\pi/(2(2n+1)))`. Rayleigh damping gives 2 % at the
first and third modes. The base excitation acts through the influence vector of ones: the
effective modal masses say how much of the building each mode shakes, and they add up to
the total mass. The figure shows the mode shapes and the roof's accelerance to a force at
each floor, from the modal sum (equal to the direct solve of K - w^2 M + i w C). A study
beyond the book's single-dof examples: the n-dof form of its state equations (end of
Section 2.6), solved by modes.
"""

import sys

import numpy as np

from mechlti import MultiDofSystem, modal
from mechlti.plotting import new_axes, plot_frf_matrix, plot_mode_shapes, save_figure

n, m, k = 5, 2000.0, 4.0e6
K = k * (2 * np.eye(n) - np.eye(n, k=1) - np.eye(n, k=-1))
K[-1, -1] = k  # the roof has one storey spring
M = m * np.eye(n)
w_exact = 2 * np.sqrt(k / m) * np.sin((2 * np.arange(1, n + 1) - 1) * np.pi / (2 * (2 * n + 1)))
alpha, beta = modal.rayleigh_coefficients(w_exact[[0, 2]], [0.02, 0.02])
building = MultiDofSystem(M, modal.rayleigh_damping(M, K, alpha, beta), K,
                          coordinates=[f"floor {i + 1}" for i in range(n)])
modes = building.modes()
eff = modes.effective_masses(np.ones(n))
print(f"first natural frequency {modes.natural_frequencies[0] / (2 * np.pi):.4f} Hz "
      f"(analytic {w_exact[0] / (2 * np.pi):.4f} Hz)")
print("damping ratios", np.round(modes.damping_ratios, 5).tolist())
print(f"effective masses {np.round(eff / eff.sum() * 100, 2).tolist()} % of "
      f"{eff.sum():.1f} kg (total {n * m:.1f} kg)")

w = np.linspace(1.0, 1.3 * w_exact[-1], 2000)
H = building.frf(w, kind="accelerance", dofs=[n - 1])
direct = building.frf(w, kind="accelerance", dofs=[n - 1], method="direct")
print(f"modal sum against the direct solve: {np.max(np.abs(H - direct)) / np.abs(H).max():.1e}")

ax_shapes, ax_m, ax_p = new_axes(3, figsize=(6.4, 9.0), sharex=False)
plot_mode_shapes(modes, coordinates=range(1, n + 1), ax=ax_shapes)
ax_shapes.set_xlabel("floor")
plot_frf_matrix(w, H, [(0, j) for j in (0, 2, 4)], kind="accelerance", axes=(ax_m, ax_p))
ax_m.set_title("Roof accelerance to a force on floors 1, 3 and 5")
save_figure(ax_m.figure, sys.argv[1] if len(sys.argv) > 1 else "shear_building_modes.png")
