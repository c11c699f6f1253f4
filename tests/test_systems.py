"""mechlti.systems: parameters, python-control objects with named signals, responses."""

import control as ct
import numpy as np
import pytest

from mechlti import FirstOrderSystem, MultiDofSystem, SecondOrderSystem, sdof


def test_parameters_and_derived_quantities():
    s = SecondOrderSystem(mass=2.0, damping=4.0, stiffness=50.0)
    assert (s.mass, s.damping, s.stiffness) == (2.0, 4.0, 50.0)
    assert s.natural_frequency == 5.0
    assert s.damping_ratio == pytest.approx(0.2, rel=1e-15)
    assert s.damped_frequency == pytest.approx(5.0 * np.sqrt(1 - 0.04), rel=1e-15)
    assert s.logarithmic_decrement == pytest.approx(2 * np.pi * 0.2 / np.sqrt(0.96), rel=1e-15)
    assert s.static_deflection == pytest.approx(2.0 * 9.81 / 50.0)
    with pytest.raises(AttributeError):
        s.mass = 3.0


@pytest.mark.parametrize(
    "zeta, regime",
    [(0.0, "undamped"), (0.3, "underdamped"), (1.0, "critically damped"),
     (1.0 + 2e-16, "critically damped"), (1.0 - 1e-12, "underdamped"), (1.5, "overdamped")],
)
def test_regime(zeta, regime):
    assert SecondOrderSystem.from_natural_frequency(3.0, zeta).regime == regime


def test_critical_from_physical_parameters():
    # c = 2 sqrt(km) computed in floating point still counts as critical
    m, k = 3.0, 7.0
    s = SecondOrderSystem(m, 2 * np.sqrt(k * m), k)
    assert s.regime == "critically damped"
    assert s.damped_frequency == 0.0
    assert s.logarithmic_decrement == np.inf
    over = SecondOrderSystem(1.0, 5.0, 1.0)
    assert np.isnan(over.damped_frequency) and over.logarithmic_decrement == np.inf


def test_from_natural_frequency():
    s = SecondOrderSystem.from_natural_frequency(6.0, 0.25, mass=3.0)
    assert s.stiffness == pytest.approx(108.0) and s.damping == pytest.approx(9.0)
    assert s.natural_frequency == pytest.approx(6.0, rel=1e-15)
    assert s.damping_ratio == pytest.approx(0.25, rel=1e-15)


def test_ss_structure_and_names():
    s = SecondOrderSystem(2.0, 3.0, 8.0)
    sys = s.ss(["displacement", "velocity", "acceleration"])
    np.testing.assert_array_equal(sys.A, [[0, 1], [-4.0, -1.5]])
    np.testing.assert_array_equal(sys.B, [[0], [0.5]])
    np.testing.assert_array_equal(sys.C, [[1, 0], [0, 1], [-4.0, -1.5]])
    np.testing.assert_array_equal(sys.D, [[0], [0], [0.5]])
    assert sys.input_labels == ["F"]
    assert sys.output_labels == ["x", "x_dot", "x_ddot"]
    assert sys.state_labels == ["x", "x_dot"]
    n = s.ss(normalized=True, name="pad")
    assert n.input_labels == ["f"] and n.name == "pad"
    np.testing.assert_array_equal(n.B, [[0], [1]])
    # DC gain of displacement over force is 1/k
    assert ct.dcgain(s.ss()) == pytest.approx(1 / 8.0, rel=1e-14)
    assert ct.dcgain(s.ss(normalized=True)) == pytest.approx(2.0 / 8.0, rel=1e-14)


