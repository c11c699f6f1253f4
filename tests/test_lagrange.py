"""mechlti.lagrange: equations of motion from energies, equilibria and linear models."""

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import LagrangesMethod, dynamicsymbols

from mechlti.lagrange import LagrangeModel, stability_class

t = dynamicsymbols._t


def pendulum():
    th = dynamicsymbols("theta")
    m, ell, g, c = sp.symbols("m l g c", positive=True)
    model = LagrangeModel([th], m * ell**2 * th.diff(t) ** 2 / 2, -m * g * ell * sp.cos(th),
                          c * th.diff(t) ** 2 / 2)
    return model, th, (m, ell, g, c)


def test_pendulum_equation_and_linear_models():
    model, th, (m, ell, g, c) = pendulum()
    eom = model.equations_of_motion()[0]
    expected = m * ell**2 * th.diff(t, 2) + c * th.diff(t) + m * g * ell * sp.sin(th)
    assert sp.simplify(eom - expected) == 0
    par = {m: 2.0, ell: 0.5, g: 9.81, c: 0.3}
    down = model.linearize({th: 0.0}, par)
    assert down.mass[0, 0] == pytest.approx(0.5) and down.damping[0, 0] == pytest.approx(0.3)
    assert down.stiffness[0, 0] == pytest.approx(2 * 9.81 * 0.5)
    assert down.stability == "asymptotically stable"
    s = down.to_second_order_system()
    assert s.natural_frequency == pytest.approx(np.sqrt(9.81 / 0.5), rel=1e-14)
    up = model.linearize({th: np.pi}, par)
    assert up.stability == "unstable"
    eq = model.equilibria(par, search=(-1.0, 4.0))
    assert [round(e["theta"], 12) for e in eq] == [0.0, round(np.pi, 12)]
    assert [e.stability for e in eq] == ["asymptotically stable", "unstable"]


def test_overhead_crane_example_1_9_1_and_1_10_1():
    # slender rod (mass m, length ell) pinned to a cart with prescribed position u(t): the
    # cart acceleration a tilts the equilibrium to tan(theta_E) = a/g; rod down is
    # marginally stable (no damping) with wn = sqrt(3 sqrt(a^2 + g^2) / (2 ell)) (Ex. 1.9.1)
    th, u = dynamicsymbols("theta u")
    m, ell, g = sp.symbols("m l g", positive=True)
    T = m * u.diff(t) ** 2 / 2 - m * ell / 2 * u.diff(t) * th.diff(t) * sp.cos(th) \
        + m * ell**2 * th.diff(t) ** 2 / 6
    V = -m * g * ell / 2 * sp.cos(th)
    crane = LagrangeModel([th], T, V)
    for a, theta_deg, wn in [(0.0, 0.0, 3.836014), (3.0, 17.0042, 3.922716),
                             (9.81, 45.0, 4.561815)]:
        par = {m: 1.0, ell: 1.0, g: 9.81}
        eq = crane.equilibria(par, inputs={u.diff(t, 2): a}, search=(-1.5, 4.5))
        down = [e for e in eq if abs(e["theta"]) < np.pi / 2]
        assert len(eq) == 2 and len(down) == 1
        assert np.degrees(down[0]["theta"]) == pytest.approx(theta_deg, abs=5e-5)
        assert down[0].stability == "marginally stable"
        up = [e for e in eq if abs(e["theta"]) >= np.pi / 2]
        assert up[0].stability == "unstable"
        lin = crane.linearize({th: down[0]["theta"]}, par, inputs={u.diff(t, 2): a})
        assert np.sqrt(lin.stiffness[0, 0] / lin.mass[0, 0]) == pytest.approx(wn, abs=5e-7)


