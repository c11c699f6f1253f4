r"""Zero-order-hold discretisation and fast discrete-time simulation.

With the input held constant over each sampling interval T, the state at the samples
obeys exactly

.. math:: \mathbf x[k+1] = \boldsymbol\Phi\mathbf x[k] + \boldsymbol\Gamma\mathbf u[k],\qquad
          \boldsymbol\Phi = e^{\mathbf AT},\quad
          \boldsymbol\Gamma = \Big(\int_0^T e^{\mathbf A\tau}d\tau\Big)\mathbf B,

which is Eq. 2.99b over one interval. For a second-order system :math:`\boldsymbol\Phi` is the
book's transition matrix at T (Eqs. 2.22 to 2.25) and
:math:`\boldsymbol\Gamma = [j_S(T), j_I(T)]^T` per unit of force per unit mass; for a first-order
system :math:`\Phi = e^{-aT}`, :math:`\Gamma = (1-e^{-aT})/a`. (The book treats the ZOH in its
Chapter 3, which is not in the seed text; the recursion above is the standard one and is
what ``control.sample_system(..., method="zoh")`` computes.)
"""

from __future__ import annotations

import contextlib
import math
from dataclasses import dataclass

import numpy as np
from scipy import linalg

from . import _validation as _v
from . import first_order, sdof
from ._result import Result
from .damping import fastest_rate
from .systems import FirstOrderSystem, MultiDofSystem, SecondOrderSystem

__all__ = [
    "zoh",
    "zoh_ss",
    "compare_c2d",
    "C2DComparison",
    "simulate",
    "suggest_sampling_time",
    "BLOCK_LENGTH",
    "BLAS_THREADS",
    "MODAL_MIN_DOF",
]

#: Steps per block of the lifted recursion in :func:`simulate`: the sequential part shrinks
#: by this factor, the matrix products grow with it.
BLOCK_LENGTH = 128

#: BLAS threads used by :func:`simulate` and :func:`zoh`. Their matrices are small to
#: medium, where OpenBLAS's worker threads cost more in wake-ups than they save (measured:
#: a 100-state simulation 1.0 to 3.6 times slower with two threads than with one, and far
#: more variable). ``None`` leaves the libraries' own setting alone.
BLAS_THREADS: int | None = 1

_controller = None


def _blas_threads():
    """A context limiting the BLAS threads to :data:`BLAS_THREADS` (or doing nothing)."""
    global _controller
    if BLAS_THREADS is None:
        return contextlib.nullcontext()
    if _controller is None:
        from threadpoolctl import ThreadpoolController

        _controller = ThreadpoolController()
    return _controller.limit(limits=BLAS_THREADS, user_api="blas")


def _sampling_time(value) -> float:
    return _v.scalar(value, "sampling_time", _v.positive)


def _continuous(system):
    """(A, B, C, D, labels) of a supported system, continuous time."""
    import control as ct

    if isinstance(system, (SecondOrderSystem, FirstOrderSystem, MultiDofSystem)):
        sys = system.ss()
    elif isinstance(system, ct.StateSpace):
        sys = system
    elif isinstance(system, ct.TransferFunction):
        sys = ct.ss(system)
    else:
        raise TypeError(
            "system must be a SecondOrderSystem, FirstOrderSystem, MultiDofSystem, "
            f"control.StateSpace or control.TransferFunction; got {type(system).__name__}")
    if sys.nstates == 0:
        raise ValueError("system has no states (a static gain): there is nothing to "
                         "discretize or simulate")
    if not sys.isctime(strict=True):
        raise ValueError(f"system must be continuous-time; got dt = {sys.dt!r}")
    for name in ("A", "B", "C", "D"):
        M = np.asarray(getattr(sys, name), dtype=float)
        if not np.all(np.isfinite(M)):
            raise ValueError(f"system must have finite matrices; its {name} holds "
                             f"{float(M[~np.isfinite(M)][0])!r}")
    return sys