def test_tf_and_ss_frequency_response():
    s = SecondOrderSystem(2.0, 3.0, 8.0)
    w = np.logspace(-2, 2, 50)
    jw = 1j * w
    for p, output in enumerate(["displacement", "velocity", "acceleration"]):
        for normalized in (False, True):
            exact = jw**p / ((jw**2 + 1.5 * jw + 4.0) * (1.0 if normalized else 2.0))
            g = s.tf(output, normalized=normalized)
            h = s.ss(output, normalized=normalized)
            np.testing.assert_allclose(g(jw), exact, rtol=1e-13)
            # the state-space acceleration output is C (sI - A)^-1 B + D, which cancels
            # at low frequency by a factor k / (m w^2) = 4e4 at w = 0.01: rtol 1e-10
            np.testing.assert_allclose(h(jw), exact, rtol=1e-10 if p == 2 else 1e-13)
            assert g.input_labels == h.input_labels and g.output_labels == h.output_labels
    mimo = s.tf(["displacement", "acceleration"])
    assert (mimo.noutputs, mimo.ninputs) == (2, 1)
    np.testing.assert_allclose(mimo(1j * w)[1, 0], (1j * w) ** 2 / (2 * (1j * w) ** 2 + 3j * w + 8))


@pytest.mark.parametrize("output", ["displacement", "velocity", "acceleration"])
@pytest.mark.parametrize("kind", ["ss", "tf"])
def test_from_lti_round_trip(output, kind):
    s = SecondOrderSystem(2.5, 0.7, 40.0)
    back = SecondOrderSystem.from_lti(getattr(s, kind)(output))
    assert back.mass == pytest.approx(2.5, rel=1e-12)
    assert back.damping == pytest.approx(0.7, rel=1e-12)
    assert back.stiffness == pytest.approx(40.0, rel=1e-12)


def test_from_lti_rejects_non_mechanical_systems():
    with pytest.raises(ValueError, match=r"system must be of second order; got a denominator "
                                         r"of degree 3"):
        SecondOrderSystem.from_lti(ct.tf([1], [1, 2, 3, 4]))
    with pytest.raises(ValueError, match=r"system must have a numerator b\*s\*\*p"):
        SecondOrderSystem.from_lti(ct.tf([1, 1], [1, 2, 3]))
    with pytest.raises(ValueError, match=r"system must be a mass-spring-damper with mass > 0, "
                                         r"damping >= 0 and stiffness > 0; got mass 1.0, "
                                         r"damping -2.0"):
        SecondOrderSystem.from_lti(ct.tf([1], [1, -2, 3]))
    with pytest.raises(ValueError, match=r"system must be continuous-time; got dt = 0.1"):
        SecondOrderSystem.from_lti(ct.tf([1], [1, 2, 3], 0.1))
    with pytest.raises(ValueError, match=r"system must be single-input single-output; got 1 "
                                         r"inputs and 2 outputs"):
        SecondOrderSystem.from_lti(SecondOrderSystem(1, 1, 1).ss(["displacement", "velocity"]))
    with pytest.raises(TypeError, match=r"system must be a control.StateSpace or "
                                        r"control.TransferFunction; got list"):
        SecondOrderSystem.from_lti([1, 2, 3])


