"""mechlti.modal and the modal methods of MultiDofSystem, each against an independent reference."""

import control as ct
import numpy as np
import pytest
from scipy import integrate, linalg

from mechlti import MultiDofSystem, modal

EPS = np.finfo(float).eps


def chain(n, k=100.0, m=1.0, ends=("fixed", "fixed"), damping=None):
    """n equal masses joined by equal springs, each end fixed to the ground or free."""
    K = k * (2 * np.eye(n) - np.eye(n, k=1) - np.eye(n, k=-1))
    if ends[0] == "free":
        K[0, 0] -= k
    if ends[1] == "free":
        K[-1, -1] -= k
    C = np.zeros((n, n)) if damping is None else damping(K)
    return MultiDofSystem(m * np.eye(n), C, K)


# ---------------------------------------------------------------------------------------
# normal modes against analytic cases
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("n", [1, 2, 7, 40])
def test_fixed_fixed_chain(n):
    k, m = 250.0, 2.0
    modes = chain(n, k, m).modes()
    j = np.arange(1, n + 1)
    exact = 2 * np.sqrt(k / m) * np.sin(j * np.pi / (2 * (n + 1)))
    np.testing.assert_allclose(modes.natural_frequencies, exact, rtol=1e-13)
    analytic = np.sin(np.outer(j, j) * np.pi / (n + 1))  # column j: sin(i j pi / (n + 1))
    np.testing.assert_allclose(np.diag(modal.mac(modes.shapes, analytic)), 1.0, rtol=1e-12)
    assert modes.kinds == ("elastic",) * n
    np.testing.assert_allclose(modes.shapes.T @ (m * np.eye(n)) @ modes.shapes, np.eye(n),
                               atol=20 * n * EPS)


def test_free_free_chain_has_one_rigid_mode_exactly_zero():
    n, k = 30, 1.0e4
    masses = np.linspace(1.0, 3.0, n)
    base = chain(n, k, ends=("free", "free"))
    s = MultiDofSystem(np.diag(masses), np.zeros((n, n)), base.stiffness)
    modes = s.modes()
    assert modes.kinds[0] == "rigid-body" and modes.kinds[1:] == ("elastic",) * (n - 1)
    assert modes.eigenvalues[0] == 0.0 and modes.natural_frequencies[0] == 0.0
    np.testing.assert_allclose(modes.shapes[:, 0], modes.shapes[0, 0], rtol=1e-12)  # uniform
    assert np.isnan(modes.damping_ratios[0])
    # effective masses along the rigid direction sum to the total mass; the rigid mode
    # carries all of it, the elastic ones none
    eff = modes.effective_masses(np.ones(n))
    assert eff.sum() == pytest.approx(masses.sum(), rel=1e-13)
    assert eff[0] == pytest.approx(masses.sum(), rel=1e-12)
    assert np.all(eff[1:] < 1e-20 * masses.sum() + 1e-11)
    gamma = modes.participation_factors(np.ones(n))
    assert gamma[0] == pytest.approx(np.sqrt(masses.sum()), rel=1e-12)  # modal mass 1


def test_effective_masses_sum_to_total_mass_on_a_grounded_structure():
    rng = np.random.default_rng(3)
    n = 12
    X = rng.standard_normal((n, n))
    M = X @ X.T + n * np.eye(n)
    Y = rng.standard_normal((n, n))
    K = Y @ Y.T + np.eye(n)
    modes = modal.normal_modes(M, K)
    r = np.ones(n)
    assert modes.effective_masses(r).sum() == pytest.approx(r @ M @ r, rel=1e-12)