def zoh(system, sampling_time):
    r"""Zero-order-hold matrices :math:`(\boldsymbol\Phi, \boldsymbol\Gamma)` of a system.

    Parameters
    ----------
    system : SecondOrderSystem, FirstOrderSystem, MultiDofSystem, StateSpace or TransferFunction
        Continuous-time system; the input is the one of its ``ss()`` (force for the
        mechanical systems).
    sampling_time : float
        Sampling interval T, > 0 [s]

    Returns
    -------
    tuple of numpy.ndarray
        :math:`\boldsymbol\Phi` (n x n) and :math:`\boldsymbol\Gamma` (n x m).

    Notes
    -----
    * ``SecondOrderSystem``: :math:`\boldsymbol\Phi` = :func:`mechlti.sdof.transition_matrix`
      at T and :math:`\boldsymbol\Gamma = [j_S(T), j_I(T)]^T/m` from the closed forms,
      accurate in every regime and through ζ = 1.
    * ``FirstOrderSystem``: :math:`\Phi = e^{-aT}`, :math:`\Gamma = b\,h_S(T)`.
    * Otherwise: the exponential of the augmented matrix,
      :math:`\exp([[\mathbf A, \mathbf B], [\mathbf 0, \mathbf 0]]T) =
      [[\boldsymbol\Phi, \boldsymbol\Gamma], [\mathbf 0, \mathbf 1]]` (:func:`scipy.linalg.expm`).

    Examples
    --------
    >>> from mechlti import SecondOrderSystem
    >>> phi, gamma = zoh(SecondOrderSystem(1.0, 2.0, 4.0), 1.0)
    >>> phi.round(10).tolist(), gamma.ravel().round(10).tolist()
    ([[0.150574365, 0.2096398148], [-0.8385592593, -0.2687052645]], [0.2123564087, 0.2096398148])
    """
    T = _sampling_time(sampling_time)
    if isinstance(system, SecondOrderSystem):
        wn, z, m = system.natural_frequency, system.damping_ratio, system.mass
        phi = sdof.transition_matrix(wn, z, T)  # Eqs. 2.22 to 2.25 at t = T
        gamma = np.array([[sdof.step_response(wn, z, T)], [sdof.impulse_response(wn, z, T)]]) / m
        return phi, gamma
    if isinstance(system, FirstOrderSystem):
        phi = np.array([[first_order.impulse_response(system.rate, T)]])
        gamma = np.array([[system.input_gain * first_order.step_response(system.rate, T)]])
        return phi, gamma
    sys = _continuous(system)
    A, B = np.asarray(sys.A, float), np.asarray(sys.B, float)
    n, m = B.shape
    # Gamma is linear in B: B enters divided by its largest entry (and Gamma is multiplied
    # back), so that a huge input gain (a tiny mass) does not swamp the exponential's scaling
    beta = float(np.max(np.abs(B))) if B.size else 0.0
    beta = beta if beta > 0.0 else 1.0
    aug = np.zeros((n + m, n + m))
    with np.errstate(over="ignore"):
        aug[:n, :n] = A * T
        aug[:n, n:] = (B / beta) * T
    if not np.all(np.isfinite(aug)):
        raise ValueError(f"sampling_time {T!r} s is too long for this system: A T or B T "
                         "overflows")
    scale = float(np.max(np.sum(np.abs(A), axis=0))) * T if A.size else 0.0
    if scale > 1e8:  # scaling and squaring errs by about 1e-16 ||A|| T on a mode that rings
        lam = np.linalg.eigvals(A)
        ringing = (np.abs(lam.imag) * T > 1e8) & (-lam.real * T < 745.0)
        if ringing.any():
            raise ValueError(f"sampling_time {T!r} s spans {float(np.max(np.abs(lam.imag)) * T):.3g} "
                             "radians of a mode that has not decayed: e^(A T) cannot be "
                             "computed to useful accuracy there; use a shorter sampling time")
    with _blas_threads(), np.errstate(over="ignore", invalid="ignore"):
        e = linalg.expm(aug)
    if not np.all(np.isfinite(e)):
        raise ValueError(f"sampling_time {T!r} s is too long for this system: e^(A T) "
                         "overflows")
    gamma = _v.representable("Gamma, the input matrix of the ZOH model", lambda: e[:n, n:] * beta,
                             "the system's input gain is too large for this sampling_time")
    return e[:n, :n], gamma


def zoh_ss(system, sampling_time, *, name: str | None = None):
    """The zero-order-hold discretisation as a python-control discrete-time system.

    Parameters
    ----------
    system : SecondOrderSystem, FirstOrderSystem, MultiDofSystem, StateSpace or TransferFunction
        Continuous-time system; outputs and signal names are those of its ``ss()``.
    sampling_time : float
        Sampling interval T, > 0 [s]
    name : str, optional
        Name of the python-control system.

    Returns
    -------
    control.StateSpace
        With ``dt = sampling_time``, :math:`\\boldsymbol\\Phi`, :math:`\\boldsymbol\\Gamma` from
        :func:`zoh` and the continuous system's C, D.
    """
    import control as ct

    phi, gamma = zoh(system, sampling_time)
    sys = _continuous(system)
    return ct.ss(phi, gamma, sys.C, sys.D, float(sampling_time), inputs=sys.input_labels,
                 outputs=sys.output_labels, states=sys.state_labels, name=name)


