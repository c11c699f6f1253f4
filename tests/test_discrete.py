"""mechlti.discrete: ZOH matrices from the closed forms, and the lifted simulation.

Independent references: python-control's sample_system and scipy's cont2discrete (Pade
matrix exponentials), the closed-form responses of mechlti.sdof (a different formula for
the same exact samples), and a plain dense recursion written here.
"""

import control as ct
import numpy as np
import pytest
from scipy import signal

from mechlti import FirstOrderSystem, MultiDofSystem, SecondOrderSystem, discrete, sdof


def dense(phi, gamma, C, D, u, x0):
    """x[k+1] = Phi x[k] + Gamma u[k]; y = C x + D u, one step at a time."""
    N = u.shape[1]
    x = np.empty((phi.shape[0], N))
    x[:, 0] = x0
    for k in range(N - 1):
        x[:, k + 1] = phi @ x[:, k] + gamma @ u[:, k]
    return C @ x + D @ u, x


ZETAS = [0.0, 0.05, 1 - 1e-10, 1.0, 1 + 1e-10, 3.0]


@pytest.mark.parametrize("zeta", ZETAS)
@pytest.mark.parametrize("T", [1e-4, 0.01, 0.5])
def test_zoh_closed_form_matches_control_and_scipy(zeta, T):
    s = SecondOrderSystem.from_natural_frequency(4.0, zeta, mass=2.5)
    phi, gamma = discrete.zoh(s, T)
    d = ct.sample_system(s.ss(), T, method="zoh")
    np.testing.assert_allclose(phi, d.A, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(gamma, d.B, rtol=1e-11, atol=1e-16)
    ad, bd, *_ = signal.cont2discrete((s.ss().A, s.ss().B, s.ss().C, s.ss().D), T)
    np.testing.assert_allclose(phi, ad, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(gamma, bd, rtol=1e-11, atol=1e-16)
    # and it is the book's transition matrix and [j_S, j_I] / m at T
    np.testing.assert_array_equal(phi, sdof.transition_matrix(4.0, zeta, T))
    assert gamma[0, 0] == sdof.step_response(4.0, zeta, T) / 2.5


def test_zoh_first_order_and_generic():
    f = FirstOrderSystem(0.7, input_gain=3.0)
    phi, gamma = discrete.zoh(f, 0.2)
    assert phi[0, 0] == pytest.approx(np.exp(-0.14), rel=1e-15)
    assert gamma[0, 0] == pytest.approx(3.0 * (1 - np.exp(-0.14)) / 0.7, rel=1e-15)
    d = ct.sample_system(f.ss(), 0.2, method="zoh")
    np.testing.assert_allclose(gamma, d.B, rtol=1e-14)
    # a transfer function goes through the augmented-matrix route
    g = ct.tf([1.0, 2.0], [1.0, 3.0, 5.0, 1.0])
    phi, gamma = discrete.zoh(g, 0.1)
    dd = ct.sample_system(ct.ss(g), 0.1, method="zoh")
    np.testing.assert_allclose(phi, dd.A, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(gamma, dd.B, rtol=1e-12, atol=1e-15)


def test_zoh_ss_and_compare_report():
    s = SecondOrderSystem(1.0, 0.4, 9.0)
    d = discrete.zoh_ss(s, 0.05, name="disc")
    assert d.dt == 0.05 and d.name == "disc"
    assert d.input_labels == ["F"] and d.state_labels == ["x", "x_dot"]
    report = discrete.compare_c2d(s, 0.05)
    text = str(report)
    assert "control.sample_system" in text and "scipy.signal.cont2discrete" in text
    values = report.to_dict()
    assert values["sampling_time"] == 0.05
    assert max(v for k, v in values.items() if k != "sampling_time") < 1e-13


@pytest.mark.parametrize("zeta", ZETAS)
def test_simulate_exact_at_samples(zeta):
    s = SecondOrderSystem.from_natural_frequency(3.0, zeta, mass=2.0)
    T, N = 0.02, 400
    t = np.arange(N) * T
    # constant force: the step response per newton
    r = discrete.simulate(s, T, np.ones(N))
    np.testing.assert_allclose(r.time, t)
    np.testing.assert_allclose(r.outputs, s.step_response(t), rtol=0, atol=1e-13)
    # a pulse of 25 samples: sdof.pulse_response (force per unit mass = F/m)
    u = np.where(np.arange(N) < 25, 4.0, 0.0)
    r = discrete.simulate(s, T, u)
    np.testing.assert_allclose(r.outputs, sdof.pulse_response(3.0, zeta, t, 25 * T, 4.0 / 2.0),
                               rtol=0, atol=1e-13)
    # piecewise-constant levels from an initial state: shifted steps plus free response
    levels = np.repeat([1.0, -2.0, 0.5, 3.0], N // 4)
    r = discrete.simulate(s, T, levels, x0=[0.1, -0.3])
    times = np.array([0.0, 100 * T, 200 * T, 300 * T])
    heights = np.diff(np.concatenate([[0.0], [1.0, -2.0, 0.5, 3.0]])) / 2.0
    expected = (sdof.shifted_steps_response(3.0, zeta, t, times, heights)
                + sdof.free_response(3.0, zeta, t, 0.1, -0.3))
    np.testing.assert_allclose(r.outputs, expected, rtol=0, atol=1e-12)


def test_simulate_matches_dense_recursion_mimo_with_feedthrough():
    rng = np.random.default_rng(3)
    A = rng.standard_normal((6, 6)) - 3 * np.eye(6)
    sys = ct.ss(A, rng.standard_normal((6, 2)), rng.standard_normal((3, 6)),
                rng.standard_normal((3, 2)))
    u = rng.standard_normal((2, 1000))
    x0 = rng.standard_normal(6)
    r = discrete.simulate(sys, 0.01, u, x0, return_states=True)
    phi, gamma = discrete.zoh(sys, 0.01)
    y, x = dense(phi, gamma, sys.C, sys.D, u, x0)
    np.testing.assert_allclose(r.outputs, y, rtol=0, atol=1e-12 * np.abs(y).max())
    np.testing.assert_allclose(r.states, x, rtol=0, atol=1e-12 * np.abs(x).max())
    assert r.outputs.shape == (3, 1000) and r.inputs.shape == (2, 1000)


@pytest.mark.parametrize("N", [1, 2, 127, 128, 129, 1000])
def test_simulate_any_length(N):
    # lengths around the block size, and degenerate ones
    s = SecondOrderSystem(1.0, 0.3, 4.0)
    u = np.sin(np.arange(N) * 0.1)
    r = discrete.simulate(s, 0.05, u, x0=[1.0, 0.0])
    phi, gamma = discrete.zoh(s, 0.05)
    y, _ = dense(phi, gamma, np.array([[1.0, 0.0]]), np.zeros((1, 1)), u[None, :], [1.0, 0.0])
    np.testing.assert_allclose(r.outputs, y[0], rtol=0, atol=1e-13)


def test_simulate_defective_transition_matrix():
    # critically damped: A has a Jordan block, so Phi is defective; the lifted path needs
    # no eigen-decomposition and still equals the dense recursion
    s = SecondOrderSystem(1.0, 4.0, 4.0)
    assert s.regime == "critically damped"
    u = np.cos(np.arange(5000) * 0.01)
    phi, gamma = discrete.zoh(s, 0.01)
    y, _ = dense(phi, gamma, np.array([[1.0, 0.0]]), np.zeros((1, 1)), u[None, :], [0, 0])
    np.testing.assert_allclose(discrete.simulate(s, 0.01, u).outputs, y[0], rtol=0,
                               atol=1e-13 * np.abs(y).max())


def test_zoh_error_study():
    # smooth input: ZOH errs by O(T) (the held input lags half a sample), python-control's
    # forced_response (linear interpolation) by O(T^2); errors against the exact
    # convolution of mechlti.sdof with the callable input
    s = SecondOrderSystem.from_natural_frequency(2 * np.pi, 0.1)
    f = lambda t: np.sin(3 * t)  # noqa: E731
    tc = np.linspace(0, 5, 51)
    exact = sdof.zero_state_response(s.natural_frequency, s.damping_ratio, tc, f)
    errs_zoh, errs_foh = [], []
    for T in (0.02, 0.01, 0.005):
        t = np.arange(int(round(5 / T)) + 1) * T
        step = int(round(0.1 / T))
        errs_zoh.append(np.max(np.abs(discrete.simulate(s, T, f(t)).outputs[::step] - exact)))
        errs_foh.append(np.max(np.abs(ct.forced_response(s.ss(), t, U=f(t)).outputs[::step]
                                      - exact)))
    for a, b in zip(errs_zoh, errs_zoh[1:], strict=False):
        assert a / b == pytest.approx(2.0, rel=0.05)
    for a, b in zip(errs_foh, errs_foh[1:], strict=False):
        assert a / b == pytest.approx(4.0, rel=0.05)


def test_time_response_data():
    s = SecondOrderSystem(1.0, 0.3, 4.0)
    r = discrete.simulate(s, 0.1, np.zeros(10), x0=[1, 0])
    assert isinstance(r, ct.TimeResponseData)
    assert r.output_labels == ["x"] and r.input_labels == ["F"]
    assert r.states.shape == (0, 10)  # not recorded unless asked for
    r = discrete.simulate(s, 0.1, np.zeros(10), x0=[1, 0], return_states=True)
    assert r.states.shape == (2, 10) and r.state_labels == ["x", "x_dot"]
    np.testing.assert_allclose(r.states[1], s.free_response(r.time, 1, 0, derivative=1),
                               atol=1e-14)


def test_suggest_sampling_time():
    s = SecondOrderSystem.from_natural_frequency(10.0, 0.2)
    assert discrete.suggest_sampling_time(s) == pytest.approx(2 * np.pi / 200)
    over = SecondOrderSystem.from_natural_frequency(10.0, 3.0)
    fast = (3.0 + np.sqrt(8.0)) * 10.0
    assert discrete.suggest_sampling_time(over, samples_per_period=10) == pytest.approx(
        2 * np.pi / (10 * fast))
    assert discrete.suggest_sampling_time(FirstOrderSystem(5.0)) == pytest.approx(
        2 * np.pi / 100)
    with pytest.raises(ValueError, match=r"samples_per_period must be > 1; got 0.5"):
        discrete.suggest_sampling_time(s, samples_per_period=0.5)
    with pytest.raises(ValueError, match=r"system has no dynamics to resolve"):
        discrete.suggest_sampling_time(FirstOrderSystem(0.0))


# ---------------------------------------------------------------------------------------
# n-dof systems
# ---------------------------------------------------------------------------------------


def _chain(n, k=100.0, c=0.0):
    K = np.zeros((n, n))
    for i in range(n):
        K[i, i] += 2 * k if i + 1 < n else k
        if i + 1 < n:
            K[i, i + 1] = K[i + 1, i] = -k
    return MultiDofSystem(np.eye(n), c * K / k, K, np.eye(n)[:, -1:])


def test_multidof_natural_frequencies_and_ss():
    two = MultiDofSystem(np.diag([1.0, 2.0]), np.zeros((2, 2)), [[3.0, -1.0], [-1.0, 1.0]])
    lam = np.linalg.eigvals(np.linalg.solve(np.diag([1.0, 2.0]), [[3.0, -1.0], [-1.0, 1.0]]))
    np.testing.assert_allclose(two.natural_frequencies, np.sqrt(np.sort(lam.real)), rtol=1e-14)
    sys = two.ss(["displacement", "acceleration"], dofs=[1], name="two")
    assert sys.output_labels == ["x2", "x2_ddot"] and sys.input_labels == ["F1", "F2"]
    assert sys.state_labels == ["x1", "x2", "x1_dot", "x2_dot"]
    # the same system by python-control's own numbers: M q'' + K q = F
    w = np.array([0.3, 1.7])
    resp = ct.frequency_response(two.ss(dofs=[0]), w)
    H = np.array([np.linalg.inv(-(wi**2) * np.diag([1.0, 2.0]) + [[3.0, -1.0], [-1.0, 1.0]])
                  for wi in w])
    np.testing.assert_allclose(resp.complex[0, 0], H[:, 0, 0], rtol=1e-12)


def test_undamped_stays_undamped():
    chain = _chain(8)
    for T in (1e-3, 0.05, 0.4):
        phi, _ = discrete.zoh(chain, T)
        np.testing.assert_allclose(np.abs(np.linalg.eigvals(phi)), 1.0, rtol=0, atol=1e-12)
    # and a long free run keeps its energy
    n = chain.n_dof
    x0 = np.concatenate([np.linspace(0.1, 0.5, n), np.zeros(n)])
    r = discrete.simulate(chain.ss(["displacement", "velocity"]), 0.01, np.zeros(20000), x0)
    q, v = r.outputs[:n], r.outputs[n:]
    energy = 0.5 * np.sum(v * v, axis=0) + 0.5 * np.einsum("ik,ij,jk->k", q, chain.stiffness, q)
    assert np.max(np.abs(energy / energy[0] - 1)) < 1e-10


def test_multidof_matches_dense_and_control():
    chain = _chain(6, c=0.5)
    sys = chain.ss(dofs=[0, 5])
    u = np.repeat(np.random.default_rng(1).standard_normal(20), 50)
    r = discrete.simulate(chain.ss(dofs=[0, 5]), 0.01, u)
    phi, gamma = discrete.zoh(sys, 0.01)
    y, _ = dense(phi, gamma, sys.C, sys.D, u[None, :], np.zeros(12))
    np.testing.assert_allclose(r.outputs, y, rtol=0, atol=1e-12 * np.abs(y).max())
    d = ct.forced_response(discrete.zoh_ss(sys, 0.01), np.arange(u.size) * 0.01, U=u)
    np.testing.assert_allclose(r.outputs, d.outputs, rtol=0, atol=1e-12 * np.abs(y).max())


@pytest.mark.parametrize(
    "call, exc, match",
    [
        (lambda s: discrete.zoh(s, 0.0), ValueError, r"sampling_time must be finite and > 0; "
                                                    r"got 0.0"),
        (lambda s: discrete.zoh(s, np.inf), ValueError, r"sampling_time must be finite and > 0; "
                                                       r"got inf"),
        (lambda s: discrete.simulate(s, -0.1, [1.0]), ValueError,
         r"sampling_time must be finite and > 0; got -0.1"),
        (lambda s: discrete.simulate(s, 0.1, np.ones((2, 5))), ValueError,
         r"u must have shape \(N,\) for one input, \(1, N\) for 1 inputs, or \(records, 1, N\) "
         r"for a batch; got shape \(2, 5\)"),
        (lambda s: discrete.simulate(s, 0.1, [1.0, np.nan]), ValueError,
         r"u must be finite; got nan at index 1"),
        (lambda s: discrete.simulate(s, 0.1, [1.0, 2.0], x0=[1.0]), ValueError,
         r"x0 must hold 2 states \(or \(1, 2\) for a batch of 1 records\); got shape \(1,\)"),
        (lambda s: discrete.simulate(s, 0.1, []), ValueError,
         r"u must hold at least one sample of one record; got shape \(0,\)"),
        (lambda s: discrete.zoh("spring", 0.1), TypeError, r"system must be a SecondOrderSystem"),
        (lambda s: discrete.zoh(ct.tf([1], [1, 1], 0.1), 0.1), ValueError,
         r"system must be continuous-time; got dt = 0.1"),
    ],
)
def test_bad_input(call, exc, match):
    with pytest.raises(exc, match=match):
        call(SecondOrderSystem(1.0, 0.2, 1.0))


# ---------------------------------------------------------------------------------------
# the modal route of simulate
# ---------------------------------------------------------------------------------------


def _classical_chain(n, alpha, beta, masses=None):
    from mechlti import modal

    K = 1e4 * (2 * np.eye(n) - np.eye(n, k=1) - np.eye(n, k=-1))
    M = np.diag(np.linspace(1.0, 2.0, n) if masses is None else masses)
    C = modal.rayleigh_damping(M, K, alpha, beta)
    return MultiDofSystem(M, C, K, np.eye(n)[:, [0, n - 1]])


@pytest.mark.parametrize("alpha, beta, label", [
    (0.5, 2e-4, "light"), (0.0, 0.0, "undamped"), (100.0, 0.0, "lower modes overdamped"),
    (0.0, 0.05, "upper modes overdamped")])
def test_simulate_modal_route_equals_the_dense_recursion(alpha, beta, label):
    n = 20
    s = _classical_chain(n, alpha, beta)
    zeta = s.modes().damping_ratios
    if "overdamped" in label:
        assert np.any(zeta > 1) and np.any(zeta < 1)
    rng = np.random.default_rng(7)
    u = rng.standard_normal((2, 5000))
    x0 = rng.standard_normal(2 * n) * 1e-3
    sys = s.ss(["displacement", "velocity", "acceleration"], dofs=[0, 7, n - 1])
    dense = discrete.simulate(sys, 1e-3, u, x0, method="dense", return_states=True)
    fast = discrete.simulate(sys, 1e-3, u, x0, method="modal", return_states=True)
    auto = discrete.simulate(sys, 1e-3, u, x0)
    for a, b in ((dense.outputs, fast.outputs), (dense.states, fast.states)):
        scale = np.abs(a).max(axis=1, keepdims=True)
        assert np.max(np.abs(a - b) / scale) < 1e-9
    np.testing.assert_array_equal(auto.outputs, fast.outputs)  # auto chose the modal route


def test_simulate_modal_route_is_refused_where_it_is_not_exact():
    n = 10
    s0 = _classical_chain(n, 0.5, 2e-4)
    C = np.array(s0.damping)
    C[0, 0] += 5.0  # a local damper: no longer classical
    local = MultiDofSystem(s0.mass, C, s0.stiffness, s0.input_matrix)
    with pytest.raises(ValueError, match=r"method='modal' needs a second-order model"):
        discrete.simulate(local, 1e-3, np.zeros((2, 10)), method="modal")
    free = MultiDofSystem(np.eye(2), np.zeros((2, 2)), [[1.0, -1.0], [-1.0, 1.0]])
    with pytest.raises(ValueError, match=r"method='modal' needs"):
        discrete.simulate(free, 1e-3, np.zeros((2, 10)), method="modal")
    # auto falls back to the dense recursion, which handles both
    r = discrete.simulate(local, 1e-3, np.ones((2, 50)))
    d = discrete.simulate(local, 1e-3, np.ones((2, 50)), method="dense")
    np.testing.assert_array_equal(r.outputs, d.outputs)
    with pytest.raises(ValueError, match=r"method must be 'auto', 'dense' or 'modal'; got 'fast'"):
        discrete.simulate(local, 1e-3, np.ones((2, 5)), method="fast")


@pytest.mark.parametrize("method", ["dense", "modal"])
def test_simulate_a_batch_in_one_pass_equals_the_records_one_by_one(method):
    s = _classical_chain(12, 0.5, 2e-4)
    sys = s.ss(["displacement", "acceleration"], dofs=[0, 11])
    rng = np.random.default_rng(5)
    R, N = 4, 700  # not a whole number of blocks
    u = rng.standard_normal((R, 2, N))
    x0 = rng.standard_normal((R, 24)) * 1e-3
    batch = discrete.simulate(sys, 1e-3, u, x0, method=method, return_states=True)
    assert batch.outputs.shape == (4, R, N) and batch.states.shape == (24, R, N)
    for r in range(R):
        one = discrete.simulate(sys, 1e-3, u[r], x0[r], method=method, return_states=True)
        scale = np.abs(one.outputs).max()
        np.testing.assert_allclose(batch.outputs[:, r], one.outputs, rtol=0, atol=1e-12 * scale)
        np.testing.assert_allclose(batch.states[:, r], one.states, rtol=0,
                                   atol=1e-12 * np.abs(one.states).max())
    shared = discrete.simulate(sys, 1e-3, u, x0[0], method=method)  # one x0 for all
    first = discrete.simulate(sys, 1e-3, u[0], x0[0], method=method)
    np.testing.assert_allclose(shared.outputs[:, 0], first.outputs, rtol=0,
                               atol=1e-12 * np.abs(first.outputs).max())


def test_simulate_leaves_the_blas_threads_alone():
    from threadpoolctl import threadpool_info

    before = [i["num_threads"] for i in threadpool_info()]
    s = _classical_chain(10, 0.5, 2e-4)
    discrete.simulate(s, 1e-3, np.ones((2, 300)))
    assert [i["num_threads"] for i in threadpool_info()] == before
    old = discrete.BLAS_THREADS
    try:
        discrete.BLAS_THREADS = None  # the opt-out
        r = discrete.simulate(s, 1e-3, np.ones((2, 300)))
    finally:
        discrete.BLAS_THREADS = old
    np.testing.assert_allclose(r.outputs, discrete.simulate(s, 1e-3, np.ones((2, 300))).outputs,
                               rtol=1e-13)



def test_systems_that_cannot_be_discretized_are_refused():
    import control as ct

    with pytest.raises(ValueError, match=r"system has no states \(a static gain\)"):
        discrete.zoh(ct.tf([2.0], [1.0]), 0.1)
    bad = ct.ss([[0.0, 1.0], [np.nan, -1.0]], [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]])
    with pytest.raises(ValueError, match=r"system must have finite matrices; its A holds nan"):
        discrete.simulate(bad, 0.1, np.ones(5))
    unstable = ct.ss([[5.0]], [[1.0]], [[1.0]], [[0.0]])
    with pytest.raises(ValueError, match=r"sampling_time 1000.0 s is too long for this system"):
        discrete.zoh(unstable, 1000.0)
