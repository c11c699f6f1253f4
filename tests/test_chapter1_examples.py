"""The worked examples of Angeles, Chapter 1, against mechlti.models and mechlti.lagrange.

Each model in mechlti.models is built from the kinematics; the book's printed equations
are typed here and compared at random points (all symbols, coordinates, rates and inputs
drawn at random), which checks the identity without relying on sympy's simplification.
Reference numbers are the examples' data worked to six or more digits from the book's
printed equations; tolerances are half a unit of the last digit given.
"""

import numpy as np
import pytest
import sympy as sp
from sympy.physics.mechanics import LagrangesMethod, ReferenceFrame, dynamicsymbols

from mechlti import elements, models
from mechlti.lagrange import LagrangeModel

t = dynamicsymbols._t
RNG = np.random.default_rng(11)


def _random_point(exprs):
    """Random values for every symbol, function of time and derivative in exprs."""
    atoms = set()
    for e in exprs:
        atoms |= e.atoms(sp.Derivative) | e.atoms(sp.core.function.AppliedUndef)
    derivs = sorted((a for a in atoms if isinstance(a, sp.Derivative)),
                    key=lambda d: -d.derivative_count)
    funcs = [a for a in atoms if not isinstance(a, sp.Derivative)]
    point = [(d, RNG.uniform(-2, 2)) for d in derivs] + [(f, RNG.uniform(-2, 2)) for f in funcs]
    syms = set().union(*(e.free_symbols for e in exprs)) - {t}
    return point, {s: RNG.uniform(0.5, 2.0) for s in syms}


def assert_same(a, b, points=6, rtol=1e-12, extra=None):
    """a == b as functions: equal at random points (parameters in (0.5, 2))."""
    a, b = sp.sympify(a), sp.sympify(b)
    for _ in range(points):
        point, syms = _random_point([a, b])
        syms.update(extra or {})
        va = complex(a.subs(point).subs(syms))
        vb = complex(b.subs(point).subs(syms))
        assert abs(va - vb) <= rtol * max(abs(va), abs(vb), 1.0), (va, vb)


def sym(model, name):
    return next(p for p in model.parameters if str(p) == name)


def fn(name):
    return dynamicsymbols(name)


# ---------------------------------------------------------------- Ex. 1.5.1, 1.6.1 - 1.6.3
def test_ex_1_5_1_crank_spring_torque():
    # Ex. 1.5.1: tau/(k l^2) at 45 deg, the peak at 65.068 deg, zero at 120 deg
    assert elements.crank_spring_torque(np.radians(45), 1.0, 1.0) == pytest.approx(0.324423,
                                                                                 abs=5e-7)
    from scipy import optimize
    res = optimize.minimize_scalar(lambda x: -elements.crank_spring_torque(x, 1.0, 1.0),
                                   bounds=(0.5, 1.5), method="bounded",
                                   options={"xatol": 1e-10})
    assert np.degrees(res.x) == pytest.approx(65.068, abs=5e-4)
    assert -res.fun == pytest.approx(0.369009, abs=5e-7)
    assert abs(elements.crank_spring_torque(np.radians(120), 1.0, 1.0)) < 1e-15
    # independently, by virtual work: |tau| = |dV/dtheta| with V = k (s - l)^2 / 2
    th, k, ell = sp.symbols("theta k l", positive=True)
    V = k * (2 * ell * sp.cos(th / 2) - ell) ** 2 / 2
    dV = sp.lambdify((th, k, ell), sp.diff(V, th))
    x = np.linspace(-2, 2, 9)
    np.testing.assert_allclose(np.abs(elements.crank_spring_torque(x, 3.0, 0.7)),
                               np.abs(dV(x, 3.0, 0.7)), rtol=1e-13, atol=1e-15)
    # the book's "linear near 0": slope k l^2 / 2
    assert elements.crank_spring_torque(1e-6, 2.0, 1.5) / 1e-6 == pytest.approx(2.25, rel=1e-9)
    with pytest.raises(ValueError, match=r"stiffness must be finite and > 0; got -1.0"):
        elements.crank_spring_torque(0.1, -1.0, 1.0)


