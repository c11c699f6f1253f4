"""
Force a reciprocating compressor passes to its foundation (Ex. 2.8.5 and 2.8.6)
====================================================================================

The slider displacement s(theta) = a cos(theta) + b sqrt(1 - rho^2 sin^2(theta)) is
periodic; its Fourier coefficients come from samples over one revolution (the book's
Algorithm Fourier). The piston's inertia force -m s'' drives the housing on its
foundation; each harmonic is transmitted with mu_F(k r0, zeta) and phase psi_k.
"""

import sys

import numpy as np

from mechlti import SecondOrderSystem, periodic
from mechlti.plotting import new_axes, save_figure

a, rho = 0.100, 0.5  # crank [m], a / b
b = a / rho
m, M = 10.0, 200.0  # piston and housing [kg]
w0 = 100 * 2 * np.pi / 60  # 100 rpm
T = 2 * np.pi / w0
housing = SecondOrderSystem.from_natural_frequency(250 * 2 * np.pi / 60, 0.2, mass=M + m)

theta = 2 * np.pi * np.arange(8) / 8
s = a * np.cos(theta) + b * np.sqrt(1 - rho**2 * np.sin(theta) ** 2)
for convention in ("book", "dft"):
    c = periodic.fourier_coefficients(s, T, 4, convention=convention)
    force = c.derivative(2).scaled(-m)  # inertia force of the piston on the housing
    t = np.linspace(0, T, 6001)
    F = periodic.transmitted_force(housing, force, t=t)
    print(f"{convention:>4} convention: harmonics {np.round(F.amplitudes, 3).tolist()} N, "
          f"peak {F.response.max():.3f} N, rms {F.rms:.3f} N")

(ax,) = new_axes(1)
c = periodic.fourier_coefficients(s, T, 4, convention="book")
t = np.linspace(0, 5, 5001)
ax.plot(t, periodic.transmitted_force(housing, c.derivative(2).scaled(-m), t=t).response)
ax.set_xlabel("t [s]")
ax.set_ylabel("force on the foundation [N]")
ax.set_title("Compressor foundation force (Ex. 2.8.6, Fig. 2.62)")
ax.grid(True, alpha=0.3)
save_figure(ax.figure, sys.argv[1] if len(sys.argv) > 1 else "compressor_foundation.png")