def test_double_pendulum_against_sympy_mechanics():
    # cross-check: the linear model of a double pendulum with joint dampers against
    # sympy.physics.mechanics.LagrangesMethod + linearize
    q1, q2 = dynamicsymbols("q1 q2")
    m1, m2, l1, l2, g, c1, c2, k = sp.symbols("m1 m2 l1 l2 g c1 c2 k", positive=True)
    x1, y1 = l1 * sp.sin(q1), -l1 * sp.cos(q1)
    x2, y2 = x1 + l2 * sp.sin(q2), y1 - l2 * sp.cos(q2)
    T = m1 * (x1.diff(t) ** 2 + y1.diff(t) ** 2) / 2 + m2 * (x2.diff(t) ** 2 + y2.diff(t) ** 2) / 2
    V = m1 * g * y1 + m2 * g * y2 + k * (q2 - q1) ** 2 / 2
    D = c1 * q1.diff(t) ** 2 / 2 + c2 * (q2.diff(t) - q1.diff(t)) ** 2 / 2
    model = LagrangeModel([q1, q2], T, V, D)
    par = {m1: 1.5, m2: 0.7, l1: 1.1, l2: 0.6, g: 9.81, c1: 0.2, c2: 0.05, k: 3.0}
    lin = model.linearize({q1: 0.0, q2: 0.0}, par)
    # reference: sympy's own Lagrange machinery, dissipation as generalized forces
    L = T - V
    forces = [-sp.diff(D, q1.diff(t)), -sp.diff(D, q2.diff(t))]
    lm = LagrangesMethod(L, [q1, q2])
    lm.form_lagranges_equations()
    Mref = np.array(lm.mass_matrix.subs(par).subs({q1: 0, q2: 0}), dtype=float)
    eqs = lm.mass_matrix * sp.Matrix([q1.diff(t, 2), q2.diff(t, 2)]) - lm.forcing \
        - sp.Matrix(forces)
    state = [q1, q2, q1.diff(t), q2.diff(t)]
    J = eqs.subs(par).jacobian(state)
    at = {q1.diff(t): 0, q2.diff(t): 0}
    Jn = np.array(J.subs(at).subs({q1: 0, q2: 0}), dtype=float)
    np.testing.assert_allclose(lin.mass, Mref, rtol=1e-13)
    np.testing.assert_allclose(lin.stiffness, Jn[:, :2], rtol=1e-13)
    np.testing.assert_allclose(lin.damping, Jn[:, 2:], rtol=1e-13)
    assert lin.stability == "asymptotically stable"
    sysm = lin.to_multidof_system()
    assert sysm.n_dof == 2 and np.all(sysm.natural_frequencies > 0)
    with pytest.raises(ValueError, match=r"natural_frequency and damping_ratio are for one "
                                         r"dof; this model has 2"):
        _ = lin.natural_frequency


def test_stability_rule_erratum():
    # the book's Eq. 1.54 calls (c > 0, k = 0) asymptotically stable
    cases = [((1, 1), "asymptotically stable"), ((1, 0), "marginally stable"),
             ((0, 1), "marginally stable"), ((0, 0), "unstable"), ((-1, 1), "unstable"),
             ((1, -1), "unstable")]
    for (c, k), expected in cases:
        assert stability_class(c, k) == expected


def test_bad_input():
    model, th, (m, ell, g, c) = pendulum()
    with pytest.raises(ValueError, match=r"parameters left unsubstituted: \['c', 'g', 'l', 'm'\]"):
        model.linearize({th: 0.0})
    with pytest.raises(ValueError, match=r"coordinates must be functions of time"):
        LagrangeModel([sp.Symbol("x")], sp.Symbol("x") ** 2)
    x = dynamicsymbols("x")
    with pytest.raises(ValueError, match=r"kinetic \(or, for a first-order model, "
                                         r"dissipation\) must depend on the coordinates' rates"):
        LagrangeModel([x], sp.Integer(3), x**2)
    with pytest.raises(ValueError, match=r"mass matrix at the equilibrium is not positive "
                                         r"definite"):
        LagrangeModel([x], -x.diff(t) ** 2, x**2).linearize({x: 0.0})
    with pytest.raises(ValueError, match=r"equilibrium must give every coordinate"):
        model.linearize({}, {m: 1, ell: 1, g: 1, c: 1})