def test_ex_1_6_1_rolling_ring_kinematics():
    # no slip at the contact Q: v_C + omega E (Q - C) = 0 gives omega = (a - b) thetadot / a
    a, b, om = sp.symbols("a b omega", positive=True)
    th = fn("theta")
    e = sp.Matrix([sp.sin(th), -sp.cos(th)])
    E = sp.Matrix([[0, -1], [1, 0]])
    C = (a - b) * e  # ring centre, the pin's centre at the origin
    Q = -b * e  # contact: on the pin, a from C
    assert sp.simplify((Q - C).dot(Q - C) - a**2) == 0
    vQ = C.diff(t) + om * E * (Q - C)
    sol = sp.solve(vQ[0], om)
    assert sp.simplify(sol[0] - (a - b) / a * th.diff(t)) == 0
    # the eccentric-plate model uses that ratio: with d = 0 it is the ring, whose kinetic
    # energy about the contact point is (I_C + m a^2) omega^2 / 2 (Eq. 1.25)
    plate = models.eccentric_plate()
    psi = plate.q[0]
    T0 = plate.T.subs(sym(plate, "d"), 0)
    m, IC, a_, = sym(plate, "m"), sym(plate, "I_C"), sym(plate, "a")
    assert_same(T0, (IC + m * a_**2) * psi.diff(t) ** 2 / 2)


def test_ex_1_6_2_configuration_dependent_damping():
    model = models.crank_dashpot()
    th = model.q[0]
    c, ell = sym(model, "c"), sym(model, "l")
    assert_same(model.D, c * ell**2 * (1 - sp.cos(th)) * th.diff(t) ** 2 / 4)
    gf = model.generalized_forces()
    assert_same(gf.dissipative[0], -c * ell**2 * (1 - sp.cos(th)) * th.diff(t) / 2)
    assert gf.force[0] == fn("tau") and gf.mass[0] == 0  # a first-order model


def test_ex_1_6_3_and_1_9_5_epicyclic_train():
    model = models.epicyclic_train()
    th = model.q[0]
    m, M, a, b = (sym(model, n) for n in "m M a b".split())
    cO, cC = sym(model, "c_O"), sym(model, "c_C")
    # Ex. 1.6.3: Delta = [c_C + (a/b)^2 c_O] thetadot^2 / 2
    assert_same(model.D, (cC + (a / b) ** 2 * cO) * th.diff(t) ** 2 / 2)
    # Ex. 1.9.5: T = (2m + 9M)(a - b)^2 thetadot^2 / 12, Lagrange (2m + 9M)(a-b)^2 thdd / 6 = 0
    assert_same(model.T, (2 * m + 9 * M) * (a - b) ** 2 * th.diff(t) ** 2 / 12)
    eom = model.equations_of_motion()[0].subs({cO: 0, cC: 0})
    assert_same(eom, (2 * m + 9 * M) * (a - b) ** 2 * th.diff(t, 2) / 6)
    # every configuration (and rate) is an equilibrium
    with pytest.raises(ValueError, match=r"identically 0 = 0: every configuration"):
        model.equilibria({m: 1, M: 1, a: 2, b: 1, cO: 0.1, cC: 0.1})


# ------------------------------------------------------------------------ Ex. 1.6.4
def test_ex_1_6_4_locomotive_wheels():
    model = models.locomotive_wheels()
    th = model.q[0]
    m, M, a, b, c, g = (sym(model, n) for n in "m M a b c g".split())
    mass = 3 * m * a**2 + M * (a**2 + 2 * a * b * sp.cos(th) + b**2)
    book = (mass * th.diff(t, 2) - M * a * b * sp.sin(th) * th.diff(t) ** 2
            - M * g * b * sp.sin(th) + 2 * c * th.diff(t))
    assert_same(model.equations_of_motion()[0], book)
    gf = model.generalized_forces()
    assert_same(gf.mass[0], mass)
    assert_same(gf.h[0], -M * a * b * sp.sin(th) * th.diff(t) ** 2)
    assert_same(gf.potential[0], M * g * b * sp.sin(th))
    assert gf.motion[0] == 0 and gf.force[0] == 0
    assert_same(gf.dissipative[0], -2 * c * th.diff(t))
    # [DERIVED] bar below the centres (theta = pi): k_E = M g b, m_E = 3 m a^2 + M (a - b)^2
    par = {"m": 40.0, "M": 15.0, "a": 0.5, "b": 0.3, "c": 2.0, "g": 9.81}
    down = model.linearize({"theta": np.pi}, par)
    mE = 3 * 40 * 0.25 + 15 * 0.2**2
    s = down.to_second_order_system()
    assert s.natural_frequency == pytest.approx(np.sqrt(15 * 9.81 * 0.3 / mE), rel=1e-13)
    assert s.damping_ratio == pytest.approx(2.0 / np.sqrt(15 * 9.81 * 0.3 * mE), rel=1e-13)
    assert model.linearize({"theta": 0.0}, par).stability == "unstable"


