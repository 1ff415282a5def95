"""Modal analysis: undamped modes of (M, K) and damping from the poles of the state matrix."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..exceptions import ParameterError
from ._checks import as_matrix, as_vector, positive_definite, positive_semidefinite, symmetric

__all__ = ["ModalProperties", "modal_analysis", "undamped_modes"]


def undamped_modes(M: NDArray[np.float64],
                   K: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    r"""Circular frequencies and mass-normalized mode shapes of ``K phi = w^2 M phi``.

    Parameters
    ----------
    M, K : ndarray, shape (n, n)
        Symmetric positive-definite mass and stiffness matrices.

    Returns
    -------
    omega : ndarray, shape (n,)
        Undamped circular frequencies (rad/s), ascending.
    Phi : ndarray, shape (n, n)
        Mode shapes as columns, ``Phi^T M Phi = I``; each column's component of
        largest magnitude is positive.

    Examples
    --------
    >>> import numpy as np
    >>> w, Phi = undamped_modes(np.eye(2), np.array([[2.0, -1.0], [-1.0, 1.0]]))
    >>> np.round(w**2, 6)
    array([0.381966, 2.618034])
    """
    M, K = _mass_stiffness(M, K)
    import scipy.linalg as sla  # on first use: slow to import

    try:
        w2, Phi = sla.eigh(K, M)
    except (ValueError, np.linalg.LinAlgError):  # overflowed entries
        raise ParameterError("arguments `M`, `K`: the eigenproblem cannot be solved in "
                             "double precision (entries too large or ill-scaled)",
                             argument="K") from None
    idx = np.argmax(np.abs(Phi), axis=0)
    Phi = Phi * np.sign(Phi[idx, np.arange(Phi.shape[1])])
    return np.sqrt(np.clip(w2, 0.0, None)), Phi


def _mass_stiffness(M: ArrayLike, K: ArrayLike) -> tuple[NDArray[np.float64],
                                                          NDArray[np.float64]]:
    """``M`` (symmetric positive-definite) and ``K`` (symmetric positive semidefinite,
    same shape), checked."""
    M = symmetric("M", as_matrix("M", M))
    positive_definite("M", M)
    n = M.shape[0]
    K = symmetric("K", as_matrix("K", K, n, n))
    positive_semidefinite("K", K)
    return M, K


def _finite_result(name: str, *arrays: NDArray[np.float64 | np.complex128]) -> None:
    if not all(np.all(np.isfinite(a)) for a in arrays):
        raise ParameterError(f"argument `{name}`: the modal properties overflow (matrices "
                             "too large or too ill-scaled for double precision)", argument=name)


def _mode_poles(lam: NDArray[np.complex128]) -> NDArray[np.complex128]:
    """Group the 2n poles into n modes, shape (n, 2), ascending in ``|lambda|``.

    A complex pair is one underdamped mode (upper pole first). Real poles (overdamped
    motions) are sorted by magnitude and paired consecutively: exact for one
    overdamped mode, a convention for several.
    """
    scale = max(float(np.max(np.abs(lam))), 1.0)
    is_real = np.abs(lam.imag) <= 1e-12 * scale
    upper = lam[~is_real & (lam.imag > 0)]
    pairs = [(p, np.conj(p)) for p in upper]
    real = np.sort_complex(lam[is_real].real.astype(complex))
    real = real[np.argsort(np.abs(real), kind="stable")]
    pairs += [(real[i], real[i + 1]) for i in range(0, real.size - 1, 2)]
    out = np.array(pairs, dtype=complex).reshape(-1, 2)
    omega = np.sqrt(np.abs(out[:, 0] * out[:, 1]))
    return out[np.argsort(omega, kind="stable")]


@dataclass(frozen=True, eq=False)
class ModalProperties:
    r"""Modal properties of a linear structure ``M q'' + C q' + K q = ...``.

    The undamped modes solve ``K phi = w^2 M phi``. The damping of each mode comes
    from the poles ``lambda`` of the state matrix ``[[0, I], [-M^-1 K, -M^-1 C]]``,
    ``lambda = -zeta w_p +- i w_p sqrt(1 - zeta^2)``, so it holds for non-classical
    damping too; modes are matched to poles in ascending order of frequency
    (exact for classical damping, where ``w_p = w``).

    Attributes
    ----------
    frequencies : ndarray, shape (n,)
        Undamped natural frequencies (Hz), ascending.
    shapes : ndarray, shape (n, n)
        Undamped mode shapes as columns, mass-normalized (``Phi^T M Phi = I``).
    damping_ratios : ndarray, shape (n,)
        ``zeta = -Re(lambda) / |lambda|`` of each mode's poles (>= 1 when overdamped).
    pole_frequencies : ndarray, shape (n,)
        ``|lambda| / 2 pi`` (Hz), the frequency of each mode's pole pair.
    damped_frequencies : ndarray, shape (n,)
        ``Im(lambda) / 2 pi`` (Hz), 0 for overdamped modes.
    poles : ndarray, complex, shape (n, 2)
        Each mode's pair of poles (1/s).
    participation_factors : ndarray, shape (n,)
        ``Gamma_i = phi_i^T M L_s`` (kg^0.5 with mass-normalized shapes).
    effective_masses : ndarray, shape (n,)
        ``Gamma_i^2`` (kg); they sum to ``L_s^T M L_s``.
    classical : bool
        Whether ``Phi^T C Phi`` is diagonal (to 1e-9 of its largest entry).

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> modes = presets.three_story().modes()
    >>> modes.frequencies.round(3)
    array([1.094, 3.169, 4.738])
    >>> (100 * modes.damping_ratios).round(2)
    array([0.31, 0.62, 0.63])
    """

    frequencies: NDArray[np.float64]
    shapes: NDArray[np.float64]
    damping_ratios: NDArray[np.float64]
    pole_frequencies: NDArray[np.float64]
    damped_frequencies: NDArray[np.float64]
    poles: NDArray[np.complex128]
    participation_factors: NDArray[np.float64]
    effective_masses: NDArray[np.float64]
    classical: bool

    @property
    def periods(self) -> NDArray[np.float64]:
        """Undamped natural periods (s)."""
        return 1.0 / self.frequencies


def modal_analysis(M: NDArray[np.float64], C: NDArray[np.float64], K: NDArray[np.float64],
                   L_s: NDArray[np.float64]) -> ModalProperties:
    """Modal properties of ``(M, C, K)`` with ground influence vector ``L_s``.

    Parameters
    ----------
    M, C, K : ndarray, shape (n, n)
        Mass, damping and stiffness matrices (validated by `Structure`).
    L_s : ndarray, shape (n,)
        Ground influence vector (for the participation factors).

    Returns
    -------
    ModalProperties

    Examples
    --------
    >>> import numpy as np
    >>> M, K = np.eye(1), np.array([[4.0 * np.pi**2]])
    >>> m = modal_analysis(M, np.array([[0.2 * 2 * np.pi]]), K, np.ones(1))
    >>> float(m.frequencies[0]), round(float(m.damping_ratios[0]), 12)
    (1.0, 0.1)
    """
    M, K = _mass_stiffness(M, K)
    positive_definite("K", K)  # a zero frequency has no damping ratio
    n = M.shape[0]
    C = symmetric("C", as_matrix("C", C, n, n))
    positive_semidefinite("C", C)
    L_s = as_vector("L_s", L_s, n)
    omega, Phi = undamped_modes(M, K)
    import scipy.linalg as sla  # on first use: slow to import

    minv_k = sla.solve(M, K, assume_a="pos")
    minv_c = sla.solve(M, C, assume_a="pos")
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-minv_k, -minv_c]])
    _finite_result("K", A)
    with np.errstate(all="ignore"):  # overflow is reported below, naming the input
        poles = _mode_poles(np.linalg.eigvals(A))
        w_p = np.sqrt(np.abs(poles[:, 0] * poles[:, 1]))
        zeta = -0.5 * (poles[:, 0] + poles[:, 1]).real / w_p
    gamma = Phi.T @ M @ L_s
    modal_c = Phi.T @ C @ Phi
    off = modal_c - np.diag(np.diag(modal_c))
    scale = float(np.max(np.abs(modal_c)))
    classical = bool(scale == 0.0 or np.max(np.abs(off)) <= 1e-9 * scale)
    two_pi = 2.0 * np.pi
    _finite_result("K", omega, Phi, poles, zeta, gamma)
    return ModalProperties(
        frequencies=omega / two_pi,
        shapes=Phi,
        damping_ratios=zeta,
        pole_frequencies=w_p / two_pi,
        damped_frequencies=np.abs(poles[:, 0].imag) / two_pi,
        poles=poles,
        participation_factors=gamma,
        effective_masses=gamma**2,
        classical=classical,
    )