def test_energy_route_equals_equation_route():
    # the fast path (Hessians of T, V, Delta and the gyroscopic term of a non-natural T)
    # against differentiation of the full equations of motion
    q1, q2 = dynamicsymbols("q1 q2")
    m, k, c, w, g = sp.symbols("m k c w g", positive=True)
    # a bead system in a rotating frame: T has a part linear in the rates (Coriolis)
    T = m / 2 * ((q1.diff(t) - w * q2) ** 2 + (q2.diff(t) + w * q1) ** 2) \
        + m / 3 * sp.cos(q1) * q1.diff(t) * q2.diff(t)
    V = k / 2 * (q1**2 + 2 * q2**2) + m * g * (1 - sp.cos(q2)) + k * q1**3
    D = c / 2 * (q1.diff(t) ** 2 + q1.diff(t) * q2.diff(t) + q2.diff(t) ** 2)
    model = LagrangeModel([q1, q2], T, V, D, forces=[0.3 * q2 - 0.1 * q1.diff(t), 0])
    par = {m: 1.2, k: 5.0, c: 0.4, w: 0.7, g: 9.81}
    for eq in ({q1: 0.0, q2: 0.0}, {q1: 0.2, q2: -0.1}):
        fast = model.linearize(eq, par, method="energies", check=False)
        full = model.linearize(eq, par, method="equations", check=False)
        np.testing.assert_allclose(fast.mass, full.mass, rtol=1e-13, atol=1e-14)
        np.testing.assert_allclose(fast.damping, full.damping, rtol=1e-13, atol=1e-14)
        np.testing.assert_allclose(fast.stiffness, full.stiffness, rtol=1e-13, atol=1e-14)
    assert abs(fast.damping[0, 1] - fast.damping[1, 0]) > 1.0  # the gyroscopic part is there
    th, u = dynamicsymbols("theta u")
    crane = LagrangeModel([th], u.diff(t) * th.diff(t) * sp.cos(th) + th.diff(t) ** 2,
                          -sp.cos(th))
    with pytest.raises(ValueError, match=r"the energies route needs T, V and Delta without inputs"):
        crane.linearize({th: 0.0}, method="energies")


def test_symbolic_equilibria_and_their_limits():
    model, th, (m, ell, g, c) = pendulum()
    sols = model.equilibria()  # parameters left free: sympy.solve
    assert sorted(s["theta"] for s in sols) == [0, sp.pi]
    assert all(s.stability is None for s in sols)
    assert sp.simplify(sols[0].stiffness[0, 0] - g * ell * m * sp.cos(sols[0]["theta"])) == 0
    # with numbers and method="symbolic", the roots are exact and classified
    num = model.equilibria({m: 1, ell: 1, g: 9.81, c: 0.1}, method="symbolic")
    assert [s.stability for s in sorted(num, key=lambda s: s["theta"])] == [
        "asymptotically stable", "unstable"]
    # a transcendental equation sympy cannot solve: the message points to the numeric search
    k = sp.Symbol("k", positive=True)
    spring = LagrangeModel([th], model.T, -model.V + k * th**2 / 2, model.D)  # inverted
    with pytest.raises(ValueError, match=r"sympy cannot solve the equilibrium equations .*; "
                                         r"give numeric parameters for the numeric search"):
        spring.equilibria()
    eq = spring.equilibria({m: 1, ell: 1, g: 9.81, c: 0.1, k: 5.0}, search=(-3, 3))
    # k theta - m g l sin(theta) = 0 with k < m g l: theta = 0 (unstable) and two leaning
    # equilibria (stable)
    assert len(eq) == 3 and eq[1]["theta"] == 0.0
    assert [e.stability for e in eq] == ["asymptotically stable", "unstable",
                                         "asymptotically stable"]
    for e in (eq[0], eq[2]):
        x = e["theta"]
        assert abs(5 * x - 9.81 * np.sin(x)) < 1e-13 and abs(x) > 1


def test_numeric_search_finds_close_and_double_roots():
    # f = (x - 1)^2 (x - 1 - 1e-3)(x + 2): a double root and a third root 1e-3 away, in one
    # cell of a 101-point grid; the roots of the first three derivatives separate them
    x = dynamicsymbols("x")
    k = sp.Rational(1, 10**3)
    W = sp.integrate(((sp.Symbol("s") - 1) ** 2 * (sp.Symbol("s") - 1 - k)
                      * (sp.Symbol("s") + 2)), sp.Symbol("s")).subs(sp.Symbol("s"), x)
    model = LagrangeModel([x], x.diff(t) ** 2 / 2, W)
    eq = model.equilibria(search=(-3.0, 3.0), samples=101)
    vals = [e["x"] for e in eq]
    assert len(vals) == 3, vals
    # f'(1.001) = 3e-6 and f is evaluated to ~1e-15: the root is good to ~3e-10
    np.testing.assert_allclose(vals, [-2.0, 1.0, 1.001], rtol=0, atol=1e-9)
    # with f' alone (depth 1) the pair in one cell is missed: the refinement matters
    from mechlti.lagrange import _roots_one_dof

    one, _ = _roots_one_dof(model._static_plain(None, None)[0], model._plain.coordinates[0],
                            (-3.0, 3.0), 101, depth=1)
    assert len(one) < 3
    assert "Rolle" in eq[0].method