def test_responses_scale_with_force_input():
    s = SecondOrderSystem(2.0, 3.0, 8.0)
    t = np.linspace(0, 8, 801)
    sys = s.ss(["displacement", "velocity"])
    np.testing.assert_allclose(s.impulse_response(t), ct.impulse_response(sys, t).outputs[0, 0],
                               atol=1e-13)
    np.testing.assert_allclose(s.step_response(t), ct.step_response(sys, t).outputs[0, 0],
                               atol=1e-13)
    np.testing.assert_allclose(s.ramp_response(t), ct.forced_response(sys, t, U=t).outputs[0],
                               atol=1e-13)
    np.testing.assert_allclose(s.doublet_response(t),
                               ct.impulse_response(sys, t).outputs[1, 0], atol=1e-13)
    force = 5 * np.cos(1.3 * t)
    res = ct.forced_response(sys, t, U=force, X0=[0.1, -0.4]).outputs
    np.testing.assert_allclose(s.total_response(t, force, 0.1, -0.4), res[0], atol=1e-13)
    np.testing.assert_allclose(s.total_response(t, force, 0.1, -0.4, derivative=1), res[1],
                               atol=1e-13)
    # a callable force is integrated exactly; the sampled one is interpolated linearly,
    # with an O(h^2) error: 20001 samples over 2 s put it near 1e-9
    x = s.total_response(2.0, lambda tt: 5 * np.cos(1.3 * tt), 0.1, -0.4)
    fine = np.linspace(0, 2, 20001)
    assert x == pytest.approx(s.total_response(fine, 5 * np.cos(1.3 * fine), 0.1, -0.4)[-1],
                              abs=1e-8)
    assert s.step_response(1e3) == pytest.approx(1 / 8.0, rel=1e-12)
    np.testing.assert_allclose(s.transition_matrix(0.4), sdof.transition_matrix(2.0, 0.375, 0.4))
    np.testing.assert_allclose(s.free_response(t, 1, 0), ct.initial_response(sys, t, X0=[1, 0])
                               .outputs[0], atol=1e-13)
    m = s.step_metrics()
    assert m.final_value == pytest.approx(1 / 8.0)
    assert m.overshoot == sdof.step_metrics(2.0, 0.375).overshoot


@pytest.mark.parametrize(
    "args, match",
    [
        ((0.0, 1.0, 1.0), r"mass must be finite and > 0; got 0.0"),
        ((-2.0, 1.0, 1.0), r"mass must be finite and > 0; got -2.0"),
        ((1.0, -1.0, 1.0), r"damping must be finite and >= 0; got -1.0"),
        ((1.0, 1.0, 0.0), r"stiffness must be finite and > 0; got 0.0"),
        ((1.0, np.nan, 1.0), r"damping must be finite and >= 0; got nan"),
        ((np.inf, 1.0, 1.0), r"mass must be finite and > 0; got inf"),
        (([1.0, 2.0], 1.0, 1.0), r"mass must be a scalar; got array of shape \(2,\)"),
    ],
)
def test_second_order_bad_parameters(args, match):
    with pytest.raises(ValueError, match=match):
        SecondOrderSystem(*args)


def test_bad_output_names():
    s = SecondOrderSystem(1, 1, 1)
    with pytest.raises(ValueError, match=r"output must be one of \('displacement', 'velocity', "
                                         r"'acceleration'\) or a sequence of them; got 'x'"):
        s.ss("x")
    with pytest.raises(ValueError, match=r"output must not repeat a signal"):
        s.tf(["velocity", "velocity"])
    with pytest.raises(ValueError, match=r"output must name at least one"):
        s.ss([])
    with pytest.raises(TypeError, match=r"mass must be a real number or array of real numbers; "
                                        r"got '1 kg'"):
        SecondOrderSystem("1 kg", 1, 1)


def test_first_order_system():
    boat = FirstOrderSystem.from_mass_damper(mass=2.0e5, damping=1.0e4)
    assert boat.rate == pytest.approx(0.05) and boat.time_constant == pytest.approx(20.0)
    assert boat.input_gain == pytest.approx(5e-6) and boat.stable
    clutch = FirstOrderSystem.from_spring_damper(damping=2.0, stiffness=8.0)
    assert clutch.time_constant == pytest.approx(0.25)
    s = FirstOrderSystem.from_time_constant(0.5, input_gain=3.0)
    assert s.rate == 2.0
    sys = s.ss(name="lag")
    assert sys.name == "lag" and sys.state_labels == ["x"] and sys.input_labels == ["u"]
    np.testing.assert_array_equal(sys.A, [[-2.0]])
    t = np.linspace(0, 4, 401)
    np.testing.assert_allclose(s.step_response(t), ct.step_response(sys, t).outputs, atol=1e-13)
    np.testing.assert_allclose(s.impulse_response(t), ct.impulse_response(s.tf(), t).outputs,
                               atol=1e-13)
    np.testing.assert_allclose(s.ramp_response(t), ct.forced_response(sys, t, U=t).outputs,
                               atol=1e-13)
    u = np.sin(t)
    np.testing.assert_allclose(s.total_response(t, u, 1.5),
                               ct.forced_response(sys, t, U=u, X0=1.5).outputs, atol=1e-13)
    np.testing.assert_allclose(s.free_response(t, 2.0), 2.0 * np.exp(-2 * t), rtol=1e-14)
    assert FirstOrderSystem.from_lti(s.tf()) == s
    assert FirstOrderSystem(0.0).time_constant == np.inf
    assert not FirstOrderSystem(-1.0).stable
    assert repr(s) == "FirstOrderSystem(rate=2.0, input_gain=3.0)"