# ------------------------------------------------------- Ex. 1.6.5, 1.6.6, 1.9.1, 1.10.1
def test_ex_1_6_5_and_1_6_6_overhead_crane():
    for motor in (False, True):
        model = models.overhead_crane(motor=motor)
        th, u = model.q[0], fn("u")
        m, ell, c, g = (sym(model, n) for n in "m l c g".split())
        tau = fn("tau") if motor else 0
        book = (m * ell**2 / 3 * th.diff(t, 2) + m * g * ell / 2 * sp.sin(th)
                - m * ell / 2 * sp.cos(th) * u.diff(t, 2) + c * th.diff(t) - tau)
        assert_same(model.equations_of_motion()[0], book)
        gf = model.generalized_forces()
        assert_same(gf.potential[0], -m * g * ell / 2 * sp.sin(th))
        assert_same(gf.motion[0], m * ell / 2 * sp.cos(th) * u.diff(t, 2))
        assert_same(gf.force[0], tau)
        assert_same(gf.dissipative[0], -c * th.diff(t))
        assert gf.h[0] == 0
        assert model.motion_inputs == (u,)
        assert model.force_inputs == ((fn("tau"),) if motor else ())


def test_ex_1_9_1_and_1_10_1_crane_equilibria_and_frequencies():
    # Ex. 1.9.1 with g = 9.81, l = 1: theta_E = 0, 17.0042, 45 deg; wn = 3.836014, 3.922716,
    # 4.561815 rad/s; rod up unstable; no damping, so rod down is marginally stable
    model = models.overhead_crane()
    par = {"M": 5.0, "m": 1.0, "l": 1.0, "c": 0.0, "g": 9.81}
    for a, theta_deg, wn in [(0.0, 0.0, 3.836014), (3.0, 17.0042, 3.922716),
                             (9.81, 45.0, 4.561815)]:
        eq = model.equilibria(par, inputs={"u_ddot": a}, search=(-1.5, 4.5))
        assert len(eq) == 2
        down, up = eq
        assert np.degrees(down["theta"]) == pytest.approx(theta_deg, abs=5e-5)
        assert up["theta"] == pytest.approx(down["theta"] + np.pi, abs=1e-12)
        assert (down.stability, up.stability) == ("marginally stable", "unstable")
        lin = model.linearize({"theta": down["theta"]}, par, inputs={"u_ddot": a})
        assert lin.natural_frequency == pytest.approx(wn, abs=5e-7)
        assert lin.damping_ratio == 0.0
        assert "Brent" in down.method
    # symbolically: tan(theta_E) = a / g
    a = sp.Symbol("a", positive=True)
    sols = model.equilibria(inputs={"u_ddot": a})
    g = sym(model, "g")
    # sympy writes them as half-angle arctangents; both satisfy tan(theta_E) = a / g
    assert len(sols) == 2
    for s in sols:
        val = float(s["theta"].subs({a: 3.0, g: 9.81}))
        assert np.tan(val) == pytest.approx(3.0 / 9.81, rel=1e-14)
    assert all(s.stability is None and "sympy.solve" in s.method for s in sols)
    # the lambdified sweep over the cart acceleration: wn = sqrt(3 sqrt(a^2 + g^2) / (2 l))
    sweep = model.linearizer({"theta": sp.atan(a / g)}, inputs={"u_ddot": a})
    acc = np.linspace(0.0, 20.0, 101)
    res = sweep(a=acc, g=9.81, l=1.0, m=1.0, c=0.0)
    np.testing.assert_allclose(res.natural_frequency,
                               np.sqrt(3 * np.hypot(acc, 9.81) / 2.0), rtol=1e-13)
    assert res.input_names == ("u_ddot",)


# ------------------------------------------------------------------- Ex. 1.6.7, 1.9.3, 1.10.3
def test_ex_1_6_7_eccentric_plate_equation():
    model = models.eccentric_plate()
    psi = model.q[0]
    m, IC, a, b, d, g = (sym(model, n) for n in "m I_C a b d g".split())
    th = a / (a - b) * psi
    book = ((IC + m * (a**2 + d**2 + 2 * a * d * sp.cos(th - psi))) * psi.diff(t, 2)
            - m * a * d * b / (a - b) * sp.sin(th - psi) * psi.diff(t) ** 2
            + m * g * (a * sp.sin(th) + d * sp.sin(psi)))
    # b < a for a physical plate
    assert_same(model.equations_of_motion()[0], book, extra={b: 0.4, a: 1.3})


