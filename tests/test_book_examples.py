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


def _coasting_distance(vessel, v0, t):
    """Distance a vessel coasts on linear drag from speed v0: v0 tau (1 - e^{-t/tau})."""
    return v0 * vessel.step_response(t) / vessel.input_gain  # v0 * h_S(t), a = 1/tau


def test_ex_2_2_1_tugboat_and_barge_no_collision():
    # The tug tows, so it is ahead and the barge follows at the cable's length d0. After
    # the cable breaks each coasts on its own drag (tau = m/c). The barge gains on the tug
    # by x_B - x_T, which grows monotonically to v0 (tau_B - tau_T): with tau_B <= tau_T
    # the gap never closes, whatever d0.
    barge = FirstOrderSystem.from_mass_damper(mass=5e5, damping=5e4)  # tau 10 s
    tug = FirstOrderSystem.from_mass_damper(mass=2e5, damping=1e4)  # tau 20 s
    t = np.linspace(0, 200, 2001)
    v0 = 3.0
    gain = _coasting_distance(barge, v0, t) - _coasting_distance(tug, v0, t)
    assert barge.free_response(5.0, v0) == pytest.approx(v0 * np.exp(-0.5))
    assert barge.time_constant < tug.time_constant
    assert np.all(gain <= 0)  # the barge falls back: no collision


def test_ex_2_2_1_converse_the_barge_catches_up():
    # tau_B > tau_T: the barge gains up to v0 (tau_B - tau_T) = 30 m on the tug; it hits
    # the tug iff the cable is shorter than that
    barge = FirstOrderSystem.from_mass_damper(mass=4e5, damping=2e4)  # tau 20 s
    tug = FirstOrderSystem.from_mass_damper(mass=1e5, damping=1e4)  # tau 10 s
    v0 = 3.0
    t = np.linspace(0, 400, 40001)
    gain = _coasting_distance(barge, v0, t) - _coasting_distance(tug, v0, t)
    assert np.all(np.diff(gain) >= 0)
    assert gain[-1] == pytest.approx(v0 * (barge.time_constant - tug.time_constant), rel=1e-6)
    for cable, collides in ((20.0, True), (40.0, False)):
        assert bool(np.any(gain >= cable)) is collides
    # the collision time for a 20 m cable, from the closed form, agrees with the sampled one
    hit = optimize.brentq(lambda s: float(_coasting_distance(barge, v0, s)
                                          - _coasting_distance(tug, v0, s)) - 20.0, 1.0, 400.0)
    assert t[np.argmax(gain >= 20.0)] == pytest.approx(hit, abs=0.01)


def test_ex_2_3_1_elevator():
    # The solution uses 5000 + 12 x 750 = 14000 N (docs/errata.md, Ex. 2.3.1) and k = 1000 kN/m.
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
    # with the statement's own data, 4905 + 12 x 735.75 = 13734 N (docs/errata.md, Ex. 2.3.1)
    cab2 = SecondOrderSystem(13734 / G, 0.0, k)
    assert cab2.natural_frequency == pytest.approx(26.726, abs=5e-4)
    assert 4 * G / cab2.natural_frequency == pytest.approx(1.4682, abs=5e-5)
    # Ex. 2.3.1 (docs/errata.md): 200 kN/m raises w by sqrt(5), not 25; 25x needs k / 625 = 1.6 kN/m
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
    assert s.peak_time == pytest.approx(0.05900, abs=5e-6)  # the closed form's value to the printed digits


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
    # (c) stationary points of f_R (index from 0; docs/errata.md, Ex. 2.3.3): 0.5303, 1.2374, 1.9445 s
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
    # f_R(t1) = m (0.011910 w + g); the book prints 0.1191 (docs/errata.md, Ex. 2.3.3)
    assert reaction(roots[0], 1.0) - G == pytest.approx(0.011910, abs=5e-7)
    # f_R'' at a stationary point is m wn^4 x / (1 - 4 zeta^2) = -1558.55 m x (the book
    # prints -19.739 x; docs/errata.md): the sign rule sgn f_R'' = -sgn x holds either way
    coefficient = wn**4 / (1 - 4 * zeta**2)
    assert coefficient == pytest.approx(-1558.55, abs=5e-3)
    for ti in roots:  # f_R''/m = -(wn^2 a + 2 zeta wn j): acceleration a, jerk j from the ODE
        x = car.free_response(ti, 0.0, alpha)
        v = car.free_response(ti, 0.0, alpha, derivative=1)
        acc = -2 * zeta * wn * v - wn**2 * x
        jerk = -2 * zeta * wn * acc - wn**2 * v
        assert -(wn**2 * acc + 2 * zeta * wn * jerk) == pytest.approx(coefficient * x, rel=1e-9)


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
    # the book writes "zeta ~ delta / 2 pi = 0.04711": delta / 2 pi is 0.04716, and 0.04711
    # is Eq. 2.27's exact zeta (docs/errata.md)
    assert delta / (2 * np.pi) == pytest.approx(0.04716, abs=5e-6)
    assert damping.damping_ratio_from_decrement(delta, approximate=True) == pytest.approx(
        0.04716, abs=5e-6)
    wn = np.pi / np.sqrt(1 - zeta**2)  # damped period 2 s
    assert wn == pytest.approx(3.1451, abs=5e-5)
    # maximum excursion: first zero of x' = v1 j_D
    t1 = optimize.brentq(lambda t: sdof.doublet_response(wn, zeta, t), 0.1, 1.0, xtol=1e-14)
    assert t1 == pytest.approx(0.4850, abs=5e-5)
    # x' = 0 where tan(wd t1) = sqrt(1 - zeta^2)/zeta = 21.2033; the book prints 21.1843
    # and from it 87.2974 deg, which belongs to zeta = 0.04715 (docs/errata.md, Ex. 2.4.2)
    assert np.tan(np.pi * t1) == pytest.approx(np.sqrt(1 - zeta**2) / zeta, rel=1e-10)
    zb = 0.04711  # the book's rounded zeta gives 21.2033
    assert np.sqrt(1 - zb**2) / zb == pytest.approx(21.2033, abs=5e-5)
    assert np.degrees(np.pi * t1) == pytest.approx(87.2974, abs=3e-3)
    x_max = v1 * sdof.impulse_response(wn, zeta, t1)
    assert x_max == pytest.approx(0.02595, abs=5e-6)