def test_first_order_bad_input():
    with pytest.raises(ValueError, match=r"time_constant must be finite and > 0; got -1.0"):
        FirstOrderSystem.from_time_constant(-1.0)
    with pytest.raises(ValueError, match=r"input_gain must be non-zero; got 0.0"):
        FirstOrderSystem(1.0, input_gain=0.0)
    with pytest.raises(ValueError, match=r"rate must be finite; got nan"):
        FirstOrderSystem(np.nan)
    with pytest.raises(ValueError, match=r"system must be b/\(s \+ a\), strictly proper"):
        FirstOrderSystem.from_lti(ct.tf([1, 0], [1, 1]))


def test_equality_and_repr():
    a = SecondOrderSystem(1.0, 0.5, 4.0)
    assert a == SecondOrderSystem(1.0, 0.5, 4.0) and hash(a) == hash(SecondOrderSystem(1, 0.5, 4))
    assert a != SecondOrderSystem(1.0, 0.6, 4.0)
    assert repr(a) == "SecondOrderSystem(mass=1.0, damping=0.5, stiffness=4.0)"


# ---------------------------------------------------------------------------------------
# MultiDofSystem: validation, the one naming rule, gyroscopic terms
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "args, match",
    [
        (([[1, 0], [0, 1]], [[0, 0], [0, 0]], [[1, 0.2], [0, 1]]),
         r"stiffness must be symmetric; got max \|stiffness - stiffness.T\| = 0.2 "
         r"\(relative 0.2\)"),
        (([[1, 0], [0, -1]], np.zeros((2, 2)), np.eye(2)),
         r"mass must be positive definite; its smallest eigenvalue is -1"),
        ((np.eye(2), np.zeros((3, 3)), np.eye(2)), r"damping must be 2 x 2, the size of mass; "
                                                    r"got shape \(3, 3\)"),
        ((np.ones((2, 3)), np.zeros((2, 2)), np.eye(2)),
         r"mass must be a non-empty square matrix; got shape \(2, 3\)"),
        ((np.zeros((0, 0)), np.zeros((0, 0)), np.zeros((0, 0))),
         r"mass must be a non-empty square matrix; got shape \(0, 0\)"),
        ((np.eye(2), [[0, np.nan], [np.nan, 0]], np.eye(2)),
         r"damping must be finite; got nan at index \(0, 1\)"),
        (([[1, 0], [0]], np.zeros((2, 2)), np.eye(2)),
         r"mass must be a square matrix of real numbers; got a ragged or non-numeric sequence"),
    ],
)
def test_multidof_validation(args, match):
    with pytest.raises(ValueError, match=match):
        MultiDofSystem(*args)