def test_consistent_mass_bar_against_the_discrete_dispersion_relation():
    # fixed-free bar of N linear elements: consistent mass rho A h / 6 [[2, 1], [1, 2]],
    # stiffness E A / h [[1, -1], [-1, 1]]. u_i = sin(i theta) solves the interior rows when
    # w^2 = (6 E / (rho h^2)) (1 - cos theta) / (2 + cos theta), and the free end when
    # N theta = (2j - 1) pi / 2: the exact eigenvalues of the discrete model
    N, E, rho, A, L = 12, 2.1e11, 7800.0, 1e-4, 2.0
    h = L / N
    M = np.zeros((N + 1, N + 1))
    K = np.zeros((N + 1, N + 1))
    for e in range(N):
        idx = np.ix_([e, e + 1], [e, e + 1])
        M[idx] += rho * A * h / 6 * np.array([[2.0, 1.0], [1.0, 2.0]])
        K[idx] += E * A / h * np.array([[1.0, -1.0], [-1.0, 1.0]])
    bar = MultiDofSystem(M[1:, 1:], np.zeros((N, N)), K[1:, 1:])  # node 0 fixed
    theta = (2 * np.arange(1, N + 1) - 1) * np.pi / (2 * N)
    exact = np.sqrt(6 * E / (rho * h**2) * (1 - np.cos(theta)) / (2 + np.cos(theta)))
    modes = bar.modes()
    np.testing.assert_allclose(modes.natural_frequencies, exact, rtol=1e-12)
    shapes = np.sin(np.outer(np.arange(1, N + 1), theta))
    np.testing.assert_allclose(np.diag(modal.mac(modes.shapes, shapes)), 1.0, rtol=1e-11)


def test_double_pendulum_from_lagrange():
    # equal masses and lengths: w^2 = (g / l)(2 -+ sqrt 2)
    import sympy as sp
    from sympy.physics.mechanics import dynamicsymbols

    from mechlti.lagrange import LagrangeModel

    t = dynamicsymbols._t
    q1, q2 = dynamicsymbols("q1 q2")
    m, ell, g = sp.symbols("m l g", positive=True)
    x1, y1 = ell * sp.sin(q1), -ell * sp.cos(q1)
    x2, y2 = x1 + ell * sp.sin(q2), y1 - ell * sp.cos(q2)
    T = m / 2 * (x1.diff(t) ** 2 + y1.diff(t) ** 2 + x2.diff(t) ** 2 + y2.diff(t) ** 2)
    V = m * g * (y1 + y2)
    model = LagrangeModel([q1, q2], T, V)
    lin = model.linearize({"q1": 0, "q2": 0}, {"m": 1.3, "l": 0.7, "g": 9.81})
    modes = lin.to_multidof_system().modes()
    exact = np.sqrt(9.81 / 0.7 * np.array([2 - np.sqrt(2), 2 + np.sqrt(2)]))
    np.testing.assert_allclose(modes.natural_frequencies, exact, rtol=1e-13)
    # the lower mode swings both links the same way, the upper one opposite: q2/q1 = +-sqrt 2
    ratios = modes.shapes[1] / modes.shapes[0]
    np.testing.assert_allclose(ratios, [np.sqrt(2), -np.sqrt(2)], rtol=1e-12)
    # standing up (q = pi, pi) both modes are unstable: reported as such, not as NaN
    up = model.linearize({"q1": np.pi, "q2": np.pi}, {"m": 1.3, "l": 0.7, "g": 9.81})
    um = up.to_multidof_system().modes()
    assert um.kinds == ("unstable", "unstable") and np.all(um.eigenvalues < 0)
    np.testing.assert_allclose(um.natural_frequencies, exact[::-1], rtol=1e-12)


def test_n_link_pendulum_from_lagrange():
    import sympy as sp
    from sympy.physics.mechanics import dynamicsymbols

    from mechlti.lagrange import LagrangeModel

    t = dynamicsymbols._t
    n = 4
    q = dynamicsymbols(f"q1:{n + 1}")
    m, ell, g = sp.symbols("m l g", positive=True)
    x = y = T = V = 0
    for i in range(n):
        x, y = x + ell * sp.sin(q[i]), y - ell * sp.cos(q[i])
        T += m / 2 * (x.diff(t) ** 2 + y.diff(t) ** 2)
        V += m * g * y
    model = LagrangeModel(list(q), T, V)
    par = {"m": 1.0, "l": 0.5, "g": 9.81}
    lin = model.linearize({f"q{i + 1}": 0 for i in range(n)}, par)
    modes = lin.to_multidof_system().modes()
    # independent: the linearized pendulum's M_ij = m l^2 (n - max(i, j)),
    # K = m g l diag(n - i), solved as a dense non-symmetric eigenproblem
    i = np.arange(n)
    Mx = 1.0 * 0.25 * (n - np.maximum.outer(i, i))
    Kx = np.diag(1.0 * 9.81 * 0.5 * (n - i))
    ref = np.sort(np.sqrt(np.linalg.eigvals(np.linalg.solve(Mx, Kx)).real))
    np.testing.assert_allclose(modes.natural_frequencies, ref, rtol=1e-12)
    assert lin.to_multidof_system().coordinates == ("q1", "q2", "q3", "q4")