def test_two_dof_equilibria_by_multistart_newton():
    # a double pendulum hanging and standing: four equilibria (0/pi each) in the box
    q1, q2 = dynamicsymbols("q1 q2")
    x1, y1 = sp.sin(q1), -sp.cos(q1)
    x2, y2 = x1 + sp.sin(q2), y1 - sp.cos(q2)
    T = (x1.diff(t) ** 2 + y1.diff(t) ** 2 + x2.diff(t) ** 2 + y2.diff(t) ** 2) / 2
    V = 9.81 * (y1 + y2)
    model = LagrangeModel([q1, q2], T, V)
    eq = model.equilibria(search=(-0.5, 3.5), samples=7)
    got = sorted((round(e["q1"], 9), round(e["q2"], 9)) for e in eq)
    pi = round(np.pi, 9)
    assert got == [(0.0, 0.0), (0.0, pi), (pi, 0.0), (pi, pi)]
    assert [e.stability for e in eq].count("marginally stable") == 1
    assert "Newton" in eq[0].method
    with pytest.raises(ValueError, match=r"search must give an interval for every coordinate; "
                                         r"missing \['q2'\]"):
        model.equilibria(search={"q1": (0, 1)})


def test_bad_input_of_the_modeling_api():
    model, th, (m, ell, g, c) = pendulum()
    par = {"m": 1.0, "l": 1.0, "g": 9.81, "c": 0.1}
    y = dynamicsymbols("y")
    with pytest.raises(ValueError, match=r"the energies do not depend on the coordinate "
                                         r"theta\(t\): T, V, Delta, Pi and the forces"):
        LagrangeModel([th, y], y.diff(t) ** 2, y**2)
    with pytest.raises(ValueError, match=r"coordinates must be distinct"):
        LagrangeModel([th, th], th.diff(t) ** 2)
    with pytest.raises(ValueError, match=r"'mass' names no coordinate, input or parameter of "
                                         r"the model; they are \['theta'\], \[\] and "
                                         r"\['c', 'g', 'l', 'm'\]"):
        model.linearize({"theta": 0.0}, {"mass": 1.0})
    with pytest.raises(ValueError, match=r"the point \{'theta': 0.5\} is not an equilibrium: "
                                         r"the static equations leave 1 of their terms' size"):
        model.linearize({"theta": 0.5}, par)
    with pytest.raises(ValueError, match=r"equilibrium must be a dict coordinate -> value; "
                                         r"got 0.0"):
        model.linearize(0.0, par)
    with pytest.raises(ValueError, match=r"method must be 'auto', 'energies' or 'equations'; "
                                         r"got 'hessian'"):
        model.linearize({"theta": 0.0}, par, method="hessian")
    with pytest.raises(ValueError, match=r"method must be 'auto', 'symbolic' or 'numeric'; "
                                         r"got 'grid'"):
        model.equilibria(par, method="grid")
    with pytest.raises(ValueError, match=r"search must be a finite interval \(lo, hi\) with "
                                         r"lo < hi; got \(1, 0\)"):
        model.equilibria(par, search=(1, 0))
    with pytest.raises(ValueError, match=r"parameters left unsubstituted: \['g', 'l'\]"):
        model.equilibria({"m": 1.0}, method="numeric")  # (c does not enter the statics)
    sweep = model.linearizer({"theta": 0})
    with pytest.raises(ValueError, match=r"the sweep takes the arguments \['c', 'g', 'l', "
                                         r"'m'\]; missing \['c'\], unknown \['k'\]"):
        sweep(m=1.0, l=1.0, g=9.81, k=2.0)
    lin = model.linearize({"theta": 0.0}, par)
    with pytest.raises(ValueError, match=r"inputs must name inputs of the system "
                                         r"\[\]; got 'tau'"):
        lin.ss(inputs=["tau"])
    with pytest.raises(ValueError, match=r"output must be one of \('displacement', 'velocity', "
                                         r"'acceleration'\) or a sequence of them; got 'all'"):
        lin.ss("all")
    with pytest.raises(ValueError, match=r"a FirstOrderSystem needs one coordinate and no "
                                         r"mass"):
        lin.to_first_order_system()
    first = LagrangeModel([th], 0, ell * th**2 / 2, c * th.diff(t) ** 2 / 2)
    with pytest.raises(ValueError, match=r"nonlinear_system needs a mass matrix"):
        first.nonlinear_system({"l": 1.0, "c": 1.0})
    with pytest.raises(ValueError, match=r"a SecondOrderSystem has one degree of freedom and "
                                         r"a mass"):
        first.linearize({"theta": 0}, {"l": 1.0, "c": 1.0}).to_second_order_system()
    u = dynamicsymbols("u")
    drift = LagrangeModel([th], th.diff(t) ** 2 / 2, -sp.cos(th - u))
    with pytest.raises(ValueError, match=r"parameters left unsubstituted: \['t'\]"):
        drift.linearize({"theta": 0.0}, inputs={"u": sp.Symbol("t")})


