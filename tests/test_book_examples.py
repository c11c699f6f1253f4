"""Worked examples of Angeles, Sections 2.2 to 2.5, as regression tests.

Each test cites its example and sets its tolerance from the digits the book prints
(half a unit in the last printed digit, unless the book's own rounding of intermediate
values moves the last digit, which is then said).
"""

import control as ct
import numpy as np
import pytest
from scipy import optimize

from mechlti import FirstOrderSystem, SecondOrderSystem, damping, sdof
from mechlti.tour import landing_gear_study

G = 9.81


def test_ex_2_2_1_tugboat_and_barge_no_collision():
    # no collision iff tau_B < tau_T: the barge (ahead) slows faster... the gap between
    # tug (behind) and barge d(t) = d0 + v0 [tau_T (1 - e^{-t/tau_T}) - ...] must stay >= d0
    # when the tug stops first. Barge tau_B = m_B/c_B, tug tau_T = m_T/c_T.
    barge = FirstOrderSystem.from_mass_damper(mass=5e5, damping=5e4)  # tau 10 s
    tug = FirstOrderSystem.from_mass_damper(mass=2e5, damping=1e4)  # tau 20 s
    t = np.linspace(0, 200, 2001)
    v0 = 3.0
    # distance travelled = v0 tau (1 - e^{-t/tau}) = v0 * h_S(t) with a = 1/tau
    d_barge = v0 * barge.step_response(t) / barge.input_gain
    d_tug = v0 * tug.step_response(t) / tug.input_gain
    assert barge.free_response(5.0, v0) == pytest.approx(v0 * np.exp(-0.5))
    assert np.all(d_tug - d_barge >= 0)  # tau_B < tau_T: the tug catches up
    assert barge.time_constant < tug.time_constant


def test_ex_2_3_1_elevator():
    # The solution uses 5000 + 12 x 750 = 14000 N (erratum E8) and k = 1000 kN/m.
    k = 1e6
    m = 14000 / G
    cab = SecondOrderSystem(m, 0.0, k)
    assert m == pytest.approx(1427, abs=0.5)
    assert cab.natural_frequency == pytest.approx(26.47, abs=0.005)
    assert cab.natural_frequency / (2 * np.pi) == pytest.approx(4.213, abs=5e-4)
    x_u = m * G / k

    def peak_tension(w):  # sudden arrest at speed w: x(0) = 0, x'(0) = w, from equilibrium
        t = np.linspace(0, 2 * np.pi / cab.natural_frequency, 20001)
        return np.max(k * (x_u + cab.free_response(t, 0.0, w)))

    def slack_tension(w):
        t = np.linspace(0, 2 * np.pi / cab.natural_frequency, 20001)
        return np.min(k * (x_u + cab.free_response(t, 0.0, w)))

    w1 = optimize.brentq(lambda w: peak_tension(w) - 5 * m * G, 0.01, 10, xtol=1e-10)
    w2 = optimize.brentq(slack_tension, 0.01, 10, xtol=1e-10)
    # book: w1 = 1.4824 m/s, w2 = 0.3706 m/s (4 decimals; sampling the period at 20001
    # points costs at most 1e-8 relative)
    assert w1 == pytest.approx(1.4824, abs=5e-5)
    assert w2 == pytest.approx(0.3706, abs=5e-5)
    # with the statement's own data, 4905 + 12 x 735.75 = 13734 N (erratum E8)
    cab2 = SecondOrderSystem(13734 / G, 0.0, k)
    assert cab2.natural_frequency == pytest.approx(26.726, abs=5e-4)
    assert 4 * G / cab2.natural_frequency == pytest.approx(1.4682, abs=5e-5)
    # erratum E9: 200 kN/m raises w by sqrt(5), not 25; 25x needs k / 625 = 1.6 kN/m
    assert G / SecondOrderSystem(m, 0, 2e5).natural_frequency == pytest.approx(0.8287, abs=5e-5)
    assert (SecondOrderSystem(m, 0, 1.6e3).natural_frequency
            == pytest.approx(cab.natural_frequency / 25, rel=1e-12))


def test_ex_2_3_2_landing_gear():
    s = landing_gear_study()
    assert s.decrement == pytest.approx(2.9957, abs=5e-5)
    assert s.system.damping_ratio == pytest.approx(0.4304, abs=5e-5)
    # the book prints 6.9609 for 6.96081: it divides by the rounded sqrt(1 - zeta^2)
    assert s.system.natural_frequency == pytest.approx(6.9609, abs=1e-4)
    assert s.system.damped_frequency == pytest.approx(2 * np.pi, rel=1e-14)
    assert s.system.stiffness / 1e3 == pytest.approx(4939, abs=0.5)
    assert s.system.damping / 1e3 == pytest.approx(610.8, abs=0.05)
    # the book prints 0.2024 for 0.20246 (truncated), and x(t_M) = 0.2956 for 0.29571 (it
    # rounds zeta and omega_n first): one unit in the last digit of slack on both
    assert s.static_deflection == pytest.approx(0.2024, abs=1e-4)
    assert s.peak_displacement == pytest.approx(0.2956, abs=2e-4)
    assert s.peak_force / 1e3 == pytest.approx(6636, abs=0.5)
    assert s.peak_time == pytest.approx(0.05900, abs=5e-6)  # catalog golden value