# ---------------------------------------------------------------------------------------
# properties over random structures, repeated modes
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("seed", range(8))
@pytest.mark.parametrize("n", [2, 15, 200])
def test_random_pairs_orthogonality_at_rounding_level(seed, n):
    rng = np.random.default_rng(seed + 100 * n)
    X = rng.standard_normal((n, n))
    M = X @ X.T / n + 0.5 * np.eye(n)
    Y = rng.standard_normal((n, n))
    K = 10.0 ** rng.uniform(-3, 6) * (Y @ Y.T / n + 0.01 * np.eye(n))
    modes = modal.normal_modes(M, K)
    phi, lam = modes.shapes, modes.eigenvalues
    assert np.all(np.diff(lam) >= 0)
    # residuals relative to the matrix norms: rounding level (a few n eps)
    ortho = np.abs(phi.T @ M @ phi - np.eye(n)).max()
    assert ortho <= 50 * n * EPS * np.linalg.norm(M, 2) * np.linalg.norm(phi, 2) ** 2
    stiff = np.abs(phi.T @ K @ phi - np.diag(lam)).max()
    assert stiff <= 50 * n * EPS * np.linalg.norm(K, 2) * np.linalg.norm(phi, 2) ** 2
    resid = np.abs(K @ phi - M @ phi * lam).max()
    assert resid <= 50 * n * EPS * np.linalg.norm(K, 2) * np.abs(phi).max()
    # the sign convention: the largest component of each shape is positive
    idx = np.argmax(np.abs(phi), axis=0)
    assert np.all(phi[idx, np.arange(n)] > 0)


@pytest.mark.parametrize("seed", range(5))
def test_repeated_frequencies_get_an_m_orthonormal_basis(seed):
    # a symmetric structure: eigenvalues 1 (three times), 4, 9 in a random M-geometry
    rng = np.random.default_rng(seed)
    n = 5
    X = rng.standard_normal((n, n))
    M = X @ X.T + n * np.eye(n)
    L = np.linalg.cholesky(M)
    Q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    lam = np.array([1.0, 1.0, 1.0, 4.0, 9.0])
    # K = L Q diag(lam) Q^T L^T has K v = lam M v with v = L^-T Q e
    K = L @ Q @ np.diag(lam) @ Q.T @ L.T
    K = 0.5 * (K + K.T)
    modes = modal.normal_modes(M, K)
    np.testing.assert_allclose(modes.eigenvalues, lam, rtol=1e-12)
    block = modes.shapes[:, :3]
    np.testing.assert_allclose(block.T @ M @ block, np.eye(3), atol=1e-13)
    np.testing.assert_allclose(K @ block, M @ block, atol=1e-12 * np.linalg.norm(K))


def test_normalizations():
    s = chain(4)
    for norm in ("max", "unit"):
        modes = s.modes(normalization=norm)
        mm = modes.modal_masses
        ref = s.modes()
        np.testing.assert_allclose(modes.natural_frequencies, ref.natural_frequencies)
        np.testing.assert_allclose(modes.modal_stiffnesses / mm, ref.eigenvalues, rtol=1e-13)
        if norm == "max":
            np.testing.assert_allclose(np.abs(modes.shapes).max(axis=0), 1.0, rtol=1e-15)
        else:
            np.testing.assert_allclose(np.linalg.norm(modes.shapes, axis=0), 1.0, rtol=1e-15)
        # participation factors do not depend on the normalization's scale up to its sign
        np.testing.assert_allclose(modes.effective_masses(np.ones(4)),
                                   ref.effective_masses(np.ones(4)), rtol=1e-12, atol=1e-28)


# ---------------------------------------------------------------------------------------
# damping models
# ---------------------------------------------------------------------------------------