def test_ex_1_9_3_eccentric_plate_equilibria_erratum():
    # Ex. 1.9.3 with b = a/2, d = 3a/2: psi_E = 0, 138.5904, 180, 221.4096 deg. The book says the
    # two roots at cos(psi) = -3/4 "are not equilibrium configurations"; they are roots of
    # Eq. 1.46 and equilibria of this model, unstable (k_E = -0.875 m g a), and reported so.
    model = models.eccentric_plate()
    par = {"m": 2.0, "I_C": 0.3, "a": 1.0, "b": 0.5, "d": 1.5, "g": 9.81}
    eq = model.equilibria(par, search=(-0.1, 2 * np.pi - 0.1))
    deg = [np.degrees(e["psi"]) for e in eq]
    np.testing.assert_allclose(deg, [0.0, 138.5904, 180.0, 221.4096], atol=5e-5)
    mga = 2.0 * 9.81 * 1.0
    np.testing.assert_allclose([e.stiffness[0, 0] / mga for e in eq],
                               [3.5, -0.875, 0.5, -0.875], rtol=1e-12)
    assert [e.stability for e in eq] == ["marginally stable", "unstable", "marginally stable",
                                         "unstable"]


def test_ex_1_10_3_eccentric_plate_frequencies():
    # with a = 1, b = 0.5, d = 1.5, m = 1, I_C = 0.5, g = 9.81
    model = models.eccentric_plate()
    par = {"m": 1.0, "I_C": 0.5, "a": 1.0, "b": 0.5, "d": 1.5, "g": 9.81}
    wn = [model.linearize({"psi": q}, par).natural_frequency for q in (0.0, np.pi)]
    np.testing.assert_allclose(wn, [2.255364, 2.557342], atol=5e-7)
    # general b, psi_E = 0: wn^2 = m g [a^2 + (a - b) d] / ((a - b)[I_C + m (a + d)^2])
    sweep = model.linearizer({"psi": 0})
    b = np.linspace(0.1, 0.9, 9)
    d = np.linspace(0.2, 3.0, 15)[:, None]
    res = sweep(m=1.3, I_C=0.4, a=1.0, b=b, d=d, g=9.81)
    ref = np.sqrt(1.3 * 9.81 * (1 + (1 - b) * d) / ((1 - b) * (0.4 + 1.3 * (1 + d) ** 2)))
    np.testing.assert_allclose(res.natural_frequency, ref, rtol=1e-13)
    # b = a/2, psi_E = pi: stable while d < d_C = 2a, unstable beyond
    for dd, expected in ((1.99, "marginally stable"), (2.01, "unstable")):
        lin = model.linearize({"psi": np.pi}, {**par, "d": dd})
        assert lin.stability == expected


# ------------------------------------------------------------------- Ex. 1.6.8, 1.9.2, 1.10.2
def test_ex_1_6_8_actuator_equation():
    model = models.actuator()
    th, F = model.q[0], fn("F")
    m, a, k, c, g = (sym(model, n) for n in "m a k c g".split())
    half = th / 2
    # the consistent form (docs/errata.md, Ex. 1.6.8): phi_d = -c a^2 thetadot cos^2(theta/2), from the book's
    # own Delta; the printed -c a thetadot cos(theta/2) is dimensionally wrong (erratum)
    book = (m * a**2 / 3 * th.diff(t, 2) + a * ((2 * k * a - m * g) * sp.sin(half) - k * a)
            * sp.cos(half) + c * a**2 * th.diff(t) * sp.cos(half) ** 2 - F * a * sp.cos(half))
    assert_same(model.equations_of_motion()[0], book)
    gf = model.generalized_forces()
    assert_same(gf.force[0], F * a * sp.cos(half))
    assert_same(gf.dissipative[0], -c * a**2 * th.diff(t) * sp.cos(half) ** 2)
    assert model.force_inputs == (F,) and model.motion_inputs == ()