def test_autonomous_model_without_inputs_gives_a_state_space():
    model, th, (m, ell, g, c) = pendulum()
    lin = model.linearize({th: 0.0}, {m: 2.0, ell: 0.5, g: 9.81, c: 0.3})
    sys = lin.ss(["displacement", "velocity"])
    assert sys.input_labels == ["none"] and np.all(sys.B == 0)
    assert sys.output_labels == ["theta", "theta_dot"]
    np.testing.assert_allclose(sys.A, [[0, 1], [-9.81 / 0.5, -0.3 / 0.5]], rtol=1e-14)


def test_coulomb_friction_has_no_linear_model():
    from mechlti import models

    msg = r"not differentiable at rest \(a Coulomb friction term sgn\(qdot\) or \|qdot\|\)"
    cam = models.motor_cam()  # motion input: the equations route
    par = {"J_O": 0.01, "k": 50.0, "N": 100.0, "e": 0.01, "a": 0.03, "mu": 0.2}
    with pytest.raises(ValueError, match=msg):
        cam.linearize({"psi": 0.0}, par, check=False)
    x = dynamicsymbols("x")
    block = LagrangeModel([x], x.diff(t) ** 2 / 2, 10 * x**2 / 2, 0.3 * sp.Abs(x.diff(t)))
    with pytest.raises(ValueError, match=msg):
        block.linearize({"x": 0.0})


def test_energies_are_read_only():
    model, th, _ = pendulum()
    for attr in ("T", "V", "D", "P", "forces", "q", "qd", "inputs"):
        with pytest.raises(AttributeError):
            setattr(model, attr, 0)
    lin = model.linearize({"theta": 0.0}, {"m": 1.0, "l": 1.0, "g": 9.81, "c": 0.5})
    assert lin.stiffness[0, 0] == pytest.approx(9.81)


def test_channels_are_named():
    from mechlti import models
    from mechlti.lagrange import Channel

    crane = models.overhead_crane(motor=True)
    chans = list(crane._plain.channels.values())
    assert all(isinstance(ch, Channel) for ch in chans)
    assert [ch.name for ch in chans][:3] == ["u", "u_dot", "u_ddot"]
    assert {ch.kind for ch in chans} == {"motion", "force"}



def test_non_finite_and_ill_typed_input_is_refused_by_name():
    model, th, _ = pendulum()
    good = {"m": 1.0, "l": 1.0, "g": 9.81, "c": 0.5}
    for key, bad, exc, match in [
        ("m", float("nan"), ValueError, r"m must be finite; got nan"),
        ("g", float("inf"), ValueError, r"g must be finite; got inf"),
        ("l", sp.zoo, ValueError, r"l must be finite; got zoo"),
    ]:
        with pytest.raises(exc, match=match):
            model.linearize({"theta": 0.0}, {**good, key: bad})
    with pytest.raises(ValueError, match=r"theta must be finite; got nan"):
        model.linearize({"theta": float("nan")}, good)
    with pytest.raises(TypeError, match=r"dicts of name or symbol -> value; got list"):
        model.linearize({"theta": 0.0}, [1.0, 2.0])
    with pytest.raises(TypeError, match=r"kinetic must be a sympy expression \(or 0\); got None"):
        LagrangeModel([th], None, -sp.cos(th))
    with pytest.raises(TypeError, match=r"kinetic must be a sympy expression, not a string"):
        LagrangeModel([th], "m*v**2", -sp.cos(th))
    with pytest.raises(ValueError, match=r"potential must be finite; it holds nan, oo or zoo"):
        LagrangeModel([th], th.diff(t) ** 2, sp.oo * th)
    for T in (th.diff(t) ** 3, sp.exp(th.diff(t))):
        with pytest.raises(ValueError, match=r"kinetic must be at most quadratic in the "
                                             r"coordinates' rates"):
            LagrangeModel([th], T, -sp.cos(th))