def test_rayleigh_damping_is_classical_with_the_two_ratios():
    s0 = chain(10)
    w = s0.modes().natural_frequencies
    a, b = modal.rayleigh_coefficients([w[0], w[5]], [0.02, 0.05])
    C = modal.rayleigh_damping(s0.mass, s0.stiffness, a, b)
    modes = MultiDofSystem(s0.mass, C, s0.stiffness).modes()
    assert modes.classically_damped and modes.nonproportionality < 1e-12
    np.testing.assert_allclose(modes.damping_ratios, a / (2 * w) + b * w / 2, rtol=1e-12)
    np.testing.assert_allclose(modes.damping_ratios[[0, 5]], [0.02, 0.05], rtol=1e-12)


def test_modal_damping_gives_each_mode_its_ratio():
    s0 = chain(6, ends=("fixed", "free"))
    zeta = np.array([0.01, 0.02, 0.03, 0.05, 0.08, 0.13])
    C = modal.modal_damping(s0.mass, s0.stiffness, zeta)
    modes = MultiDofSystem(s0.mass, C, s0.stiffness).modes()
    assert modes.classically_damped
    np.testing.assert_allclose(modes.damping_ratios, zeta, rtol=1e-11)
    C1 = modal.modal_damping(s0.mass, s0.stiffness, 0.05)
    np.testing.assert_allclose(MultiDofSystem(s0.mass, C1, s0.stiffness).modes().damping_ratios,
                               0.05, rtol=1e-11)


def test_a_local_damper_is_not_classical():
    s0 = chain(5)
    C = np.zeros((5, 5))
    C[0, 0] = 3.0  # one dashpot to ground at the first mass
    modes = MultiDofSystem(s0.mass, C, s0.stiffness).modes()
    assert not modes.classically_damped and modes.nonproportionality > 0.1


def test_mac():
    a = np.array([[1.0, 0.0], [0.0, 1.0], [1.0, 1.0]])
    np.testing.assert_allclose(modal.mac(a, a), [[1.0, 0.25], [0.25, 1.0]], rtol=1e-15)
    np.testing.assert_allclose(modal.mac(a, 3j * a), modal.mac(a, a), rtol=1e-15)


# ---------------------------------------------------------------------------------------
# complex modes against control.damp
# ---------------------------------------------------------------------------------------


def _damp_sorted(sys):
    wn, zeta, poles = ct.damp(sys, doprint=False)
    order = np.lexsort((-poles.imag, wn))
    return wn[order], zeta[order], poles[order]