def test_ex_1_9_2_and_1_10_2_actuator_equilibria_and_erratum():
    # with m g / (k a) = 2 - sqrt(2), F = 0: theta_E = 90, 180, 270 deg; at 90 and 270:
    # wn = 1.029884 sqrt(k/m), zeta = 0.728238 c / sqrt(k m); at 180: k_E/m_E = -0.621320 k/m.
    # Book erratum: its zeta carries an extra 1/a; the consistent zeta does not depend on a.
    model = models.actuator()
    for a in (1.0, 0.25):
        k, m, c = 400.0, 3.0, 5.0
        g = (2 - np.sqrt(2)) * k * a / m
        par = {"m": m, "a": a, "k": k, "c": c, "g": g}
        eq = model.equilibria(par, search=(0.0, 2 * np.pi - 1e-3))
        np.testing.assert_allclose([np.degrees(e["theta"]) for e in eq], [90, 180, 270],
                                   atol=1e-9)
        assert [e.stability for e in eq] == ["asymptotically stable", "unstable",
                                             "asymptotically stable"]
        for e in (eq[0], eq[2]):
            s = model.linearize({"theta": e["theta"]}, par).to_second_order_system()
            assert s.natural_frequency / np.sqrt(k / m) == pytest.approx(1.029884, abs=5e-7)
            assert s.damping_ratio * np.sqrt(k * m) / c == pytest.approx(0.728238, abs=5e-7)
        mid = model.linearize({"theta": np.pi}, par)
        assert np.isnan(mid.natural_frequency) and np.isnan(mid.damping_ratio)
        assert mid.stiffness[0, 0] / mid.mass[0, 0] / (k / m) == pytest.approx(-0.621320,
                                                                              abs=5e-7)
        assert mid.damping[0, 0] == pytest.approx(0.0, abs=1e-12)
        # the ram enters through its moment arm: d(phi)/dF = a cos(theta_E / 2)
        lin = model.linearize({"theta": np.pi / 2}, par)
        assert lin.input_names == ("F",) and lin.input_kinds == ("force",)
        assert lin.input_matrix[0, 0] == pytest.approx(a * np.cos(np.pi / 4), rel=1e-14)


# ------------------------------------------------------------------------ Ex. 1.6.9
def test_ex_1_6_9_control_surface_parts():
    model = models.control_surface()
    th, u, tau = model.q[0], fn("u"), fn("tau")
    m, ell, k, c, g = (sym(model, n) for n in "m l k c g".split())
    gf = model.generalized_forces()
    # (i) force-controlled, (ii) motion-controlled, (iii) potential, (iv) dissipative
    assert_same(gf.force[0], tau)
    assert_same(gf.motion[0], m * ell / 2 * sp.cos(th) * u.diff(t, 2)
                + c * ell * u.diff(t) * sp.cos(th) + k * ell * u * sp.cos(th))
    assert_same(gf.potential[0], -m * g * ell / 2 * sp.sin(th)
                - k * ell**2 * (1 + sp.sin(th)) * sp.cos(th))
    assert_same(gf.dissipative[0], -c * ell**2 * th.diff(t) * sp.cos(th) ** 2)
    assert_same(gf.mass[0], m * ell**2 / 3)
    assert_same(gf.total[0] - gf.mass[0] * th.diff(t, 2) - gf.h[0],
                -model.equations_of_motion()[0])
    # the linear model keeps the input channels apart, each with its kind
    par = {"m": 0.8, "l": 0.4, "k": 50.0, "c": 0.6, "g": 9.81}
    eq = model.equilibria(par, inputs={"u": 0.4}, search=(-1.5, 1.5))
    lin = model.linearize({"theta": eq[0]["theta"]}, par, inputs={"u": 0.4})
    assert lin.input_names == ("u", "u_dot", "u_ddot", "tau")
    assert lin.input_kinds == ("motion", "motion", "motion", "force")
    cth = np.cos(eq[0]["theta"])
    np.testing.assert_allclose(lin.input_matrix[0], [50 * 0.4 * cth, 0.6 * 0.4 * cth,
                                                     0.8 * 0.4 / 2 * cth, 1.0], rtol=1e-13)
    sys = lin.ss(["displacement", "velocity"], inputs=["tau"], name="surface")
    assert sys.input_labels == ["tau"] and sys.state_labels == ["theta", "theta_dot"]
    assert sys.output_labels == ["theta", "theta_dot"]


# ---------------------------------------------------------------- Ex. 1.6.10, 1.6.11
def test_ex_1_6_10_first_order_clutch():
    model = models.hydraulic_clutch()
    th, w = model.q[0], fn("omega")
    k, c = sym(model, "k"), sym(model, "c")
    # thetadot = -(k/c) theta + omega(t) (Ex. 1.6.10)
    assert_same(model.equations_of_motion()[0] / c, th.diff(t) + k / c * th - w)
    lin = model.linearize({"theta": 0.0}, {"k": 30.0, "c": 2.0})
    assert lin.first_order and lin.stability == "asymptotically stable"
    fo = lin.to_first_order_system()
    assert fo.rate == pytest.approx(15.0, rel=1e-15)
    sys = lin.ss()
    assert sys.state_labels == ["theta"] and sys.input_labels == ["omega"]
    np.testing.assert_allclose(sys.A, [[-15.0]], rtol=1e-15)
    np.testing.assert_allclose(sys.B, [[1.0]], rtol=1e-15)