def test_ex_2_3_2_landing_gear_peak_force_by_python_control():
    # independent route: simulate the StateSpace and take the maximum on a fine grid
    s = landing_gear_study()
    sys = s.system.ss(["displacement", "velocity"])
    t = np.linspace(0, 0.5, 500001)
    out = ct.initial_response(sys, t, X0=[-s.static_deflection, 10.0]).outputs
    force = s.system.damping * out[1] + s.system.stiffness * out[0] + 1e6
    i = int(np.argmax(force))
    assert t[i] == pytest.approx(s.peak_time, abs=2e-6)
    assert force[i] == pytest.approx(s.peak_force, rel=1e-9)
    assert force[0] / 1e3 == pytest.approx(6107.5, abs=0.05)  # f_T(0) = c v0


def test_ex_2_3_3_suspension_cresting_a_slope():
    zeta, wn, alpha = np.sqrt(2) / 2, 2 * np.pi, 0.02
    car = SecondOrderSystem.from_natural_frequency(wn, zeta)  # per unit mass

    def reaction(t, w):  # f_R / m = -(wn^2 x + 2 zeta wn x' - g), x(0) = 0, x'(0) = w alpha
        x = car.free_response(t, 0.0, w * alpha)
        v = car.free_response(t, 0.0, w * alpha, derivative=1)
        return -(wn**2 * x + 2 * zeta * wn * v - G)

    # (b) the vehicle leaves the road when f_R(0) = 0: w = 55.2 m/s = 198.7 km/h
    w_fly = optimize.brentq(lambda w: reaction(0.0, w), 1, 200, xtol=1e-12)
    assert w_fly == pytest.approx(55.2006, abs=5e-5)
    assert w_fly * 3.6 == pytest.approx(198.7, abs=0.05)
    # (c) stationary points of f_R (index from 0, erratum E7): 0.5303, 1.2374, 1.9445 s
    def slope(t):
        h = 1e-6
        return (reaction(t + h, 1.0) - reaction(t - h, 1.0)) / (2 * h)

    grid = np.linspace(0.05, 2.2, 2001)
    sg = slope(grid)
    roots = [optimize.brentq(slope, grid[i], grid[i + 1], xtol=1e-12)
             for i in np.flatnonzero(np.sign(sg[:-1]) != np.sign(sg[1:]))]
    np.testing.assert_allclose(roots, [0.5303, 1.2374, 1.9445], atol=5e-5)
    x1 = car.free_response(roots[0], 0.0, alpha)  # per unit w
    x2 = car.free_response(roots[1], 0.0, alpha)
    assert x1 == pytest.approx(3.0169e-4, abs=5e-9)
    assert x2 == pytest.approx(-1.3037e-5, abs=5e-10)
    # f_R(t1) = m (0.011910 w + g); the book prints 0.1191 (erratum E5)
    assert reaction(roots[0], 1.0) - G == pytest.approx(0.011910, abs=5e-7)


def test_ex_2_4_1_fluid_clutch():
    # theta' + theta / tau = phi' with phi = phi0 u(t): theta = phi0 e^{-t/tau}
    tau, phi0 = 0.8, 0.3
    clutch = FirstOrderSystem.from_time_constant(tau)
    t = np.linspace(0, 5, 501)
    expected = ct.step_response(ct.tf([phi0, 0], [1, 1 / tau]), t).outputs
    np.testing.assert_allclose(phi0 * clutch.impulse_response(t), expected, atol=1e-13)


def test_ex_2_4_2_test_pad():
    alpha, h = 0.01, 1.0
    v1 = 2 * alpha / (1 + alpha) * np.sqrt(2 * G * h)
    assert v1 == pytest.approx(0.08771, abs=5e-6)
    delta = np.log(0.022 / 0.005) / 5  # peaks 1 and 6 read from Fig. 2.26 (Eq. 2.29)
    assert delta == pytest.approx(0.29632, abs=5e-6)
    zeta = damping.damping_ratio_from_decrement(delta)
    assert zeta == pytest.approx(0.04711, abs=5e-6)
    wn = np.pi / np.sqrt(1 - zeta**2)  # damped period 2 s
    assert wn == pytest.approx(3.1451, abs=5e-5)
    # maximum excursion: first zero of x' = v1 j_D
    t1 = optimize.brentq(lambda t: sdof.doublet_response(wn, zeta, t), 0.1, 1.0, xtol=1e-14)
    assert t1 == pytest.approx(0.4850, abs=5e-5)
    # x' = 0 where tan(wd t1) = sqrt(1 - zeta^2)/zeta = 21.2033; the book prints 21.1843
    # and from it 87.2974 deg, which belongs to zeta = 0.04715 (erratum E10)
    assert np.tan(np.pi * t1) == pytest.approx(np.sqrt(1 - zeta**2) / zeta, rel=1e-10)
    zb = 0.04711  # the book's rounded zeta gives the catalog's 21.2033
    assert np.sqrt(1 - zb**2) / zb == pytest.approx(21.2033, abs=5e-5)
    assert np.degrees(np.pi * t1) == pytest.approx(87.2974, abs=3e-3)
    x_max = v1 * sdof.impulse_response(wn, zeta, t1)
    assert x_max == pytest.approx(0.02595, abs=5e-6)
