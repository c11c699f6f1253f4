"""mechlti.coulomb: the exact piecewise response against an event-driven solve_ivp."""

import numpy as np
import pytest
from scipy import integrate

from mechlti import coulomb


def event_driven(m, k, fr, x0, v0, t_end):
    """m x'' + k x = -fr sgn(x'), integrated segment by segment with stop events.

    Between stops the direction s is fixed; an event on v = 0 ends the segment; the mass
    then sticks if |k x| <= fr, else moves off in the direction of the spring force.
    """
    t, x, v = 0.0, x0, v0
    ts, xs = [0.0], [x0]
    while t < t_end:
        if v == 0.0:
            if abs(k * x) <= fr:
                break
            s = -np.sign(x)
        else:
            s = np.sign(v)

        def rhs(_, y, s=s):
            return [y[1], (-k * y[0] - fr * s) / m]

        def stop(_, y, s=s):
            return y[1]

        stop.terminal, stop.direction = True, -s
        sol = integrate.solve_ivp(rhs, (t, t_end), [x, v], events=stop, rtol=1e-12,
                                  atol=1e-15, dense_output=True, max_step=0.01)
        grid = np.linspace(t, sol.t[-1], 200)
        ts += list(grid[1:])
        xs += list(sol.sol(grid)[0][1:])
        if sol.status != 1:
            break
        t, x, v = sol.t_events[0][0], sol.y_events[0][0][0], 0.0
    return np.array(ts), np.array(xs), t, x


@pytest.mark.parametrize("x0, v0", [(0.105, 0.0), (0.125, 0.0), (-0.2, 0.3), (0.004, 0.5),
                                    (0.0, -1.0), (0.035, 0.0)])
def test_against_event_driven_integration(x0, v0):
    m, k, fr = 1.0, 100.0, 1.0
    ts, xs, t_stop, x_stop = event_driven(m, k, fr, x0, v0, 10.0)
    r = coulomb.coulomb_response(m, k, fr, ts, x0, v0)
    np.testing.assert_allclose(r.displacement, xs, rtol=0, atol=1e-9)
    assert r.final_position == pytest.approx(x_stop, abs=1e-9)
    assert r.stop_time == pytest.approx(t_stop, abs=1e-9)
    assert abs(r.final_position) <= fr / k


@pytest.mark.parametrize(
    "x0, rests, F",
    [(0.105, [-0.085, 0.065, -0.045, 0.025, -0.005], 5), (0.125, None, 6),
     (0.035, [-0.015, -0.005], 2), (0.005, [], 0), (0.1, [-0.08, 0.06, -0.04, 0.02, 0.0], 5)],
)
def test_stops_from_rest(x0, rests, F):
    # Section 2.9: m = 1 kg, k = 100 N/m, mu N = 1 N (Delta = 0.01 m, wn = 10 rad/s)
    r = coulomb.coulomb_response(1.0, 100.0, 1.0, [0.0, 100.0], x0)
    assert r.half_cycles == F
    if rests is not None:
        np.testing.assert_allclose(r.rest_positions, rests, atol=1e-15)
    i = np.arange(1, F + 1)
    np.testing.assert_allclose(r.rest_positions, (-1.0) ** i * (x0 - 2 * i * 0.01), atol=1e-15)
    np.testing.assert_allclose(r.rest_times, i * np.pi / 10, rtol=1e-15)
    if x0 == 0.125:
        assert r.final_position == pytest.approx(0.005, abs=1e-15)
    if x0 == 0.105:
        assert r.stop_time == pytest.approx(np.pi / 2, rel=1e-15)
    assert r.displacement[1] == r.final_position  # at rest long after


def test_formula_for_half_cycles_and_decay():
    x, _ = coulomb.coulomb_rest_positions(2.0, 50.0, 0.7, 1.0)
    delta = 0.7 / 50.0
    assert x.size == int(np.ceil((1.0 / delta - 1) / 2))
    assert np.all(np.abs(np.diff(np.abs(x))) <= 2 * delta + 1e-15)
    assert coulomb.coulomb_decay_per_cycle(50.0, 0.7) == pytest.approx(4 * delta)
    # the envelope is linear: amplitude after each full cycle falls by 4 Delta
    np.testing.assert_allclose(x[1::2][:-1] - x[3::2], 4 * delta, rtol=1e-12)


def test_within_half_cycle_closed_form():
    # Eqs. 2.219, 2.220 on the first half cycle from rest
    m, k, fr, x0 = 1.0, 100.0, 1.0, 0.105
    t = np.linspace(0, np.pi / 10, 50)
    r = coulomb.coulomb_response(m, k, fr, t, x0)
    np.testing.assert_allclose(r.displacement, 0.01 + (x0 - 0.01) * np.cos(10 * t), atol=1e-16)
    np.testing.assert_allclose(r.velocity, -10 * (x0 - 0.01) * np.sin(10 * t), atol=1e-15)


def test_stick_band_and_frictionless():
    r = coulomb.coulomb_response(1.0, 100.0, 1.0, [0.0, 1.0, 5.0], 0.008)
    assert r.half_cycles == 0 and r.stop_time == 0.0
    np.testing.assert_array_equal(r.displacement, 0.008)
    free = coulomb.coulomb_response(1.0, 100.0, 0.0, np.linspace(0, 3, 7), 0.1, 0.5)
    t = free.t
    np.testing.assert_allclose(free.displacement, 0.1 * np.cos(10 * t) + 0.05 * np.sin(10 * t),
                               atol=1e-15)
    assert free.stop_time == np.inf


def test_bad_input():
    with pytest.raises(ValueError, match=r"friction_force must be finite and >= 0; got -1.0"):
        coulomb.coulomb_response(1.0, 100.0, -1.0, [0.0], 0.1)
    with pytest.raises(ValueError, match=r"stiffness must be finite and > 0; got 0.0"):
        coulomb.coulomb_response(1.0, 0.0, 1.0, [0.0], 0.1)
    with pytest.raises(ValueError, match=r"mass must be finite and > 0; got nan"):
        coulomb.coulomb_rest_positions(np.nan, 1.0, 1.0, 0.1)
    with pytest.raises(ValueError, match=r"friction_force must be > 0 for the motion to stop"):
        coulomb.coulomb_rest_positions(1.0, 1.0, 0.0, 0.1)
    with pytest.raises(ValueError, match=r"x0 must be finite; got inf"):
        coulomb.coulomb_response(1.0, 1.0, 1.0, [0.0], np.inf)