def test_ex_1_6_11_clutch_rotor_marginal():
    model = models.clutch_rotor()
    th, w = model.q[0], fn("omega")
    J, c = sym(model, "J"), sym(model, "c")
    assert_same(model.equations_of_motion()[0], J * th.diff(t, 2) + c * th.diff(t) - c * w)
    lin = model.linearize({"theta": 0.3}, {"J": 0.02, "c": 0.5})
    # k_E = 0, c_E > 0: the book's Eq. 1.54 says asymptotically stable; it is marginal
    assert lin.stiffness[0, 0] == 0 and lin.stability == "marginally stable"
    import control as ct
    tf = ct.tf(lin.ss())
    np.testing.assert_allclose(np.asarray(ct.evalfr(tf, 2j)).ravel(),
                               [0.5 / (0.02 * (2j) ** 2 + 0.5 * 2j)], rtol=1e-13)


# ---------------------------------------------------------------- Ex. 1.8.1, 1.8.2
def test_ex_1_8_1_and_1_8_2_motor_cam_with_coulomb_friction():
    model = models.motor_cam()
    psi, th = model.q[0], fn("theta")
    J, k, N, e, a, mu = (sym(model, n) for n in "J_O k N e a mu".split())
    book = (J * psi.diff(t, 2) + k * psi - k * th + N * e * sp.cos(psi)
            + mu * N * (a + e * sp.sin(psi)) * sp.sign(psi.diff(t)))
    assert_same(model.equations_of_motion()[0], book)
    gf = model.generalized_forces()
    assert_same(gf.potential[0], -k * psi)
    assert_same(gf.motion[0], k * th)
    assert_same(gf.force[0], -N * e * sp.cos(psi))
    # Ex. 1.8.1: phi_C = -mu N (a + e sin psi) sgn(psidot), and its power is -Delta (F50)
    assert_same(gf.dissipative[0], -mu * N * (a + e * sp.sin(psi)) * sp.sign(psi.diff(t)))
    assert_same(gf.dissipative[0] * psi.diff(t), -model.D)
    assert model.motion_inputs == (th,)


# --------------------------------------------------------------- Ex. 1.9.4, 1.10.4
def test_ex_1_9_4_rack_and_pinion_indifferent():
    model = models.rack_and_pinion()
    th = model.q[0]
    m, inertia, a = sym(model, "m"), sym(model, "I"), sym(model, "a")
    assert_same(model.equations_of_motion()[0], (inertia + m * a**2) * th.diff(t, 2))
    with pytest.raises(ValueError, match=r"indifferent equilibrium"):
        model.equilibria({"m": 1.0, "I": 0.1, "a": 0.2})
    lin = model.linearize({"theta": 1.0}, {"m": 1.0, "I": 0.1, "a": 0.2})
    assert lin.stability == "unstable"  # a double root at 0: the angle drifts


def test_ex_1_10_4_hanging_mass():
    unloaded = models.hanging_mass()
    m, k, c, g = (sym(unloaded, n) for n in "m k c g".split())
    (eq,) = unloaded.equilibria()  # symbolic: xi_E = m g / k
    assert sp.simplify(eq["xi"] - m * g / k) == 0
    xi = unloaded.q[0]
    assert_same(unloaded.equations_of_motion()[0],
                m * xi.diff(t, 2) + c * xi.diff(t) + k * xi - m * g)
    lin = unloaded.symbolic_linearization({"xi": m * g / k})
    assert (lin["mass"][0], lin["damping"][0], lin["stiffness"][0]) == (m, c, k)
    # measured from the static equilibrium, the weight drops out: a homogeneous equation
    fromeq = models.hanging_mass("equilibrium")
    x = fromeq.q[0]
    assert sp.expand(fromeq.equations_of_motion()[0]
                     - (m * x.diff(t, 2) + c * x.diff(t) + k * x)) == 0
    (eq0,) = fromeq.equilibria()
    assert eq0["x"] == 0
    with pytest.raises(ValueError, match=r"coordinate must be 'unloaded' or 'equilibrium'"):
        models.hanging_mass("ceiling")