@dataclass(frozen=True, eq=False)
class C2DComparison(Result):
    """Largest differences between mechlti's ZOH matrices and python-control's and scipy's.

    ``*_abs`` is the largest absolute difference of the entries; ``*_rel`` the same divided
    by the largest entry of mechlti's matrix.
    """

    sampling_time: float
    phi_control_abs: float
    phi_control_rel: float
    gamma_control_abs: float
    gamma_control_rel: float
    phi_scipy_abs: float
    phi_scipy_rel: float
    gamma_scipy_abs: float
    gamma_scipy_rel: float

    _units = {"sampling_time": "s"}
    _labels = {"phi_control_abs": "Phi vs control.sample_system, abs",
               "phi_control_rel": "Phi vs control.sample_system, rel",
               "gamma_control_abs": "Gamma vs control.sample_system, abs",
               "gamma_control_rel": "Gamma vs control.sample_system, rel",
               "phi_scipy_abs": "Phi vs scipy.signal.cont2discrete, abs",
               "phi_scipy_rel": "Phi vs scipy.signal.cont2discrete, rel",
               "gamma_scipy_abs": "Gamma vs scipy.signal.cont2discrete, abs",
               "gamma_scipy_rel": "Gamma vs scipy.signal.cont2discrete, rel"}


def compare_c2d(system, sampling_time) -> C2DComparison:
    """Compare :func:`zoh` with :func:`control.sample_system` and ``scipy.signal.cont2discrete``.

    Parameters
    ----------
    system : SecondOrderSystem, FirstOrderSystem, MultiDofSystem, StateSpace or TransferFunction
        Continuous-time system.
    sampling_time : float
        Sampling interval, > 0 [s]

    Returns
    -------
    C2DComparison
        Printable as a table; ``to_dict()`` for the numbers.

    Examples
    --------
    >>> from mechlti import SecondOrderSystem
    >>> report = compare_c2d(SecondOrderSystem(1.0, 0.2, 4.0), 0.01)
    >>> report.phi_control_rel < 1e-13
    True
    """
    import control as ct

    T = _sampling_time(sampling_time)
    phi, gamma = zoh(system, T)
    sys = _continuous(system)
    d = ct.sample_system(sys, T, method="zoh")
    from scipy import signal  # heavy (about 0.5 s): only this comparison needs it

    ad, bd, *_ = signal.cont2discrete((sys.A, sys.B, sys.C, sys.D), T, method="zoh")

    def diff(a, b):
        err = float(np.max(np.abs(np.asarray(a) - np.asarray(b))))
        return err, err / max(float(np.max(np.abs(a))), np.finfo(float).tiny)

    return C2DComparison(T, *diff(phi, d.A), *diff(gamma, d.B), *diff(phi, ad), *diff(gamma, bd))


def suggest_sampling_time(system, *, samples_per_period: float = 20.0) -> float:
    r"""A sampling time that resolves the fastest dynamics of a system.

    Parameters
    ----------
    system : SecondOrderSystem, FirstOrderSystem, MultiDofSystem, StateSpace or TransferFunction
        Continuous-time system.
    samples_per_period : float, optional
        Samples per period of the fastest mode, > 1 [-]

    Returns
    -------
    float
        :math:`T = 2\pi/(N\,|\lambda|_{max})` [s], where :math:`|\lambda|_{max}` is the largest
        eigenvalue modulus of A: :math:`\omega_n` for an underdamped second-order system
        (whose damped period is :math:`2\pi/\omega_d \ge 2\pi/\omega_n`), the fast decay rate
        :math:`(\zeta+\sqrt{\zeta^2-1})\omega_n` when overdamped, a for a first-order one.

    Notes
    -----
    With a zero-order hold, the response at the samples is exact for inputs that are
    constant over each interval; for smooth inputs the hold itself errs by O(T) (the input
    lags half a sample), so the error falls linearly with T: see
    ``docs/discretization.md``.

    Examples
    --------
    >>> from mechlti import SecondOrderSystem
    >>> round(suggest_sampling_time(SecondOrderSystem(1.0, 0.1, 4.0 * 3.141592653589793**2)), 6)
    0.05
    """
    n = _v.scalar(samples_per_period, "samples_per_period", _v.positive)
    if not n > 1:
        raise ValueError(f"samples_per_period must be > 1; got {n!r}")
    if isinstance(system, SecondOrderSystem):
        fastest = fastest_rate(system.natural_frequency, system.damping_ratio)
    else:
        A = np.asarray(_continuous(system).A, float)
        fastest = float(np.max(np.abs(np.linalg.eigvals(A)))) if A.size else 0.0
    if fastest == 0.0:
        raise ValueError("system has no dynamics to resolve (all eigenvalues are 0); "
                         "choose the sampling time from the input instead")
    return 2.0 * math.pi / (n * fastest)