def test_multidof_input_matrix_and_selection_validation():
    two = MultiDofSystem(np.eye(2), np.zeros((2, 2)), np.eye(2))
    with pytest.raises(ValueError, match=r"input_matrix must have 2 rows \(one per degree of "
                                         r"freedom\); got shape \(3, 1\)"):
        MultiDofSystem(np.eye(2), np.zeros((2, 2)), np.eye(2), np.ones((3, 1)))
    for dofs, exc, match in [
        ([5], ValueError, r"dofs must be indices in \[0, 2\) or coordinate names; got \[5\]"),
        ([0.7], ValueError, r"dofs must be indices in \[0, 2\) or coordinate names; got \[0.7\]"),
        ([0, 0], ValueError, r"dofs must not repeat a degree of freedom; got \[0, 0\]"),
        ([], ValueError, r"dofs must select at least one degree of freedom; got \[\]"),
        (1, TypeError, r"dofs must be a sequence of indices in \[0, 2\) or of coordinate names; "
                       r"got 1"),
        (["x3"], ValueError, r"dofs must name coordinates of \['x1', 'x2'\]; got 'x3'"),
    ]:
        with pytest.raises(exc, match=match):
            two.ss(dofs=dofs)
    with pytest.raises(ValueError, match=r"inputs must name inputs of the system \['F1', 'F2'\]; "
                                         r"got 'F3'"):
        two.ss(inputs=["F3"])
    with pytest.raises(ValueError, match=r"coordinates must be 2 non-empty strings; got \['a'\]"):
        MultiDofSystem(np.eye(2), np.zeros((2, 2)), np.eye(2), coordinates=["a"])
    with pytest.raises(ValueError, match=r"inputs must not repeat a name; got \['u', 'u'\]"):
        MultiDofSystem(np.eye(2), np.zeros((2, 2)), np.eye(2), inputs=["u", "u"])
    with pytest.raises(ValueError, match=r"gyroscopic must be skew-symmetric"):
        MultiDofSystem(np.eye(2), np.zeros((2, 2)), np.eye(2), gyroscopic=np.eye(2))


def test_one_naming_rule_across_the_three_builders():
    import sympy as sp
    from sympy.physics.mechanics import dynamicsymbols

    from mechlti.lagrange import LagrangeModel

    s = SecondOrderSystem(1.0, 0.2, 4.0).ss(["displacement", "velocity", "acceleration"])
    two = MultiDofSystem(np.eye(2), np.zeros((2, 2)), 2 * np.eye(2), coordinates=["y", "z"])
    m = two.ss(["displacement", "velocity", "acceleration"], dofs=["z"])
    th = dynamicsymbols("theta")
    t = sp.Symbol("t")
    pend = LagrangeModel([th], th.diff(t) ** 2 / 2, -9.81 * sp.cos(th), th.diff(t) ** 2 / 20)
    lin = pend.linearize({"theta": 0.0}).ss(["displacement", "velocity", "acceleration"])
    for sys, q in [(s, "x"), (m, "z"), (lin, "theta")]:
        assert sys.output_labels == [q, f"{q}_dot", f"{q}_ddot"]
        assert sys.state_labels[-1].endswith("_dot")
    assert m.state_labels == ["y", "z", "y_dot", "z_dot"]


def test_indefinite_stiffness_is_accepted():
    # a linearization about an unstable equilibrium (the inverted pendulum)
    sys = MultiDofSystem(np.eye(1), np.zeros((1, 1)), [[-4.0]]).ss()
    np.testing.assert_allclose(np.sort(np.linalg.eigvals(sys.A).real), [-2.0, 2.0], rtol=1e-14)


def test_gyroscopic_rotor_matches_the_dense_construction():
    # a spinning shaft on isotropic supports: M q'' + G q' + K q = 0, G = [[0, -2W], [2W, 0]]
    W = 3.0
    G = np.array([[0.0, -2 * W], [2 * W, 0.0]])
    K = np.diag([16.0, 16.0])
    sys = MultiDofSystem(np.eye(2), np.zeros((2, 2)), K, gyroscopic=G)
    A, _ = sys.state_matrices()
    dense = np.block([[np.zeros((2, 2)), np.eye(2)], [-K, -G]])
    np.testing.assert_allclose(A, dense, rtol=0, atol=1e-15)
    # whirl frequencies sqrt(k + W^2) -+ W (forward and backward), exact
    w = np.sort(np.abs(np.linalg.eigvals(A).imag))[::2]
    np.testing.assert_allclose(w, [np.sqrt(16 + W**2) - W, np.sqrt(16 + W**2) + W], rtol=1e-13)

