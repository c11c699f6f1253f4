r"""Modal analysis of n-dof systems: normal and complex modes, damping models, FRF matrices.

The undamped modes solve the symmetric generalized eigenproblem
:math:`\mathbf K\boldsymbol\phi = \omega^2\mathbf M\boldsymbol\phi` (:func:`scipy.linalg.eigh` on
the pair: M is factored, never inverted), mass-normalised so that
:math:`\boldsymbol\Phi^T\mathbf M\boldsymbol\Phi = \mathbf 1` and
:math:`\boldsymbol\Phi^T\mathbf K\boldsymbol\Phi = \mathrm{diag}(\omega^2)`. A damping matrix
that the modes diagonalise (classical damping: Rayleigh damping, modal damping) leaves n
uncoupled single-dof systems :math:`\ddot\eta_j + 2\zeta_j\omega_j\dot\eta_j + \omega_j^2\eta_j
= \boldsymbol\phi_j^T\mathbf E\mathbf u`, whose responses are the closed forms of
:mod:`mechlti.sdof`; any other damping is treated in the state space (complex modes, the
direct FRF). The book treats n-dof systems after Chapter 2; the mathematics here is the
standard one of structural dynamics.

The functions take the matrices, or a :class:`mechlti.MultiDofSystem`, whose methods
(``modes``, ``complex_modes``, ``frf``, ``modal_ss``) call them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from . import _validation as _v
from . import first_order, sdof
from ._result import Result

__all__ = [
    "NormalModes",
    "ComplexModes",
    "normal_modes",
    "complex_modes",
    "rayleigh_coefficients",
    "rayleigh_damping",
    "modal_damping",
    "mac",
    "frf_matrix",
    "modal_free_response",
    "modal_impulse_response",
    "modal_step_response",
    "modal_harmonic_response",
    "FRFKind",
    "Normalization",
    "CLASSICAL_TOLERANCE",
]

#: What an FRF relates: displacement (receptance), velocity (mobility) or acceleration
#: (accelerance) per unit force.
FRFKind = Literal["receptance", "mobility", "accelerance"]
#: How mode shapes are scaled: unit modal mass, unit largest entry, or unit norm.
Normalization = Literal["mass", "max", "unit"]

_KIND_POWER = {"receptance": 0, "mobility": 1, "accelerance": 2}
# |omega^2| below this many rounding units of the largest |omega^2| is a rigid-body mode
_RIGID_ULPS = 64
#: Off-diagonal entries of Φᵀ C Φ up to this fraction of the diagonal count as classical
#: damping (``NormalModes.classically_damped``).
CLASSICAL_TOLERANCE = 1e-9


# ----------------------------------------------------------------------------------------
# normal modes
# ----------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class NormalModes(Result):
    r"""Undamped modes of :math:`\mathbf M\ddot{\mathbf q} + \mathbf C\dot{\mathbf q} +
    \mathbf K\mathbf q = \mathbf E\mathbf u`, ascending by :math:`\omega^2`.

    Attributes
    ----------
    natural_frequencies : numpy.ndarray
        :math:`\sqrt{|\omega_j^2|}`: the natural frequency of an elastic mode, exactly 0 for
        a rigid-body mode, and the divergence rate (the mode grows as :math:`e^{\sigma t}`)
        of an unstable one, which a stiffness with a negative eigenvalue has [rad/s]
    eigenvalues : numpy.ndarray
        :math:`\omega_j^2`, signed: negative for an unstable mode, exactly 0 for a
        rigid-body mode [rad²/s²]
    kinds : tuple of str
        ``"elastic"``, ``"rigid-body"`` or ``"unstable"`` for each mode.
    shapes : numpy.ndarray
        n x n, column j the shape of mode j, scaled by ``normalization`` and signed so that
        its component of largest magnitude (the first such) is positive [-]
    modal_masses : numpy.ndarray
        :math:`\boldsymbol\phi_j^T\mathbf M\boldsymbol\phi_j` (1 when mass-normalised) [kg]
    modal_stiffnesses : numpy.ndarray
        :math:`\boldsymbol\phi_j^T\mathbf K\boldsymbol\phi_j` [N/m]
    modal_dampings : numpy.ndarray
        :math:`\boldsymbol\phi_j^T\mathbf C\boldsymbol\phi_j` [N·s/m]
    damping_ratios : numpy.ndarray
        :math:`c_j/(2\sqrt{k_jm_j})` of the elastic modes, ``nan`` for rigid-body and
        unstable modes (no damping ratio is defined). Exact when ``classically_damped``;
        otherwise the diagonal approximation, and :func:`complex_modes` gives the exact
        ones [-]
    classically_damped : bool
        Whether :math:`\boldsymbol\Phi^T\mathbf C\boldsymbol\Phi` is diagonal:
        ``nonproportionality`` <= :data:`CLASSICAL_TOLERANCE`.
    nonproportionality : float
        :math:`\max_{i\ne j}|c_{ij}|/\sqrt{c_{ii}c_{jj}}` of the modal damping matrix (its
        largest normalised coupling; 0 for classical damping, ``inf`` when an undamped
        mode is coupled) [-]
    normalization : str
        ``"mass"``, ``"max"`` or ``"unit"``.
    mass : numpy.ndarray
        The mass matrix, for the participation factors [kg]
    """

    natural_frequencies: np.ndarray
    eigenvalues: np.ndarray
    kinds: tuple
    shapes: np.ndarray
    modal_masses: np.ndarray
    modal_stiffnesses: np.ndarray
    modal_dampings: np.ndarray
    damping_ratios: np.ndarray
    classically_damped: bool
    nonproportionality: float
    normalization: str
    mass: np.ndarray

    _units = {"natural_frequencies": "rad/s", "modal_masses": "kg"}
    _columns = ("natural_frequencies", "kinds", "damping_ratios", "modal_masses")
    _hidden = ("eigenvalues", "shapes", "modal_stiffnesses", "modal_dampings", "mass")

    @property
    def n_modes(self) -> int:
        """Number of modes."""
        return int(self.eigenvalues.size)

    def _influence(self, influence) -> np.ndarray:
        n = self.mass.shape[0]
        r = _v.real(influence, "influence")
        if r.shape != (n,):
            raise ValueError(f"influence must be a vector of {n} entries (one per degree of "
                             f"freedom); got shape {r.shape}")
        return r

    def participation_factors(self, influence) -> np.ndarray:
        r"""Modal participation factors :math:`\Gamma_j = \boldsymbol\phi_j^T\mathbf M
        \boldsymbol\iota/m_j` for a base motion along the influence vector ι.

        Parameters
        ----------
        influence : array_like
            The displacement of each coordinate per unit base displacement, n entries
            (ones for a chain shaken along its axis) [-]

        Returns
        -------
        numpy.ndarray
            One factor per mode [-]
        """
        r = self._influence(influence)
        return (self.shapes.T @ (self.mass @ r)) / self.modal_masses

    def effective_masses(self, influence) -> np.ndarray:
        r"""Effective modal masses :math:`\Gamma_j^2 m_j = (\boldsymbol\phi_j^T\mathbf M
        \boldsymbol\iota)^2/m_j`; over all modes they sum to :math:`\boldsymbol\iota^T\mathbf M
        \boldsymbol\iota`, the total mass along a rigid-body direction.

        Parameters
        ----------
        influence : array_like
            As in :meth:`participation_factors` [-]

        Returns
        -------
        numpy.ndarray
            One mass per mode [kg]
        """
        r = self._influence(influence)
        return (self.shapes.T @ (self.mass @ r)) ** 2 / self.modal_masses


def _square(value, name, n=None):
    """A finite square matrix (the symmetric checks are MultiDofSystem's)."""
    a = _v.real(value, name)
    if a.ndim != 2 or a.shape[0] != a.shape[1] or (n is not None and a.shape[0] != n):
        want = "square" if n is None else f"{n} x {n}"
        raise ValueError(f"{name} must be a {want} matrix; got shape {a.shape}")
    return a


def _sign_convention(shapes: np.ndarray) -> np.ndarray:
    """Make the largest-magnitude component of each column positive (the first such)."""
    idx = np.argmax(np.abs(shapes), axis=0)
    signs = np.sign(shapes[idx, np.arange(shapes.shape[1])])
    signs[signs == 0] = 1.0
    return shapes * signs


def _eigenproblem(M, K):
    """Eigenvalues ω² (ascending) and M-orthonormal vectors of K φ = ω² M φ.

    eigh of K and M each divided by its largest entry, so that neither the problem nor the
    eigenvalues overflow on the way: ω² = (kK/kM) λ' and φ = φ'/√kM. Eigenvalues outside
    the float64 range are refused, naming stiffness and mass.
    """
    from scipy import linalg

    kM, kK, ratio = _scales(M, K)
    try:
        lam, phi = linalg.eigh(K / kK if kK > 0.0 else K, M / kM)
    except np.linalg.LinAlgError:
        raise ValueError("mass must be positive definite (its Cholesky factorisation failed)"
                         ) from None
    with np.errstate(over="ignore", under="ignore"):
        lam = lam * ratio
    if not np.all(np.isfinite(lam)):
        raise ValueError(f"stiffness and mass put the eigenvalues omega^2 past the float64 "
                         f"range (largest entries {kK!r} and {kM!r})")
    return lam, phi / np.sqrt(kM)


def _scales(M, K):
    """Largest entries kM, kK of M and K and their ratio; refuses a ratio (the scale of
    ω²) outside the float64 range, naming stiffness and mass."""
    kM = float(np.max(np.abs(M)))
    kK = float(np.max(np.abs(K)))
    if kM == 0.0:
        raise ValueError("mass must be positive definite; got a zero matrix")
    with np.errstate(over="ignore", under="ignore"):
        ratio = kK / kM
    if kK > 0.0 and not np.finfo(float).tiny <= ratio < np.inf:
        raise ValueError(f"stiffness/mass ratio {kK!r}/{kM!r} puts the eigenvalues omega^2 "
                         f"outside the float64 range (about 2.2e-308 to 1.8e308)")
    return kM, kK, ratio


def normal_modes(mass, stiffness, damping=None, *, normalization: Normalization = "mass"
                 ) -> NormalModes:
    r"""Undamped natural frequencies and mode shapes of the pair (K, M).

    Parameters
    ----------
    mass : array_like
        Mass matrix, symmetric positive definite [kg]
    stiffness : array_like
        Stiffness matrix, symmetric; semidefinite for rigid-body modes, indefinite for
        unstable ones [N/m]
    damping : array_like, optional
        Damping matrix, symmetric, for the modal damping ratios; zero by default [N·s/m]
    normalization : {"mass", "max", "unit"}, optional
        Scale of the shapes: modal mass 1 (the default), largest component 1, or unit
        Euclidean norm.

    Returns
    -------
    NormalModes

    Notes
    -----
    ``scipy.linalg.eigh(K, M)`` returns M-orthonormal eigenvectors, also for repeated
    eigenvalues (an M-orthonormal basis of each eigenspace). An eigenvalue within
    64 n rounding units of the largest :math:`|\omega^2|` is a rigid-body mode and is set
    to exactly 0.

    Examples
    --------
    Three equal masses between four equal springs, fixed at both ends:
    :math:`\omega_j = 2\sqrt{k/m}\sin(j\pi/8)`.

    >>> import numpy as np
    >>> K = 100.0 * (2 * np.eye(3) - np.eye(3, k=1) - np.eye(3, k=-1))
    >>> modes = normal_modes(np.eye(3), K)
    >>> modes.natural_frequencies.round(6).tolist()
    [7.653669, 14.142136, 18.477591]
    """

    if normalization not in ("mass", "max", "unit"):
        raise ValueError(f"normalization must be 'mass', 'max' or 'unit'; got {normalization!r}")
    M = _square(mass, "mass")
    n = M.shape[0]
    K = _square(stiffness, "stiffness", n)
    C = np.zeros((n, n)) if damping is None else _square(damping, "damping", n)
    lam, phi = _eigenproblem(M, K)
    scale = float(np.max(np.abs(lam))) if lam.size else 0.0
    rigid = np.abs(lam) <= _RIGID_ULPS * max(n, 1) * np.finfo(float).eps * scale
    lam = np.where(rigid, 0.0, lam)
    if scale == 0.0:
        rigid[:] = True
    kinds = tuple("rigid-body" if r else ("unstable" if x < 0 else "elastic")
                  for r, x in zip(rigid, lam, strict=True))
    phi = _sign_convention(phi)
    if normalization == "max":
        phi = phi / np.max(np.abs(phi), axis=0)
    elif normalization == "unit":
        phi = phi / np.linalg.norm(phi, axis=0)
    m_modal = np.einsum("ij,ik,kj->j", phi, M, phi)
    k_modal = lam * m_modal  # exact zero for rigid modes; phi^T K phi to rounding otherwise
    Cm = phi.T @ C @ phi
    c_modal = np.diag(Cm).copy()
    off = Cm - np.diag(c_modal)
    with np.errstate(divide="ignore", invalid="ignore"):
        root = np.sqrt(np.abs(c_modal))  # the product of two modal dampings may overflow
        coupling = np.where(off == 0.0, 0.0, np.abs(off) / root[:, None] / root[None, :])
    nonprop = float(np.max(coupling)) if n > 1 else 0.0
    elastic = np.array([k == "elastic" for k in kinds])
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        zeta = np.where(elastic, c_modal / (2.0 * np.sqrt(np.abs(k_modal))
                                            * np.sqrt(np.abs(m_modal))), np.nan)
    if not np.all(np.isfinite(zeta[elastic])):
        raise ValueError("damping against stiffness and mass gives modal damping ratios "
                         "outside the float64 range (about 1.8e308)")
    return NormalModes(
        natural_frequencies=np.sqrt(np.abs(lam)), eigenvalues=lam, kinds=kinds, shapes=phi,
        modal_masses=m_modal, modal_stiffnesses=k_modal, modal_dampings=c_modal,
        damping_ratios=zeta, classically_damped=bool(nonprop <= CLASSICAL_TOLERANCE),
        nonproportionality=nonprop, normalization=normalization, mass=M)


# ----------------------------------------------------------------------------------------
# complex modes
# ----------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class ComplexModes(Result):
    r"""Eigenvalues and eigenvectors of the state matrix :math:`\mathbf A` (2n of each).

    Attributes
    ----------
    eigenvalues : numpy.ndarray
        :math:`\lambda_r`, ordered by :math:`|\lambda_r|`, a conjugate pair as
        (positive imaginary part, negative), real eigenvalues by value [rad/s]
    natural_frequencies : numpy.ndarray
        :math:`|\lambda_r|` [rad/s]
    damping_ratios : numpy.ndarray
        :math:`-\mathrm{Re}\,\lambda_r/|\lambda_r|`, as :func:`control.damp`; ``nan`` for a zero
        eigenvalue (a rigid-body mode), where it is undefined [-]
    damped_frequencies : numpy.ndarray
        :math:`|\mathrm{Im}\,\lambda_r|` [rad/s]
    right : numpy.ndarray
        2n x 2n, column r the right eigenvector :math:`\mathbf v_r`, scaled so that its
        displacement component of largest magnitude is 1 [-]
    left : numpy.ndarray
        2n x 2n, column r the left eigenvector :math:`\mathbf w_r`, with
        :math:`\mathbf w_r^H\mathbf A = \lambda_r\mathbf w_r^H` and
        :math:`\mathbf w_r^H\mathbf v_s = \delta_{rs}` [-]
    """

    eigenvalues: np.ndarray
    natural_frequencies: np.ndarray
    damping_ratios: np.ndarray
    damped_frequencies: np.ndarray
    right: np.ndarray
    left: np.ndarray

    _units = {"eigenvalues": "rad/s", "natural_frequencies": "rad/s",
              "damped_frequencies": "rad/s"}
    _columns = ("eigenvalues", "natural_frequencies", "damping_ratios", "damped_frequencies")
    _hidden = ("right", "left")

    @property
    def shapes(self) -> np.ndarray:
        """The displacement part of the right eigenvectors, n x 2n (complex) [-]."""
        return self.right[: self.right.shape[0] // 2]


def _column_norms(X):
    """Euclidean norms of the columns, scaled by their largest entries (np.linalg.norm
    squares them and overflows past 1e154)."""
    top = np.max(np.abs(X), axis=0)
    safe = np.where(top > 0, top, 1.0)
    return top * np.linalg.norm(X / safe, axis=0)


def complex_modes(state_matrix) -> ComplexModes:
    r"""Complex modes from the state-space eigenproblem.

    Parameters
    ----------
    state_matrix : array_like
        A of :math:`\dot{\mathbf z} = \mathbf A\mathbf z`, 2n x 2n, the state
        :math:`[\mathbf q, \dot{\mathbf q}]` (:meth:`mechlti.MultiDofSystem.state_matrices`)
        [1/s]

    Returns
    -------
    ComplexModes

    Notes
    -----
    ``scipy.linalg.eig(A, left=True)``; eigenvalues whose imaginary part is below 1e-12 of
    their modulus are taken as real (overdamped modes), and a conjugate pair's second
    member is the exact conjugate of the first. A defective A (an exactly critically
    damped mode) has no eigenvector basis: its left vectors are then ill-conditioned.

    Examples
    --------
    >>> import numpy as np
    >>> modes = complex_modes([[0.0, 1.0], [-4.0, -0.8]])
    >>> modes.natural_frequencies.round(12).tolist(), modes.damping_ratios.round(12).tolist()
    ([2.0, 2.0], [0.2, 0.2])
    """
    from scipy import linalg

    A = _square(state_matrix, "state_matrix")
    # eig of A divided by a power of two near its largest entry: scipy.linalg.eig caps the
    # eigenvalues of a matrix with entries past about 1e138 (it returned -1.5e138 for
    # -1e150); the power of two keeps the scaling exact
    top = float(np.max(np.abs(A))) if A.size else 0.0
    s = math.ldexp(1.0, math.frexp(top)[1] - 1) if top > 0.0 else 1.0  # <= top: no overflow
    lam, W, V = linalg.eig(A / s, left=True, right=True)
    lam = lam * s
    mod = np.abs(lam)
    lam = np.where(np.abs(lam.imag) <= 1e-12 * mod, lam.real + 0j, lam)
    order = np.lexsort((-lam.imag, mod))
    lam, V, W = lam[order], V[:, order], W[:, order]
    # a conjugate pair: make the second exactly the conjugate of the first
    i = 0
    while i < lam.size - 1:
        if lam[i].imag > 0 and abs(lam[i + 1] - np.conj(lam[i])) <= 1e-9 * abs(lam[i]):
            lam[i + 1] = np.conj(lam[i])
            V[:, i + 1] = np.conj(V[:, i])
            W[:, i + 1] = np.conj(W[:, i])
            i += 2
        else:
            i += 1
    n = A.shape[0] // 2
    disp = V[:n] if n else V
    k = np.argmax(np.abs(disp), axis=0)
    V = V / disp[k, np.arange(V.shape[1])]
    # w_r^H v_r = 1: from unit vectors (their complex cosine c; zero for a defective
    # eigenvalue) so that no product of norms overflows: w_r = (w_r/|w_r|) / (conj(c) |v_r|)
    Wu = W / _column_norms(W)
    Vn = _column_norms(V)
    c = np.einsum("ij,ij->j", np.conj(Wu), V / Vn)
    defective = np.abs(c) <= 1e3 * np.finfo(float).eps
    if defective.any():
        import warnings

        from ._warnings import MechltiWarning

        warnings.warn("complex_modes: the state matrix is defective (a repeated eigenvalue "
                      "without a full set of eigenvectors: a rigid-body mode or exactly "
                      f"critical damping); the left vectors of {int(defective.sum())} "
                      "eigenvalue(s) cannot be normalised against the right ones and are "
                      "returned as computed", MechltiWarning, stacklevel=2)
    with np.errstate(under="ignore"):
        W = np.where(defective, W, Wu / (np.conj(np.where(defective, 1.0, c)) * Vn))
    mod = np.abs(lam)
    with np.errstate(divide="ignore", invalid="ignore"):
        zeta = np.where(mod > 0, -lam.real / mod, np.nan)
    return ComplexModes(lam, mod, zeta, np.abs(lam.imag), V, W)


# ----------------------------------------------------------------------------------------
# damping models and the modal assurance criterion
# ----------------------------------------------------------------------------------------


def rayleigh_coefficients(frequencies, damping_ratios):
    r"""Rayleigh coefficients (α, β) with :math:`\zeta(\omega) = \alpha/(2\omega) + \beta\omega/2`
    through two points.

    Parameters
    ----------
    frequencies : array_like
        Two distinct angular frequencies :math:`\omega_1, \omega_2`, > 0 [rad/s]
    damping_ratios : array_like
        The damping ratios wanted there, >= 0 [-]

    Returns
    -------
    tuple of float
        α [1/s] and β [s], for :math:`\mathbf C = \alpha\mathbf M + \beta\mathbf K`.

    Examples
    --------
    >>> a, b = rayleigh_coefficients([10.0, 100.0], [0.02, 0.02])
    >>> round(a, 10), round(b, 12)
    (0.3636363636, 0.000363636364)
    """
    w = _v.positive(frequencies, "frequencies")
    z = _v.nonnegative(damping_ratios, "damping_ratios")
    if w.shape != (2,) or z.shape != (2,):
        raise ValueError(f"frequencies and damping_ratios must hold two values each; got "
                         f"shapes {w.shape} and {z.shape}")
    if w[0] == w[1]:
        raise ValueError(f"frequencies must be distinct; got {w.tolist()}")
    # the 2 x 2 solve of zeta_j = alpha/(2 w_j) + beta w_j/2 in closed form, written in
    # r = w_lo/w_hi <= 1 so that no product of frequencies overflows
    (lo, z_lo), (hi, z_hi) = sorted(zip(w.tolist(), z.tolist(), strict=True))
    r = lo / hi
    d = (1.0 - r) * (1.0 + r)
    alpha = 2.0 * lo * (z_lo - z_hi * r) / d
    beta = 2.0 * (z_hi - z_lo * r) / d / hi
    if not (np.isfinite(alpha) and np.isfinite(beta)):
        raise ValueError(f"frequencies {w.tolist()} and damping_ratios {z.tolist()} give Rayleigh "
                         "coefficients outside the float64 range")
    return float(alpha), float(beta)


def rayleigh_damping(mass, stiffness, alpha, beta) -> np.ndarray:
    r"""Rayleigh damping :math:`\mathbf C = \alpha\mathbf M + \beta\mathbf K`.

    Parameters
    ----------
    mass : array_like
        Mass matrix [kg]
    stiffness : array_like
        Stiffness matrix [N/m]
    alpha : float
        Mass-proportional coefficient, >= 0 [1/s]
    beta : float
        Stiffness-proportional coefficient, >= 0 [s]

    Returns
    -------
    numpy.ndarray
        C, classically damped by construction, with
        :math:`\zeta_j = \alpha/(2\omega_j) + \beta\omega_j/2` [N·s/m]
    """
    M = _square(mass, "mass")
    K = _square(stiffness, "stiffness", M.shape[0])
    a = _v.scalar(alpha, "alpha", _v.nonnegative)
    b = _v.scalar(beta, "beta", _v.nonnegative)
    return _v.representable("alpha mass + beta stiffness", lambda: a * M + b * K,
                            "scale alpha, beta, mass or stiffness down")


def modal_damping(mass, stiffness, damping_ratios) -> np.ndarray:
    r"""The damping matrix that gives each mode its damping ratio.

    Parameters
    ----------
    mass : array_like
        Mass matrix, symmetric positive definite [kg]
    stiffness : array_like
        Stiffness matrix, symmetric positive semidefinite [N/m]
    damping_ratios : array_like
        One ratio per mode (ascending frequency), or one for all, >= 0 [-]

    Returns
    -------
    numpy.ndarray
        :math:`\mathbf C = \mathbf M\boldsymbol\Phi\,\mathrm{diag}(2\zeta_j\omega_j)\,
        \boldsymbol\Phi^T\mathbf M` with mass-normalised Φ, so that
        :math:`\boldsymbol\Phi^T\mathbf C\boldsymbol\Phi = \mathrm{diag}(2\zeta_j\omega_j)`
        [N·s/m]
    """
    modes = normal_modes(mass, stiffness)
    z = _v.nonnegative(damping_ratios, "damping_ratios")
    n = modes.n_modes
    if z.ndim == 0:
        z = np.full(n, float(z))
    if z.shape != (n,):
        raise ValueError(f"damping_ratios must hold one ratio per mode ({n}) or one for all; "
                         f"got shape {z.shape}")
    if "unstable" in modes.kinds:
        raise ValueError("stiffness must be positive semidefinite for modal damping; it has "
                         "an unstable mode")
    MPhi = modes.mass @ modes.shapes

    def build():
        C = MPhi @ np.diag(2.0 * z * modes.natural_frequencies) @ MPhi.T
        return 0.5 * (C + C.T)

    return _v.representable("the damping matrix", build,
                            "damping_ratios too large for this mass and stiffness")


def mac(shapes_a, shapes_b) -> np.ndarray:
    r"""Modal assurance criterion between two sets of shapes.

    Parameters
    ----------
    shapes_a : array_like
        n x p, a shape per column (real or complex) [-]
    shapes_b : array_like
        n x q, a shape per column [-]

    Returns
    -------
    numpy.ndarray
        p x q, :math:`|\mathbf a_i^H\mathbf b_j|^2/((\mathbf a_i^H\mathbf a_i)(\mathbf b_j^H
        \mathbf b_j))`, in [0, 1]; 1 for parallel shapes [-]

    Examples
    --------
    >>> mac([[1.0, 1.0], [1.0, -1.0]], [[2.0], [2.0]]).round(12).tolist()
    [[1.0], [0.0]]
    """
    def shapes(value, name):
        try:
            x = np.asarray(value)
        except ValueError:  # ragged
            x = None
        if x is None or x.dtype.kind not in "iufc" or x.size == 0 or x.ndim > 2:
            raise ValueError(f"{name} must be a non-empty 1-D or 2-D numeric array (a shape "
                             f"per column); got {value!r:.60}")
        if not np.all(np.isfinite(x)):
            raise ValueError(f"{name} must be finite; got a NaN or infinite entry")
        return x

    a, b = shapes(shapes_a, "shapes_a"), shapes(shapes_b, "shapes_b")
    a = a.reshape(-1, 1) if a.ndim == 1 else a
    b = b.reshape(-1, 1) if b.ndim == 1 else b
    if a.ndim != 2 or b.ndim != 2 or a.shape[0] != b.shape[0]:
        raise ValueError(f"shapes_a and shapes_b must have one row per degree of freedom, "
                         f"alike; got shapes {a.shape} and {b.shape}")
    # MAC does not depend on the shapes' scale: each is divided by its largest entry and
    # then by its norm, so that neither the norms nor the products overflow or underflow
    unit = []
    for x in (a, b):
        top = np.max(np.abs(x), axis=0)
        if np.any(top == 0):
            raise ValueError("shapes_a and shapes_b must not hold a zero shape")
        x = x / top
        unit.append(x / np.linalg.norm(x, axis=0))
    return np.minimum(np.abs(np.conj(unit[0]).T @ unit[1]) ** 2, 1.0)


# ----------------------------------------------------------------------------------------
# FRF matrices
# ----------------------------------------------------------------------------------------


def _kind(kind) -> int:
    if kind not in _KIND_POWER:
        raise ValueError(f"kind must be one of {tuple(_KIND_POWER)}; got {kind!r}")
    return _KIND_POWER[kind]


def _indices(value, n, name):
    if value is None:
        return np.arange(n)
    if isinstance(value, (str, bytes)) or not np.iterable(value):
        raise TypeError(f"{name} must be a sequence of indices in [0, {n}); got {value!r}")
    idx = list(value)
    if not idx or not all(isinstance(i, (int, np.integer)) and not isinstance(i, bool)
                          and 0 <= i < n for i in idx):
        raise ValueError(f"{name} must be indices in [0, {n}); got {value!r}")
    return np.asarray(idx, dtype=int)


def frf_matrix(system, frequency, *, kind: FRFKind = "receptance", dofs=None, inputs=None,
               method: str = "auto", modes: int | None = None, residual: bool = False
               ) -> np.ndarray:
    r"""FRF matrix of an n-dof system: shape (frequencies, outputs, inputs).

    Parameters
    ----------
    system : MultiDofSystem
        The system; its input matrix maps the inputs to generalized forces.
    frequency : array_like
        Angular frequencies, 1-D, >= 0 [rad/s]
    kind : {"receptance", "mobility", "accelerance"}, optional
        Displacement, velocity or acceleration per unit input: :math:`\mathbf H`,
        :math:`i\omega\mathbf H`, :math:`-\omega^2\mathbf H`.
    dofs : sequence of int, optional
        Output degrees of freedom; all by default.
    inputs : sequence of int, optional
        Input columns of the input matrix; all by default.
    method : {"auto", "direct", "modal"}, optional
        ``"direct"``: a batched solve of :math:`(\mathbf K - \omega^2\mathbf M +
        i\omega(\mathbf C + \mathbf G))\mathbf X = \mathbf E`, for any damping;
        ``"modal"``: the modal sum, for classically damped systems without gyroscopic
        terms; ``"auto"``: modal where it applies, else direct.
    modes : int, optional
        With ``method="modal"``, keep the first ``modes`` modes only (all by default) [-]
    residual : bool, optional
        Add the residual flexibility of the truncated modes,
        :math:`\sum_{j>m}\boldsymbol\phi_j\boldsymbol\phi_j^T/\omega_j^2` (their static
        contribution), which makes a truncated sum exact at ω = 0.

    Returns
    -------
    numpy.ndarray
        Complex, (len(frequency), len(dofs), len(inputs)) [m/N, (m/s)/N or (m/s²)/N]

    Notes
    -----
    The modal sum is :math:`\mathbf H(\omega) = \sum_j \boldsymbol\phi_j\boldsymbol\phi_j^T
    /(\omega_j^2 - \omega^2 + 2i\zeta_j\omega_j\omega)` with mass-normalised shapes,
    evaluated as one real matrix product of the (modes x outputs·inputs) table of the
    products :math:`\phi_{oj}(\boldsymbol\phi_j^T\mathbf E)_i` with the table of modal
    receptances (real and imaginary parts side by side), which writes the result in place:
    a view of an (outputs, inputs, frequencies) array. Alternative considered: computing
    only the upper triangle of a symmetric H and mirroring it — why not: it halves the
    arithmetic, but the mirrored write costs as much again on this machine's memory. A
    rigid-body mode contributes :math:`1/(-\omega^2 + i\omega c_j)`, infinite at ω = 0,
    where the receptance of a free structure does not exist.
    """
    p = _kind(kind)
    w = _v.nonnegative(frequency, "frequency")
    if w.ndim != 1:
        raise ValueError(f"frequency must be a 1-D array; got shape {w.shape}")
    if method not in ("auto", "direct", "modal"):
        raise ValueError(f"method must be 'auto', 'direct' or 'modal'; got {method!r}")
    M, C, K, E = system.mass, system.damping, system.stiffness, system.input_matrix
    G = getattr(system, "gyroscopic", np.zeros_like(M))
    n = M.shape[0]
    out = _indices(dofs, n, "dofs")
    cols = _indices(inputs, E.shape[1], "inputs")
    Ein = E[:, cols]
    nm = normal_modes(M, K, C)
    modal_ok = nm.classically_damped and not np.any(G) and "unstable" not in nm.kinds
    if method == "modal" and not modal_ok:
        raise ValueError("method='modal' needs classical damping, no gyroscopic terms and no "
                         f"unstable mode (nonproportionality {nm.nonproportionality:.3g}); use "
                         "method='direct'")
    if modes is not None:
        if isinstance(modes, bool) or not isinstance(modes, (int, np.integer)) or not (
                1 <= modes <= n):
            raise ValueError(f"modes must be a whole number in [1, {n}]; got {modes!r}")
        if method == "direct":
            raise ValueError("modes applies to method='modal'; got method='direct'")
    if residual and modes is None:
        raise ValueError("residual needs modes (a truncation) to correct for")
    bound = np.inf  # the direct route's solve has no cheap bound: its result is checked
    if method == "direct" or (method == "auto" and not modal_ok and modes is None):
        with np.errstate(over="ignore", invalid="ignore"):
            Z = (K[None] - (w**2)[:, None, None] * M[None]
                 + 1j * w[:, None, None] * (C + G)[None])
        if not np.all(np.isfinite(Z)):
            raise ValueError("frequency squared times mass overflows float64 in the dynamic "
                             "stiffness K - w^2 M + j w C: rescale frequency")
        with np.errstate(all="raise"):
            try:
                X = np.linalg.solve(Z, np.broadcast_to(Ein, (w.size, n, cols.size)))
            except (np.linalg.LinAlgError, FloatingPointError):
                raise ValueError("the dynamic stiffness is singular at a frequency given "
                                 "(an undamped natural frequency, or 0 for a free "
                                 "structure)") from None
        H = X[:, out, :]
    else:
        m = n if modes is None else int(modes)
        phi = nm.shapes[:, :m]
        lam = nm.eigenvalues[:m]
        c = nm.modal_dampings[:m]
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            den = lam[None, :] - (w**2)[:, None] + 1j * w[:, None] * c[None, :]
            if np.any(den == 0):  # as the direct route: no number to give there
                raise ValueError("the dynamic stiffness is singular at a frequency given (an "
                                 "undamped natural frequency, or 0 for a free structure)")
            modal = 1.0 / den
        # one real matrix product: (pairs x modes) @ (modes x 2F), the modal receptances'
        # real and imaginary parts interleaved, read back as complex (pairs x F)
        modal_ri = np.ascontiguousarray(modal.T).view(float)  # (m, 2F)
        right = phi.T @ Ein  # (m, i)
        W = (phi[out][:, None, :] * right.T[None, :, :]).reshape(-1, m).T  # (m, o*i)
        with np.errstate(over="ignore", invalid="ignore"):  # checked below
            full = (W.T @ modal_ri).view(complex).reshape(out.size, cols.size, w.size)
        H = np.moveaxis(full, -1, 0)  # (F, o, i), python-control's layout transposed
        # |H| <= max|W| sum_r |modal_r|: when that bound is far inside the float range no
        # entry can have overflowed, and the pass over the (possibly huge) H is saved
        with np.errstate(over="ignore", invalid="ignore"):
            wp = np.max(w) ** p if p else np.float64(1.0)  # numpy power: inf, not an error
            bound = np.max(np.abs(W)) * np.max(np.abs(modal).sum(axis=1)) * wp
        if residual and m < n:
            rest = nm.shapes[:, m:]
            lam_rest = nm.eigenvalues[m:]
            if np.any(lam_rest <= 0):
                raise ValueError("residual flexibility needs the truncated modes to be elastic")
            R = (rest[out] / lam_rest) @ (rest.T @ Ein)
            H = H + R[None]
            with np.errstate(over="ignore", invalid="ignore"):
                bound = bound + np.max(np.abs(R)) * wp
    if p:
        with np.errstate(over="ignore", invalid="ignore"):  # checked below
            H = H * ((1j * w) ** p)[:, None, None]
    if bound < 1e300:
        return H
    return _v.representable("the FRF", lambda: H, "rescale frequency, mass, stiffness or "
                            "damping (a receptance past 1.8e308, or a frequency whose power "
                            "overflows)")


# ----------------------------------------------------------------------------------------
# modal superposition of the single-dof closed forms
# ----------------------------------------------------------------------------------------


def _classical_modes(system) -> NormalModes:
    nm = normal_modes(system.mass, system.stiffness, system.damping)
    if not nm.classically_damped or np.any(getattr(system, "gyroscopic", 0.0)):
        raise ValueError(
            "modal superposition needs classical damping (the modes must diagonalise C) and "
            f"no gyroscopic terms; this system's nonproportionality is "
            f"{nm.nonproportionality:.3g}: use mechlti.discrete.simulate or "
            "control.forced_response on system.ss()")
    if "unstable" in nm.kinds:
        raise ValueError("modal superposition needs a stable structure; the stiffness has an "
                         "unstable mode: use mechlti.discrete.simulate")
    return nm


def _unit(nm: NormalModes, t, kind: str):
    """(modes, len(t)) unit responses of every mode: elastic by sdof, rigid by first_order."""
    t = _v.real(t, "t")
    if t.ndim != 1:
        raise ValueError(f"t must be a 1-D array of times; got shape {t.shape}")
    out = np.empty((nm.n_modes, t.size))
    for j, (w, z, c, k) in enumerate(zip(nm.natural_frequencies, nm.damping_ratios,
                                         nm.modal_dampings, nm.kinds, strict=True)):
        if k == "elastic":
            if kind == "free_x":
                out[j] = sdof.free_response(w, z, t, 1.0, 0.0)
            elif kind == "free_v":
                out[j] = sdof.free_response(w, z, t, 0.0, 1.0)
            elif kind == "impulse":
                out[j] = sdof.impulse_response(w, z, t)
            else:
                out[j] = sdof.step_response(w, z, t)
        elif kind == "free_x":  # rigid body: eta'' + c eta' = f, eta' first order, rate c
            out[j] = np.where(t >= 0, 1.0, 0.0)
        elif kind in ("free_v", "impulse"):
            out[j] = first_order.step_response(c, t)
        else:
            out[j] = first_order.ramp_response(c, t)
    return out


def _input_column(system, input_index):
    E = system.input_matrix
    if isinstance(input_index, bool) or not isinstance(input_index, (int, np.integer)) or not (
            0 <= input_index < E.shape[1]):
        raise ValueError(f"input_index must be an input column in [0, {E.shape[1]}); got "
                         f"{input_index!r}")
    return E[:, int(input_index)]


def modal_free_response(system, t, x0, v0) -> np.ndarray:
    r"""Free response :math:`\mathbf q(t)` of a classically damped system, mode by mode.

    Parameters
    ----------
    system : MultiDofSystem
        Classically damped, stable (rigid-body modes allowed).
    t : array_like
        Times, 1-D [s]
    x0 : array_like
        Initial displacements, n entries [m]
    v0 : array_like
        Initial velocities, n entries [m/s]

    Returns
    -------
    numpy.ndarray
        (n, len(t)) displacements [m]

    Notes
    -----
    :math:`\mathbf q(t) = \sum_j\boldsymbol\phi_j[\eta_{0j}x_j(t) + \dot\eta_{0j}v_j(t)]`
    with :math:`\eta_0 = \boldsymbol\Phi^T\mathbf M\mathbf q_0` and :math:`x_j, v_j` the
    zero-input responses of :func:`mechlti.sdof.free_response` (Eq. 2.23) for unit initial
    displacement and velocity.
    """
    nm = _classical_modes(system)
    n = nm.n_modes
    q0, qd0 = (_v.real(x0, "x0").reshape(-1), _v.real(v0, "v0").reshape(-1))
    for a, name in ((q0, "x0"), (qd0, "v0")):
        if a.size != n:
            raise ValueError(f"{name} must hold {n} values (one per degree of freedom); got "
                             f"{a.size}")
    eta0 = nm.shapes.T @ (nm.mass @ q0)
    etad0 = nm.shapes.T @ (nm.mass @ qd0)
    eta = eta0[:, None] * _unit(nm, t, "free_x") + etad0[:, None] * _unit(nm, t, "free_v")
    return nm.shapes @ eta


def modal_impulse_response(system, t, input_index: int = 0) -> np.ndarray:
    r"""Displacements per unit impulse on one input, by modal superposition.

    Parameters
    ----------
    system : MultiDofSystem
        Classically damped, stable.
    t : array_like
        Times, 1-D [s]
    input_index : int, optional
        Column of the input matrix that the impulse drives [-]

    Returns
    -------
    numpy.ndarray
        (n, len(t)), :math:`\sum_j\boldsymbol\phi_j(\boldsymbol\phi_j^T\mathbf e)\,j_I(t)`
        with the unit impulse response :math:`j_I` of each mode (Eq. 2.42) [m/(N·s)]
    """
    nm = _classical_modes(system)
    e = _input_column(system, input_index)
    return nm.shapes @ ((nm.shapes.T @ e)[:, None] * _unit(nm, t, "impulse"))


def modal_step_response(system, t, input_index: int = 0) -> np.ndarray:
    r"""Displacements per unit step on one input, by modal superposition.

    Parameters
    ----------
    system : MultiDofSystem
        Classically damped, stable.
    t : array_like
        Times, 1-D [s]
    input_index : int, optional
        Column of the input matrix that the step drives [-]

    Returns
    -------
    numpy.ndarray
        (n, len(t)), :math:`\sum_j\boldsymbol\phi_j(\boldsymbol\phi_j^T\mathbf e)\,j_S(t)`
        with the unit step response :math:`j_S` of each mode (Eq. 2.79) [m/N]
    """
    nm = _classical_modes(system)
    e = _input_column(system, input_index)
    return nm.shapes @ ((nm.shapes.T @ e)[:, None] * _unit(nm, t, "step"))


def modal_harmonic_response(system, frequency, t, input_index: int = 0, *,
                            kind: str = "cos", part: str = "total") -> np.ndarray:
    r"""Displacements under a unilateral harmonic force :math:`\cos(\omega t)u(t)` (or
    sine) on one input, from rest, by modal superposition.

    Parameters
    ----------
    system : MultiDofSystem
        Classically damped, stable, without rigid-body modes.
    frequency : float
        Forcing frequency ω, > 0 [rad/s]
    t : array_like
        Times, 1-D [s]
    input_index : int, optional
        Column of the input matrix that the force drives [-]
    kind : {"cos", "sin"}, optional
        The forcing :math:`\cos\omega t` or :math:`\sin\omega t`, switched on at t = 0.
    part : {"total", "steady", "transient"}, optional
        As in :func:`mechlti.harmonic.cosine_response`.

    Returns
    -------
    numpy.ndarray
        (n, len(t)), :math:`\sum_j\boldsymbol\phi_j(\boldsymbol\phi_j^T\mathbf e)\,x_{C,j}(t)`
        with the total harmonic response :math:`x_C` of each mode (Eqs. 2.125 to 2.135;
        :math:`x_S`, Eqs. 2.136 to 2.144, for the sine) [m/N]
    """
    from . import harmonic

    nm = _classical_modes(system)
    if "rigid-body" in nm.kinds:
        raise ValueError("modal_harmonic_response needs every mode elastic; this system has a "
                         "rigid-body mode (its harmonic response grows without bound)")
    if kind not in ("cos", "sin"):
        raise ValueError(f"kind must be 'cos' or 'sin'; got {kind!r}")
    w = _v.scalar(frequency, "frequency", _v.positive)
    t = _v.real(t, "t")
    if t.ndim != 1:
        raise ValueError(f"t must be a 1-D array of times; got shape {t.shape}")
    e = _input_column(system, input_index)
    f = harmonic.cosine_response if kind == "cos" else harmonic.sine_response
    unit = np.array([f(wj, zj, w, t, part=part) for wj, zj in
                     zip(nm.natural_frequencies, nm.damping_ratios, strict=True)])
    return nm.shapes @ ((nm.shapes.T @ e)[:, None] * unit)