# ----------------------------------------------------------------------------------------
# simulation
# ----------------------------------------------------------------------------------------


def _flush(a: np.ndarray) -> np.ndarray:
    """Set subnormal entries to zero, in place: products of matrices full of them run 10
    to 15 times slower, and they are below any accuracy the recursion has."""
    a[np.abs(a) < np.finfo(float).tiny] = 0.0
    return a


def _blocks(u, L):
    """Records (R, m, N) as the lifted recursion's input matrix: rows (sample j of the block,
    input), columns (block b, record r); and the zero-padded records (R, m, nb L)."""
    R, m, N = u.shape
    nb = -(-N // L)
    ub = np.zeros((R, m, nb * L))
    ub[:, :, :N] = u
    U = ub.reshape(R, m, nb, L).transpose(3, 1, 2, 0).reshape(L * m, nb * R)
    return U, ub, nb


def _unblock(Y, L, q, R):
    """The lifted products Y (rows: sample j, signal; columns: block, record) as
    (record, signal, block, sample j)."""
    return Y.reshape(L, q, Y.shape[1] // R, R).transpose(3, 1, 2, 0)


def _block_toeplitz(markov, D):
    """The (L q, L m) map from a block's inputs to its forced outputs: block (i, j) is the
    Markov parameter ``markov[i - 1 - j]`` below the diagonal, D on it, zero above."""
    L, q, m = markov.shape
    lag = np.subtract.outer(np.arange(L), np.arange(L)) - 1  # i - 1 - j
    T4 = np.zeros((L, L, q, m))
    below = lag >= 0
    T4[below] = markov[lag[below]]
    T4[np.arange(L), np.arange(L)] = D
    return T4.transpose(0, 2, 1, 3).reshape(L * q, L * m)


def _blocked_outputs(free, states, T, U, L, q, R):
    """y over every block, ``Re(free @ states_b) + T @ U_b``, in chunks whose temporaries
    stay near 32 MB; (record, signal, block * L)."""
    nb = states.shape[1] // R
    out = np.empty((R, q, nb * L))
    view = out.reshape(R, q, nb, L)
    chunk = max(1, 2**22 // (L * q * R))  # blocks per chunk
    for b0 in range(0, nb, chunk):
        b1 = min(nb, b0 + chunk)
        Y = (free @ states[:, b0 * R:b1 * R]).real + T @ U[:, b0 * R:b1 * R]
        view[:, :, b0:b1, :] = _unblock(Y, L, q, R)
    return out


def _lifted(phi, gamma, C, D, u, x0, return_states, block=BLOCK_LENGTH, phi_block=None):
    """The dense recursion, lifted to blocks of L steps so that it runs as matrix products.

    Over a block starting at sample k0 with state x_b,
    ``x[k0 + j] = Phi^j x_b + sum_{i<j} Phi^(j-1-i) Gamma u[k0 + i]``: the outputs of all
    blocks are ``O @ X_starts + T @ U_blocks`` (O stacks C Phi^j, T is the block-Toeplitz
    matrix of the Markov parameters C Phi^l Gamma, plus D), and the block starts obey
    ``x_(b+1) = Phi^L x_b + R u_b`` with R = [Phi^(L-1) Gamma ... Gamma]: N/L small steps
    instead of N. The arithmetic is that of the dense recursion, regrouped; it needs no
    eigen-decomposition, so it holds for defective and ill-conditioned Phi alike.

    Set-up: Phi^j Gamma and C Phi^j come from L matrix-vector steps (no n x n products);
    Phi^L is ``phi_block`` when the caller has it (the ZOH transition matrix over L T,
    from the closed forms or one matrix exponential), else products by squaring;
    subnormal entries are flushed. ``u`` is (R, m, N), R records run together (their
    blocks are extra columns of the same products) from x0 (R, n). The states, when asked
    for, are the one record formed (all blocks advanced together, L products of Phi with
    the block states), and the outputs are C x + D u from them.
    """
    n, m = gamma.shape
    R, _, N = u.shape
    L = max(1, min(block, N))
    U, ub, nb = _blocks(u, L)
    phi = _flush(np.array(phi, dtype=float))
    pg = [np.asarray(gamma, dtype=float)]  # Phi^l Gamma, l = 0 .. L-1
    for _ in range(L - 1):
        pg.append(_flush(phi @ pg[-1]))
    drive = (np.hstack(pg[::-1]) @ U).reshape(n, nb, R)  # R u_b for every block and record
    if phi_block is None or L != block:
        phiL, sq, e = np.eye(n), phi, L
        while e:  # Phi^L by repeated squaring
            if e & 1:
                phiL = _flush(phiL @ sq)
            e >>= 1
            if e:
                sq = _flush(sq @ sq)
    else:
        phiL = _flush(np.array(phi_block, dtype=float))
    X = np.empty((n, nb, R))
    xb = np.asarray(x0, dtype=float).T.copy()  # (n, R)
    for b in range(nb):  # N / L sequential steps
        X[:, b] = xb
        if R == 1:
            xb = np.einsum("ij,jk->ik", phiL, xb) + drive[:, b]  # no BLAS thread wake-ups
        else:
            xb = phiL @ xb + drive[:, b]
    if return_states:
        x = np.empty((R, n, nb * L))
        view = x.reshape(R, n, nb, L)
        xs = X.reshape(n, nb * R).copy()
        for j in range(L):  # every block of every record advanced one step, together
            view[:, :, :, j] = xs.reshape(n, nb, R).transpose(2, 0, 1)
            inp = ub[:, :, j::L].transpose(1, 2, 0).reshape(m, nb * R)
            xs = phi @ xs + gamma @ inp
        x = x[:, :, :N]
        return np.einsum("qn,rnk->rqk", C, x) + np.einsum("qm,rmk->rqk", D, u), x
    q = C.shape[0]
    rows = [np.asarray(C, dtype=float)]  # C Phi^j, j = 0 .. L - 1
    for _ in range(L - 1):
        rows.append(rows[-1] @ phi)
    stack = np.vstack(rows)
    markov = np.stack([r @ gamma for r in rows])  # (L, q, m): C Phi^l Gamma
    T = _block_toeplitz(markov, D)
    out = _blocked_outputs(stack, X.reshape(n, nb * R), T, U, L, q, R)
    return out[:, :, :N], None


def _modal_plan(A, B):
    """Modes of a second-order state-space model, or None where the modal route is unsafe.

    The model must have the structure of :meth:`mechlti.MultiDofSystem.ss`,
    A = [[0, 1], [-K~, -C~]] and B = [[0], [B~]], with K~ = M^-1 K diagonalisable with
    positive eigenvalues, C~ diagonal in the same eigenvectors (classical damping), and no
    mode within 1e-6 of critical damping (where the 2 x 2 blocks become defective).
    """
    from scipy import linalg

    N2 = A.shape[0]
    if N2 < 2 or N2 % 2:
        return None
    n = N2 // 2
    if np.any(A[:n, :n]) or not np.array_equal(A[:n, n:], np.eye(n)) or np.any(B[:n]):
        return None
    Kt, Ct = -A[n:, :n], -A[n:, n:]
    scale_k = max(float(np.max(np.abs(Kt))), np.finfo(float).tiny)
    if np.max(np.abs(Kt - Kt.T)) <= 1e-14 * scale_k:  # M a multiple of 1: symmetric K~
        lam, Psi = linalg.eigh(0.5 * (Kt + Kt.T))  # orthonormal: Psi^-1 = Psi^T
        Pinv = Psi.T
        if np.any(lam <= 0):
            return None  # rigid-body or unstable modes: the dense recursion
    else:
        lam, Psi = linalg.eig(Kt)
        if np.any(np.abs(lam.imag) > 1e-10 * np.abs(lam)) or np.any(np.abs(Psi.imag) > 1e-10):
            return None
        lam, Psi = lam.real, Psi.real
        if np.any(lam <= 0):
            return None
        try:
            Pinv = np.linalg.solve(Psi, np.eye(n))
        except np.linalg.LinAlgError:
            return None
        if np.max(np.abs((Psi * lam) @ Pinv - Kt)) > 1e-11 * scale_k:
            return None  # eigenvectors too ill-conditioned to trust
    Cm = Pinv @ Ct @ Psi
    c = np.diag(Cm).copy()
    off = np.abs(Cm - np.diag(c))
    cscale = max(float(np.max(np.abs(Ct))), np.finfo(float).tiny)
    if np.max(off) > 1e-10 * cscale:
        return None
    w = np.sqrt(lam)
    zeta = c / (2.0 * w)
    if np.any(zeta < 0) or np.any(np.abs(zeta - 1.0) <= 1e-6):
        return None
    return w, zeta, Psi, Pinv


def _modal_poles(plan, T):
    """The diagonal complex form of the modal ZOH recursion.

    Each mode's 2 x 2 block has eigenvalues l1, l2 and eigenvectors [1, l]; in
    w = V^-1 [eta, eta'] it is diagonal, w_(k+1) = e^(l T) w_k + g p_k with g = V^-1 Gamma,
    Gamma the block's ZOH input vector (its unit step and impulse responses at T). An
    underdamped mode keeps one pole of its conjugate pair (its second coordinate is the
    conjugate of the first), an overdamped one both (real). Returns, per pole r, the mode
    j(r), l_r, mu_r = e^(l_r T), g_r, the weight e_r with eta_j = Re(sum e_r w_r) and
    eta'_j = Re(sum e_r l_r w_r), and the map from (eta0, eta'0) to w_r(0).
    """
    w, zeta, _, _ = plan
    g_step = np.asarray(sdof.step_response(w, zeta, T))  # per unit modal force
    g_imp = np.asarray(sdof.impulse_response(w, zeta, T))
    under = zeta < 1.0
    wu, zu = w[under], zeta[under]
    l_under = -zu * wu + 1j * wu * np.sqrt((1.0 - zu) * (1.0 + zu))
    wo, zo = w[~under], zeta[~under]
    fast = (zo + np.sqrt(zo - 1.0) * np.sqrt(zo + 1.0)) * wo
    idx = np.arange(w.size)
    # poles: one per underdamped mode (its pair's conjugate is implied), two per overdamped
    mode = np.concatenate([idx[under], idx[~under], idx[~under]])
    lam = np.concatenate([l_under, -wo * wo / fast + 0j, -fast + 0j])
    other = np.concatenate([np.conj(l_under), -fast + 0j, -wo * wo / fast + 0j])
    sign = np.concatenate([np.ones(under.sum()), np.ones((~under).sum()),
                           -np.ones((~under).sum())])
    first = np.concatenate([l_under, -wo * wo / fast + 0j, -wo * wo / fast + 0j])
    second = np.concatenate([np.conj(l_under), -fast + 0j, -fast + 0j])
    den = second - first
    gain = sign * (other * g_step[mode] - g_imp[mode]) / den
    weight = np.where(np.isin(np.arange(mode.size), np.arange(under.sum())), 2.0, 1.0)
    a_eta = sign * other / den  # w_r(0) = a_eta eta0 + a_etad eta'0
    a_etad = -sign / den
    return mode, lam, np.exp(lam * T), gain, weight, a_eta, a_etad


def _modal_simulation(plan, B, C, D, T, u, x0, return_states, block=BLOCK_LENGTH):
    """Outputs (and states) of the modal ZOH recursion, for records u (R, m, N).

    In the diagonal complex coordinates of :func:`_modal_poles` the model is
    w_(k+1) = diag(mu) w_k + G u_k, y_k = Re(Cw w_k) + D u_k. Its outputs are computed by the
    lifted recursion of :func:`_lifted`, specialised to a diagonal transition matrix: the
    powers mu^i are e^(l i T) (exact, no matrix products), the Markov parameters
    Re(Cw diag(mu^l) G) cost O(poles) each, and the block starts obey a diagonal
    recursion. The states, when asked for, come from one first-order filter per pole
    and record (scipy.signal.lfilter).
    """
    w, zeta, Psi, Pinv = plan
    n = w.size
    R, m, N = u.shape
    mode, lam, mu, g, e, a_eta, a_etad = _modal_poles(plan, T)
    beta = Pinv @ B[n:]  # modal force per unit input, (modes, m)
    G = g[:, None] * beta[mode]  # (poles, m)
    Cq, Cv = C[:, :n] @ Psi, C[:, n:] @ Psi
    Cw = e * (Cq[:, mode] + lam * Cv[:, mode])  # (q, poles)
    eta0, etad0 = x0[:, :n] @ Pinv.T, x0[:, n:] @ Pinv.T  # (R, modes)
    w0 = a_eta * eta0[:, mode] + a_etad * etad0[:, mode]  # (R, poles)
    q = C.shape[0]
    L = max(1, min(block, N))
    U, ub, nb = _blocks(u, L)
    powers = np.exp(np.outer(np.arange(L + 1), lam * T))  # (L + 1, poles): mu^i
    # block starts: W_(b+1) = mu^L W_b + sum_j mu^(L-1-j) G u[bL + j]
    Rm = (powers[L - 1::-1][:, :, None] * G[None]).transpose(1, 0, 2).reshape(-1, L * m)
    drive = (Rm @ U).reshape(lam.size, nb, R)
    W = np.empty((lam.size, nb, R), dtype=complex)
    wb = w0.T.astype(complex)  # (poles, R)
    muL = powers[L][:, None]
    for b in range(nb):
        W[:, b] = wb
        wb = muL * wb + drive[:, b]
    # outputs in block b at sample i: Re(Cw mu^i W_b) + sum_{j<i} Re(h_(i-1-j)) u_j + D u_i
    S = (powers[:L, None, :] * Cw[None]).reshape(L * q, -1)  # (L q, poles)
    markov = np.einsum("qr,lr,rm->lqm", Cw, powers[:L], G).real  # Re(Cw mu^l G)
    Tm = _block_toeplitz(markov, D)
    y = _blocked_outputs(S, W.reshape(lam.size, nb * R), Tm, U, L, q, R)[:, :, :N]
    if not return_states:
        return y, None
    from scipy import signal

    x = np.empty((R, 2 * n, N))
    for rec in range(R):
        eta = np.zeros((n, N))
        etad = np.zeros((n, N))
        p = beta @ u[rec]
        for r in range(lam.size):
            start = w0[rec, r]
            flt = signal.lfilter([1.0], [1.0, -mu[r]], g[r] * p[mode[r]],
                                 zi=np.array([mu[r] * start]))[0]
            traj = np.concatenate([[start], flt[:-1]])
            eta[mode[r]] += (e[r] * traj).real
            etad[mode[r]] += (e[r] * lam[r] * traj).real
        x[rec] = np.vstack([Psi @ eta, Psi @ etad])
    return y, x


#: Smallest number of degrees of freedom for which ``method="auto"`` takes the modal route.
MODAL_MIN_DOF = 8


def _simulate(system, sys, T, ua, x0a, C, D, N, n, method, return_states):
    """The route choice and the recursion of :func:`simulate` (inputs validated)."""
    plan = None
    if method == "modal" or (method == "auto" and n >= 2 * MODAL_MIN_DOF):
        plan = _modal_plan(np.asarray(sys.A, float), np.asarray(sys.B, float))
        if plan is None and method == "modal":
            raise ValueError("method='modal' needs a second-order model (MultiDofSystem.ss) with "
                             "classical damping, positive natural frequencies and no mode "
                             "within 1e-6 of critical damping; use method='dense'")
    if plan is not None:
        def run():
            return _modal_simulation(plan, np.asarray(sys.B, float), C, D, T, ua, x0a,
                                     return_states)
    else:
        phi, gamma = zoh(system, T)
        phi_block = zoh(system, T * BLOCK_LENGTH)[0] if N >= BLOCK_LENGTH else None

        def run():
            return _lifted(phi, gamma, C, D, ua, x0a, return_states, phi_block=phi_block)
    return _v.representable("the response", run,
                            "scale u (or x0) down, or the system's gains")


def simulate(system, sampling_time, u, x0=None, *, return_states: bool = False,
             method: str = "auto"):
    r"""Discrete-time response to a sampled input held constant over each interval (ZOH).

    Parameters
    ----------
    system : SecondOrderSystem, FirstOrderSystem, MultiDofSystem, StateSpace or TransferFunction
        Continuous-time system; outputs and signal names are those of its ``ss()``.
    sampling_time : float
        Sampling interval T, > 0 [s]
    u : array_like
        Input samples: shape (N,) for one input, (m, N) for m inputs (python-control's
        convention), or (R, m, N) for a batch of R records run in one pass (they share
        the set-up, and their blocks are columns of the same matrix products). Sample k
        is held on :math:`[kT, (k+1)T)` [unit of the input]
    x0 : array_like, optional
        Initial state, zeros by default; (R, n) gives each record of a batch its own
        [unit of the state]
    return_states : bool, optional
        Also return the states (n x N numbers; off by default because a large system over a
        long horizon makes many).
    method : {"auto", "dense", "modal"}, optional
        ``"dense"``: the lifted recursion below, for any system; ``"modal"``: mode by mode,
        for the second-order models of :meth:`mechlti.MultiDofSystem.ss` with classical
        damping, positive natural frequencies and no mode within 1e-6 of critical damping
        (O(n) work per step instead of O(n²)); ``"auto"``: modal where it applies and the
        system has at least :data:`MODAL_MIN_DOF` degrees of freedom, dense otherwise.

    Returns
    -------
    control.TimeResponseData
        ``time`` :math:`kT`, ``outputs`` :math:`\mathbf C\mathbf x[k] + \mathbf D\mathbf u[k]`,
        ``inputs``, and ``states`` when asked for (otherwise an empty, 0 x N, record); for
        a batch, python-control's multi-trace layout (signals, records, samples).

    Notes
    -----
    Exact at the samples for piecewise-constant inputs. The recursion
    :math:`\mathbf x[k+1] = \boldsymbol\Phi\mathbf x[k] + \boldsymbol\Gamma\mathbf u[k]` is
    not run as a Python loop over samples: it is lifted to blocks of
    :data:`BLOCK_LENGTH` steps, within which states and outputs are matrix products of
    the powers :math:`\boldsymbol\Phi^j` and the Markov parameters
    :math:`\mathbf C\boldsymbol\Phi^l\boldsymbol\Gamma` with the block's inputs, leaving a
    sequential recursion over the block starts only. It is the dense recursion regrouped
    (agreement to rounding, about 1e-13 relative), for any :math:`\boldsymbol\Phi`: no
    eigen-decomposition, so nothing to fall back from when :math:`\boldsymbol\Phi` is
    defective. See ``docs/discretization.md`` for why this beat a modal decomposition of a
    general :math:`\boldsymbol\Phi`. For a classically damped n-dof structure the modes are
    real and decoupled, and the modal route runs each mode's exact 2 x 2 ZOH recursion as a
    complex first-order filter (the angle of the discrete pole computed from
    :math:`e^{\lambda T}` directly, so it does not drift); it agrees with the dense
    recursion to about 1e-13 relative.

    Examples
    --------
    A constant input gives the step response at the samples:

    >>> import numpy as np
    >>> from mechlti import SecondOrderSystem
    >>> s = SecondOrderSystem(1.0, 0.4, 4.0)
    >>> r = simulate(s, 0.1, np.ones(31))
    >>> bool(np.allclose(r.outputs, s.step_response(r.time), rtol=1e-12, atol=1e-15))
    True
    """
    import control as ct

    T = _sampling_time(sampling_time)
    sys = _continuous(system)
    n, m = sys.nstates, sys.ninputs
    ua = _v.real(u, "u")
    batch = ua.ndim == 3
    if ua.ndim == 1 and m == 1:
        ua = ua[np.newaxis, :]
    if ua.ndim == 2:
        ua = ua[np.newaxis]
    if ua.ndim != 3 or ua.shape[1] != m:
        raise ValueError(f"u must have shape (N,) for one input, ({m}, N) for {m} inputs, or "
                         f"(records, {m}, N) for a batch; got shape {np.shape(u)}")
    R, _, N = ua.shape
    if N < 1 or R < 1:
        raise ValueError(f"u must hold at least one sample of one record; got shape "
                         f"{np.shape(u)}")
    if x0 is None:
        x0a = np.zeros((R, n))
    else:
        x0a = _v.real(x0, "x0")
        if x0a.shape == (n,) or x0a.size == n:
            x0a = np.broadcast_to(x0a.reshape(n), (R, n))
        elif x0a.shape != (R, n):
            raise ValueError(f"x0 must hold {n} states (or ({R}, {n}) for a batch of {R} "
                             f"records); got shape {x0a.shape}")
    C, D = np.asarray(sys.C, float), np.asarray(sys.D, float)
    if method not in ("auto", "dense", "modal"):
        raise ValueError(f"method must be 'auto', 'dense' or 'modal'; got {method!r}")
    with _blas_threads():
        y, x = _simulate(system, sys, T, ua, x0a, C, D, N, n, method, return_states)
    labels = {"state_labels": sys.state_labels if return_states else []}
    common = dict(output_labels=sys.output_labels, input_labels=sys.input_labels,
                  sysname=sys.name, return_x=return_states,
                  title=f"ZOH simulation of {sys.name}, T = {T:g} s", **labels)
    if batch:  # python-control's traces: (signals, records, samples)
        xs = x.transpose(1, 0, 2) if return_states else np.empty((0, R, N))
        return ct.TimeResponseData(np.arange(N) * T, y.transpose(1, 0, 2), xs,
                                   ua.transpose(1, 0, 2), multi_trace=True, **common)
    x = x[0] if return_states else np.empty((0, N))  # python-control needs an array
    return ct.TimeResponseData(np.arange(N) * T, y[0], x, ua[0],
                               issiso=(sys.ninputs == 1 and sys.noutputs == 1), **common)
