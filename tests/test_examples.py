"""Every script in examples/ runs, writes its figure and prints the number it is about."""

import glob
import os
import re
import subprocess
import sys

import pytest
from conftest import REPO

SCRIPTS = sorted(glob.glob(os.path.join(REPO, "examples", "*", "*.py")))

# For each script: (a pattern whose groups are numbers in its output, the values they must
# have, the tolerance). The values are the book's, to its printed digits, where the script
# reproduces a worked example; otherwise the closed form's, computed independently.
EXPECTED = {
    "ch1_actuator.py": (r"theta_E =  90.00 deg: asymptotically stable, wn = ([\d.]+) sqrt\(k/m\), "
                        r"zeta = ([\d.]+)", (1.029884, 0.728238), 5e-7),
    "ch1_clutches.py": (r"time constant ([\d.]+) s", (1 / 15,), 5e-5),
    "ch1_control_surface.py": (r"theta_E = ([-\d.]+) deg, asymptotically stable", (0.0,), 5e-5),
    "ch1_crank_spring.py": (r"at 45 deg: ([\d.]+) .*\n.*near ([\d.]+) deg; zero at ([\d.]+) deg",
                            (0.324423, 65.07, 120.0), 5e-3),
    "ch1_eccentric_plate.py": (r"psi_E =  138.5904 deg: k_E = ([-+\d.]+) m g a.*\n"
                               r"psi_E =  180.0000 deg: k_E = ([-+\d.]+) m g a",
                               (-0.875, 0.5), 5e-5),
    "ch1_gear_trains.py": (r"stops at theta = ([\d.]+) rad", (12.292,), 5e-4),
    "ch1_hanging_mass.py": (r"wn = ([\d.]+) rad/s, zeta = ([\d.]+), static deflection ([\d.]+) mm",
                            (20.0, 0.1, 24.525), 5e-4),
    "ch1_locomotive_wheels.py": (r"wn = ([\d.]+) rad/s, zeta = ([\d.]+)", (1.20110, 0.05442), 5e-6),
    "ch1_motor_cam.py": (r"friction power check, phi_d psidot \+ Delta = (0)", (0.0,), 0.0),
    "ch1_overhead_crane.py": (r"a =  3.00 m/s²: rod down at\s+([\d.]+) deg .*wn = ([\d.]+) rad/s",
                              (17.0042, 3.922716), 5e-5),
    "ch1_transport_links.py": (r"theta_E = ([\d.]+) deg: asymptotically stable, wn = ([\d.]+)",
                               (36.8699, 6.26418), 5e-5),
    "plot_accelerometer_design.py": (r"eps = 2%: zeta = ([\d.]+).*worst error on the tf ([\d.]+)%",
                                     (0.63362, 2.0), 5e-5),
    "plot_compressor_foundation.py": (r"book convention: .*peak ([\d.]+) N", (256.3,), 0.05),
    "plot_coulomb_decay.py": (r"(\d+) half cycles, stops at t = ([\d.]+) s at x = ([-\d.]+) m",
                              (5, 1.5708, -0.005), 5e-5),
    "plot_elevator.py": (r"omega_n = ([\d.]+) rad/s.*\n.*5 x weight: ([\d.]+) m/s",
                         (26.47, 1.4824), 5e-3),
    "plot_isolation_truck_bus.py": (r"truck ([\d.]+), bus ([\d.]+), ratio ([\d.]+)",
                                    (5.1228, 1.4679, 3.490), 5e-4),
    "plot_landing_gear.py": (r"zeta = ([\d.]+), omega_n = ([\d.]+) rad/s.*\n.*\n"
                             r"peak ground force (\d+) kN", (0.4304, 6.9609, 6636), 0.5),
    # the fixed-free chain's analytic first frequency, the total mass, modal = direct
    "plot_shear_building_modes.py": (r"first natural frequency ([\d.]+) Hz \(analytic ([\d.]+) "
                                     r"Hz\)(?:.|\n)*% of ([\d.]+) kg(?:.|\n)*direct solve: "
                                     r"([\d.e+-]+)", (2.0259, 2.0259, 10000.0, 0.0), 5e-5),
    # the design's own limit, and the SRS at its frequency equal to it (Q = 5 both)
    "plot_shock_isolator.py": (r"peak transmitted acceleration ([\d.]+) g(?:.|\n)*at the "
                               r"mount's frequency: ([\d.]+) g", (10.0, 10.0), 5e-4),
    # the specification's grms (exact power-law integral) and the stroke check
    "plot_random_accelerometer.py": (r"specification: ([\d.]+) g rms\nrms travel ([\d.]+) um",
                                     (6.064, 0.6922), 5e-4),
    "plot_test_pad.py": (r"zeta = ([\d.]+), omega_n = ([\d.]+) rad/s\n"
                         r"largest excursion ([\d.]+) m", (0.04711, 3.1451, 0.02595), 5e-5),
    # the peak checked against solve_ivp of the two pieces at rtol 1e-12: 0.035361305 m
    "plot_thruster_pulse.py": (r"peak displacement ([\d.]+) m", (0.0353613,), 5e-8),
    "plot_vehicle_bump.py": (r"undamped, r = 1: max z/B = ([\d.]+)", (1.570796,), 5e-7),
    # identified against the frame's own modes (the first mode's wn and its exact value;
    # zeta within 10 %: the leakage bias of H1 with 8192-sample segments)
    "plot_modal_test.py": (r"mode 1: wn = ([\d.]+) rad/s \(exact ([\d.]+)\)(?:.|\n)*largest "
                           r"error: wn ([\d.e+-]+), zeta ([\d.e+-]+)",
                           (39.099, 39.099, 0.0, 0.0), 0.1),
    # closed-form ZOH and control.c2d agree to rounding; simulate equals forced_response
    "plot_zoh_landing_gear.py": (r"Phi ([\d.e+-]+), Gamma ([\d.e+-]+)\n.*difference\| ([\d.e+-]+) m",
                                 (0.0, 0.0, 0.0), 1e-12),
}


def test_examples_exist_and_each_has_its_number():
    assert len(SCRIPTS) >= 4
    assert sorted(EXPECTED) == sorted(os.path.basename(s) for s in SCRIPTS)


@pytest.mark.parametrize("script", SCRIPTS, ids=os.path.basename)
def test_example_runs(script, tmp_path):
    out = tmp_path / "figure.png"
    r = subprocess.run([sys.executable, script, str(out)], capture_output=True, text=True,
                       cwd=tmp_path, timeout=300, env=dict(os.environ, MPLBACKEND="Agg"))
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:4] == b"\x89PNG"
    pattern, values, tol = EXPECTED[os.path.basename(script)]
    m = re.search(pattern, r.stdout)
    assert m, f"{os.path.basename(script)} did not print {pattern!r}:\n{r.stdout}"
    got = [float(g) for g in m.groups()]
    assert got == pytest.approx(list(values), abs=tol), r.stdout