def test_exercise_1_5_transport_links():
    # the normalised model Exercise 1.5 gives: thdd + (12/5) c/(m l^2) thd
    # + (2g/(5l))(4 sin th - 3 cos th) = 0: theta_E = 36.8699, 216.8699 deg,
    # wn = sqrt(2 g / l) at the first, the second unstable
    th = fn("theta")
    c, m, ell, g = sp.symbols("c m l g", positive=True)
    model = LagrangeModel([th], th.diff(t) ** 2 / 2,
                          -2 * g / (5 * ell) * (4 * sp.cos(th) + 3 * sp.sin(th)),
                          sp.Rational(6, 5) * c / (m * ell**2) * th.diff(t) ** 2)
    par = {"c": 0.01, "m": 1.0, "l": 0.5, "g": 9.81}
    eq = model.equilibria(par, search=(0.0, 2 * np.pi))
    np.testing.assert_allclose([np.degrees(e["theta"]) for e in eq], [36.8699, 216.8699],
                               atol=5e-5)
    assert [e.stability for e in eq] == ["asymptotically stable", "unstable"]
    s = model.linearize({"theta": eq[0]["theta"]}, par).to_second_order_system()
    assert s.natural_frequency == pytest.approx(np.sqrt(2 * 9.81 / 0.5), rel=1e-13)
    assert s.damping_ratio == pytest.approx(6 * 0.01 / (5 * 0.25 * np.sqrt(2 * 9.81 / 0.5)),
                                            rel=1e-13)


# --------------------------------------------------------------- cross-checks
@pytest.mark.parametrize("name, equilibrium, par", [
    ("locomotive_wheels", {"theta": np.pi},
     {"m": 40.0, "M": 15.0, "a": 0.5, "b": 0.3, "c": 2.0, "g": 9.81}),
    ("eccentric_plate", {"psi": np.pi},
     {"m": 1.0, "I_C": 0.5, "a": 1.0, "b": 0.5, "d": 1.5, "g": 9.81}),
    ("actuator", {"theta": np.pi / 2},
     {"m": 3.0, "a": 1.0, "k": 400.0, "c": 5.0, "g": (2 - np.sqrt(2)) * 400 / 3}),
])
def test_linear_models_against_sympy_lagranges_method(name, equilibrium, par):
    # sympy.physics.mechanics forms Lagrange's equations from L = T - V, with Delta and Pi
    # entering as generalized forces -dDelta/dqd + dPi/dqd, and linearizes them itself
    model = getattr(models, name)()
    q = model.q[0]
    qd = q.diff(t)
    values = {p: par[str(p)] for p in model.parameters}
    v = sp.Symbol("v")
    Q = (-sp.diff(model.D.subs(qd, v), v) + sp.diff(model.P.subs(qd, v), v)).subs(v, qd)
    # the coordinate is a body's angle: the generalized force is a torque on that body
    N = ReferenceFrame("N")
    body = N.orientnew("B", "Axis", [q, N.z])
    lm = LagrangesMethod(model.T - model.V, [q], forcelist=[(body, Q * N.z)], frame=N)
    lm.form_lagranges_equations()
    r = model.force_inputs
    op = {q: list(equilibrium.values())[0], qd: 0, q.diff(t, 2): 0, **{ri: 0 for ri in r}}
    A, B, inp = lm.linearize(q_ind=[q], qd_ind=[qd], A_and_B=True, op_point=op)
    A = np.array(A.subs(values), dtype=float)
    lin = model.linearize(equilibrium, par)
    sys = lin.ss(["displacement", "velocity"])
    np.testing.assert_allclose(sys.A, A, rtol=1e-12, atol=1e-12)
    if r:
        Bn = np.array(B.subs(values), dtype=float)
        np.testing.assert_allclose(sys.B, Bn, rtol=1e-12, atol=1e-12)
        assert [str(x) for x in inp] == [str(ri) for ri in r]