@pytest.mark.parametrize("case", ["local damper", "overdamped", "undamped", "gyroscopic"])
def test_complex_modes_against_control_damp(case):
    s0 = chain(4)
    C = np.zeros((4, 4))
    G = None
    if case == "local damper":
        C[0, 0] = 3.0
    elif case == "overdamped":
        C = 20.0 * np.eye(4)  # zeta_j = 10 / w_j: mode 1 (w = 6.2) overdamped, the others not
    elif case == "gyroscopic":
        G = np.zeros((4, 4))
        G[0, 1], G[1, 0] = 2.0, -2.0
        C[3, 3] = 0.5
    s = MultiDofSystem(s0.mass, C, s0.stiffness, gyroscopic=G)
    cm = s.complex_modes()
    wn, zeta, poles = _damp_sorted(s.ss())
    np.testing.assert_allclose(cm.eigenvalues, poles, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(cm.natural_frequencies, wn, rtol=1e-12)
    np.testing.assert_allclose(cm.damping_ratios, zeta, rtol=1e-10, atol=1e-12)
    A = s.state_matrices()[0]
    np.testing.assert_allclose(A @ cm.right, cm.right * cm.eigenvalues, atol=1e-10)
    np.testing.assert_allclose(cm.left.conj().T @ cm.right, np.eye(8), atol=1e-10)
    np.testing.assert_allclose(np.abs(cm.shapes).max(axis=0), 1.0, rtol=1e-14)
    if case == "undamped":  # the eigenvalues' real parts are rounding, as control.damp's
        assert np.all(np.abs(cm.damping_ratios) < 1e-14)
    if case == "overdamped":
        real = cm.eigenvalues.imag == 0
        assert real.sum() == 2 and np.all(cm.damping_ratios[real] == 1.0)


# ---------------------------------------------------------------------------------------
# FRF matrices
# ---------------------------------------------------------------------------------------


def test_frf_direct_modal_and_control_agree():
    s0 = chain(8)
    a, b = modal.rayleigh_coefficients([5.0, 15.0], [0.02, 0.03])
    s = MultiDofSystem(s0.mass, modal.rayleigh_damping(s0.mass, s0.stiffness, a, b),
                       s0.stiffness)
    w = np.linspace(0.0, 25.0, 301)
    modal_h = s.frf(w, method="modal")
    direct = s.frf(w, method="direct")
    scale = np.abs(direct).max()
    np.testing.assert_allclose(modal_h, direct, rtol=0, atol=1e-12 * scale)
    fr = ct.frequency_response(s.ss(), w)
    np.testing.assert_allclose(np.moveaxis(fr.complex, -1, 0), direct, rtol=0,
                               atol=1e-12 * scale)
    # mobility and accelerance
    np.testing.assert_allclose(s.frf(w, kind="mobility", method="direct"),
                               1j * w[:, None, None] * direct, rtol=1e-13, atol=1e-300)
    np.testing.assert_allclose(s.frf(w, kind="accelerance", dofs=[0, 7], inputs=[3],
                                     method="direct"),
                               -(w**2)[:, None, None] * direct[:, [0, 7]][:, :, [3]],
                               rtol=1e-13, atol=1e-300)


def test_frf_non_classical_goes_direct_and_matches_control():
    s0 = chain(6)
    C = np.zeros((6, 6))
    C[2, 2] = 4.0
    s = MultiDofSystem(s0.mass, C, s0.stiffness)
    w = np.linspace(0.5, 25.0, 200)
    H = s.frf(w)
    fr = ct.frequency_response(s.ss(), w)
    np.testing.assert_allclose(np.moveaxis(fr.complex, -1, 0), H, rtol=0,
                               atol=1e-12 * np.abs(H).max())
    with pytest.raises(ValueError, match=r"method='modal' needs classical damping"):
        s.frf(w, method="modal")


def test_truncated_frf_with_residual_flexibility():
    s0 = chain(30)
    C = modal.modal_damping(s0.mass, s0.stiffness, 0.02)
    s = MultiDofSystem(s0.mass, C, s0.stiffness)
    w = np.array([0.0, 0.2, 0.5])  # well below the first mode (w1 = 1.013)
    full = s.frf(w)
    bare = s.frf(w, modes=3)
    corrected = s.frf(w, modes=3, residual=True)
    np.testing.assert_allclose(corrected[0], np.linalg.inv(s.stiffness), rtol=1e-12,
                               atol=1e-14)  # exact statics
    assert np.abs(corrected - full).max() < 0.02 * np.abs(bare - full).max()


# ---------------------------------------------------------------------------------------
# modal superposition against solve_ivp
# ---------------------------------------------------------------------------------------


def _ivp(s, t, x0, v0, force=None):
    A, B = s.state_matrices()
    n = s.n_dof
    f = np.zeros(B.shape[1]) if force is None else force

    def rhs(_, z):
        return A @ z + B @ f

    sol = integrate.solve_ivp(rhs, (t[0], t[-1]), np.concatenate([x0, v0]), t_eval=t,
                              method="DOP853", rtol=1e-12, atol=1e-14)
    return sol.y[:n]


@pytest.mark.parametrize("ends", [("fixed", "fixed"), ("free", "free")])
def test_modal_superposition_against_solve_ivp(ends):
    n = 6
    s0 = chain(n, ends=ends)
    a, b = 0.05, 0.002
    s = MultiDofSystem(s0.mass, modal.rayleigh_damping(s0.mass, s0.stiffness, a, b),
                       s0.stiffness)
    t = np.linspace(0.0, 3.0, 301)
    rng = np.random.default_rng(0)
    x0, v0 = rng.standard_normal(n) * 0.01, rng.standard_normal(n) * 0.1
    free = modal.modal_free_response(s, t, x0, v0)
    np.testing.assert_allclose(free, _ivp(s, t, x0, v0), atol=1e-10)
    # a unit impulse on input 2 is the free response from the velocity M^-1 e
    e = s.input_matrix[:, 2]
    imp = modal.modal_impulse_response(s, t, 2)
    np.testing.assert_allclose(imp, _ivp(s, t, np.zeros(n), np.linalg.solve(s.mass, e)),
                               atol=1e-10)
    step = modal.modal_step_response(s, t, 2)
    force = np.zeros(n)
    force[2] = 1.0
    np.testing.assert_allclose(step, _ivp(s, t, np.zeros(n), np.zeros(n), force), atol=1e-10)


@pytest.mark.parametrize("kind", ["cos", "sin"])
def test_modal_harmonic_response_against_solve_ivp(kind):
    n = 5
    s0 = chain(n)
    s = MultiDofSystem(s0.mass, modal.rayleigh_damping(s0.mass, s0.stiffness, 0.3, 0.003),
                       s0.stiffness)
    w = 9.0
    t = np.linspace(0.0, 4.0, 401)
    A, B = s.state_matrices()

    def rhs(tt, z):
        drive = np.cos(w * tt) if kind == "cos" else np.sin(w * tt)
        return A @ z + B[:, 1] * drive

    sol = integrate.solve_ivp(rhs, (0.0, 4.0), np.zeros(2 * n), t_eval=t, method="DOP853",
                              rtol=1e-12, atol=1e-14)
    got = modal.modal_harmonic_response(s, w, t, 1, kind=kind)
    np.testing.assert_allclose(got, sol.y[:n], atol=1e-10)
    steady = modal.modal_harmonic_response(s, w, t, 1, kind=kind, part="steady")
    H = s.frf([w], dofs=None, inputs=[1])[0, :, 0]  # steady state from the FRF
    ref = (H[:, None] * np.exp(1j * w * t)).real if kind == "cos" else \
        (H[:, None] * np.exp(1j * w * t)).imag
    np.testing.assert_allclose(steady, ref, atol=1e-12)


def test_modal_superposition_refuses_non_classical_damping():
    s0 = chain(3)
    C = np.zeros((3, 3))
    C[0, 0] = 1.0
    s = MultiDofSystem(s0.mass, C, s0.stiffness)
    with pytest.raises(ValueError, match=r"modal superposition needs classical damping"):
        modal.modal_free_response(s, [0.0, 1.0], np.ones(3), np.zeros(3))


# ---------------------------------------------------------------------------------------
# modal state-space realisations
# ---------------------------------------------------------------------------------------


def test_modal_ss_matches_ss_and_truncates():
    s0 = chain(5, ends=("fixed", "free"))
    C = modal.modal_damping(s0.mass, s0.stiffness, 0.03)
    s = MultiDofSystem(s0.mass, C, s0.stiffness, coordinates=list("abcde"))
    full = s.modal_ss(output=["displacement", "acceleration"], dofs=["e"])
    ref = s.ss(["displacement", "acceleration"], dofs=["e"])
    w = np.linspace(0.1, 30, 200)
    np.testing.assert_allclose(ct.frequency_response(full, w).complex,
                               ct.frequency_response(ref, w).complex, rtol=1e-10, atol=1e-14)
    assert full.output_labels == ["e", "e_ddot"] and full.input_labels == ["F1", "F2", "F3",
                                                                           "F4", "F5"]
    two = s.modal_ss(2, name="two modes")
    assert two.state_labels == ["q1", "q2", "q1_dot", "q2_dot"] and two.name == "two modes"
    # the truncated model keeps the first two resonances exactly
    poles = np.sort_complex(two.poles())
    np.testing.assert_allclose(np.sort(np.abs(poles))[::2], s.modes().natural_frequencies[:2],
                               rtol=1e-12)


# ---------------------------------------------------------------------------------------
# bad input
# ---------------------------------------------------------------------------------------


def test_bad_input():
    s = chain(3)
    with pytest.raises(ValueError, match=r"normalization must be 'mass', 'max' or 'unit'; got "
                                         r"'peak'"):
        s.modes(normalization="peak")
    with pytest.raises(ValueError, match=r"influence must be a vector of 3 entries \(one per "
                                         r"degree of freedom\); got shape \(2,\)"):
        s.modes().effective_masses([1.0, 1.0])
    with pytest.raises(ValueError, match=r"modes must be a whole number in \[1, 3\]; got 4"):
        s.frf([1.0], method="modal", modes=4)
    with pytest.raises(ValueError, match=r"modes must be a whole number in \[1, 3\]; got 0"):
        s.modal_ss(0)
    with pytest.raises(ValueError, match=r"residual needs modes"):
        s.frf([1.0], residual=True)
    with pytest.raises(ValueError, match=r"frequency must be finite and >= 0; got -1.0"):
        s.frf([-1.0])
    with pytest.raises(ValueError, match=r"kind must be one of \('receptance', 'mobility', "
                                         r"'accelerance'\); got 'compliance'"):
        s.frf([1.0], kind="compliance")
    with pytest.raises(ValueError, match=r"dofs must be indices in \[0, 3\); got \[3\]"):
        s.frf([1.0], dofs=[3])
    with pytest.raises(ValueError, match=r"the dynamic stiffness is singular"):
        MultiDofSystem([[1.0]], [[0.0]], [[4.0]]).frf([2.0], method="direct")  # K - w^2 M = 0
    with pytest.raises(ValueError, match=r"frequencies must be distinct"):
        modal.rayleigh_coefficients([1.0, 1.0], [0.1, 0.1])
    with pytest.raises(ValueError, match=r"frequencies and damping_ratios must hold two values"):
        modal.rayleigh_coefficients([1.0, 2.0, 3.0], [0.1, 0.1, 0.1])
    with pytest.raises(ValueError, match=r"damping_ratios must hold one ratio per mode \(3\)"):
        modal.modal_damping(s.mass, s.stiffness, [0.1, 0.2])
    with pytest.raises(ValueError, match=r"shapes_a and shapes_b must have one row per degree"):
        modal.mac(np.ones((3, 2)), np.ones((4, 2)))
    with pytest.raises(ValueError, match=r"x0 must hold 3 values"):
        modal.modal_free_response(s, [0.0, 1.0], [1.0], [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"input_index must be an input column in \[0, 3\)"):
        modal.modal_step_response(s, [0.0, 1.0], 5)
    with pytest.raises(ValueError, match=r"mass must be symmetric"):
        MultiDofSystem([[1.0, 0.5], [0.0, 1.0]], np.zeros((2, 2)), np.eye(2))
    with pytest.raises(ValueError, match=r"stiffness must be a 2 x 2 matrix"):
        modal.normal_modes(np.eye(2), np.eye(3))


@pytest.mark.parametrize("scale", [1e-150, 1e-60, 1.0, 1e60, 1e150])
def test_normal_modes_scale_with_the_matrices(scale):
    """omega^2 = eigenvalues of (K, M): dividing M by s^2 multiplies every omega by s, also
    where M alone is far from 1 (eigh sees M and K each divided by its largest entry)."""
    M = np.diag([2.0, 1.0, 3.0])
    K = np.array([[3.0, -1.0, 0.0], [-1.0, 2.0, -1.0], [0.0, -1.0, 1.0]]) * 1e5
    ref = np.sqrt(linalg.eigh(K, M, eigvals_only=True))
    got = modal.normal_modes(M / scale**2, K)
    np.testing.assert_allclose(got.natural_frequencies, ref * scale, rtol=1e-13)
    np.testing.assert_allclose(got.modal_masses, 1.0, rtol=1e-13)
    assert got.kinds == ("elastic",) * 3


def test_normal_modes_outside_the_float_range_are_refused():
    with pytest.raises(ValueError, match=r"stiffness/mass ratio 1e\+300/1e-300 puts the "
                                         r"eigenvalues omega\^2 outside the float64 range"):
        modal.normal_modes([[1e-300]], [[1e300]])
    with pytest.raises(ValueError, match=r"stiffness/mass ratio 1e-200/1e\+200"):
        modal.normal_modes([[1e200]], [[1e-200]])  # omega^2 = 1e-400 is not a rigid mode
    with pytest.raises(ValueError, match=r"mass must be positive definite; got a zero matrix"):
        modal.normal_modes([[0.0]], [[1.0]])