def test_crane_against_python_control_linearize():
    # python-control linearizes the nonlinear model numerically (finite differences)
    import control as ct
    model = models.overhead_crane(motor=True)
    par = {"M": 5.0, "m": 2.0, "l": 1.2, "c": 0.4, "g": 9.81}
    a = 3.0
    (down, _) = model.equilibria(par, inputs={"u_ddot": a}, search=(-1.5, 4.5))
    lin = model.linearize({"theta": down["theta"]}, par, inputs={"u_ddot": a})
    ours = lin.ss(["displacement", "velocity"])
    nl = model.nonlinear_system(par, name="crane")
    assert nl.input_labels == ["u_ddot", "tau"] and nl.state_labels == ["theta", "theta_dot"]
    theirs = ct.linearize(nl, [down["theta"], 0.0], [a, 0.0])
    np.testing.assert_allclose(theirs.A, ours.A, rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(theirs.B, ours.B, rtol=1e-6, atol=1e-6)
    # and the nonlinear model at rest stays at rest
    np.testing.assert_allclose(nl.updfcn(0.0, [down["theta"], 0.0], [a, 0.0], {}), 0.0,
                               atol=1e-12)


# --------------------------------------------------------------- properties
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

PLATE = models.eccentric_plate()
PLATE_SWEEP = {q: PLATE.linearizer({"psi": q}) for q in (0.0, np.pi)}


@settings(max_examples=30)
@given(a=st.floats(0.05, 5.0), b_frac=st.floats(0.01, 0.99), d=st.floats(0.0, 4.0),
       m=st.floats(0.1, 100.0), ic=st.floats(1e-3, 10.0), at_pi=st.booleans())
def test_routes_and_sweep_agree_on_the_eccentric_plate(a, b_frac, d, m, ic, at_pi):
    # the energies route, the full-equations route and the lambdified sweep are three
    # computations of one linear model; psi = 0 is always an equilibrium, psi = pi only for
    # b = a/2, so the equilibrium check is off
    par = {"a": a, "b": b_frac * a, "d": d, "m": m, "I_C": ic, "g": 9.81}
    q = np.pi if at_pi else 0.0
    fast = PLATE.linearize({"psi": q}, par, method="energies", check=False)
    full = PLATE.linearize({"psi": q}, par, method="equations", check=False)
    sweep = PLATE_SWEEP[q](**par)
    for x, y in ((fast, full), (fast, sweep)):
        for attr in ("mass", "damping", "stiffness"):
            u, v = getattr(x, attr), np.reshape(getattr(y, attr), (1, 1))
            np.testing.assert_allclose(u, v, rtol=1e-11, atol=1e-11 * np.max(np.abs(u)))
    if not at_pi:  # the closed form of Ex. 1.10.3, any b
        wn2 = m * 9.81 * (a**2 + (a - b_frac * a) * d) / ((a - b_frac * a) * (ic + m * (a + d)**2))
        assert fast.stiffness[0, 0] / fast.mass[0, 0] == pytest.approx(wn2, rel=1e-11)


# ---------------------------------------------------------------- Exercise 1.15, the hint
def test_exercise_1_15_hint_and_the_equilibrium_search():
    # The hint says y = -m x meets y = sin x away from 0 iff m <= 1. The line meets it iff
    # -m lies in the range of sin(x)/x away from 0, [-0.217234, 1): for m > 0, iff
    # m <= 0.21723 (docs/errata.md). The equilibria of V = -cos x + m x^2 / 2 are those
    # roots, and the search finds the pair that appears at the critical m.
    from scipy import optimize

    res = optimize.minimize_scalar(lambda x: np.sin(x) / x, bracket=(3.5, 4.5, 5.5), tol=1e-12)
    m_crit = -res.fun
    assert m_crit == pytest.approx(0.21723, abs=5e-6)
    x = fn("x")
    m = sp.Symbol("m", positive=True)
    model = LagrangeModel([x], x.diff(t) ** 2 / 2, -sp.cos(x) + m * x**2 / 2)
    below = model.equilibria({"m": m_crit * (1 - 1e-5)}, search=(-8.0, 8.0))
    above = model.equilibria({"m": m_crit * (1 + 1e-5)}, search=(-8.0, 8.0))
    assert [round(e["x"], 8) for e in above] == [0.0]
    roots = np.array([e["x"] for e in below])
    assert roots.size == 5 and roots[2] == 0.0
    np.testing.assert_allclose(np.sin(roots) + m_crit * (1 - 1e-5) * roots, 0.0, atol=1e-12)
    # the close pair straddles the tangency point x = 4.4934 (the first minimum of sin x/x)
    assert roots[3] < res.x < roots[4] and roots[4] - roots[3] < 0.05
    assert [e.stability for e in below[3:]] == ["unstable", "marginally stable"]
    # m = 1, where the hint draws the line, has only the root at 0
    assert [e["x"] for e in model.equilibria({"m": 1.0}, search=(-8.0, 8.0))] == [0.0]

