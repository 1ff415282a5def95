r"""Verification of a static output-feedback design before it is returned.

Checks (each a figure in `Verification`):

- the LMIs 7.22 (and 7.27) are negative definite at the returned variables, in the
  plant's own coordinates: the matrix is built from the *unscaled* plant and variables
  and its definiteness read on its exact diagonal congruence (`mrctl.lmi.scaling`),
  which the raw matrix's 1e10 spread of entries would hide; ``X1`` positive-definite;
- the closed loop ``A + B1 K (I - D21 K)^-1 C2`` is stable;
- its Hinf norm from ``w`` to ``y_c`` is at most ``gamma``, by the Hamiltonian method
  (Boyd, Balakrishnan & Kabamba 1989, *Math. Control Signals Systems* 2(3); the
  quadratically convergent iteration of Bruinsma & Steinbuch 1990, *Systems &
  Control Letters* 14(4)), and the Hamiltonian at ``gamma`` itself has no imaginary
  eigenvalue;
- the H2 cost 7.4 from ``x0`` (Lyapunov equation) is at most ``J0 = x0^T X1^-1 x0``.

A frequency sweep is not enough: the 3-story building's modes have 0.3 % damping
and their peaks are narrower than any practical grid.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np
import scipy.linalg as sla
from numpy.typing import ArrayLike, NDArray

from .._validate import finite_array
from ..exceptions import ConvergenceError, DesignVerificationError, ParameterError, ShapeError
from .problem import LMIData, Plant, Variables, h2_normalizer, lmi_h2, lmi_hinf, plant_data
from .scaling import Scaling, congruence_h2, congruence_hinf, scale, unscale_variables

__all__ = ["hinf_norm", "hamiltonian_imaginary_frequencies", "closed_loop",
           "Verification", "verify_design"]

Array = NDArray[np.float64]

#: Relative size of the real part below which a Hamiltonian eigenvalue counts as
#: imaginary; rounding gives ~1e-13 on a balanced realization, while a peak of 0.01 %
#: damping at gamma = (1 + 2e-8) ||G|| moves the eigenvalues off the axis by ~3e-8.
IMAG_TOL = 1e-9


def _sigma_max(A: Array, B: Array, C: Array, D: Array, w: float) -> float:
    n = A.shape[0]
    G = C @ np.linalg.solve(1j * w * np.eye(n) - A, B) + D
    return float(np.linalg.norm(G, 2))


def _balance(A: Array, B: Array, C: Array) -> tuple[Array, Array, Array]:
    _, (s, _) = sla.matrix_balance(A, permute=False, separate=True)
    return A * s / s[:, None], B / s[:, None], C * s


def hamiltonian_imaginary_frequencies(A: ArrayLike, B: ArrayLike, C: ArrayLike,
                                      D: ArrayLike, gamma: float) -> Array:
    r"""Frequencies ``w >= 0`` at which ``sigma_max(G(jw)) = gamma``.

    They are the imaginary eigenvalues ``j w`` of the Hamiltonian

    .. math::

        H = \begin{bmatrix} A + B R^{-1} D^T C & \gamma B R^{-1} B^T \\
            -\gamma C^T S^{-1} C & -(A + B R^{-1} D^T C)^T \end{bmatrix},
        \quad R = \gamma^2 I - D^T D, \; S = \gamma^2 I - D D^T

    (written with ``gamma B R^-1 B^T`` and ``gamma C^T S^-1 C``, a similarity of the usual
    form), for ``gamma > sigma_max(D)``.

    Raises
    ------
    ParameterError
        If ``gamma <= sigma_max(D)`` (``gamma``).
    """
    A, B, C, D = (np.atleast_2d(np.asarray(a, dtype=np.float64)) for a in (A, B, C, D))
    if gamma <= np.linalg.norm(D, 2):
        raise ParameterError(f"gamma = {gamma:.6g} must exceed sigma_max(D)", argument="gamma")
    A, B, C = _balance(A, B, C)
    R = gamma ** 2 * np.eye(D.shape[1]) - D.T @ D
    S = gamma ** 2 * np.eye(D.shape[0]) - D @ D.T
    Ah = A + B @ np.linalg.solve(R, D.T @ C)
    H = np.block([[Ah, gamma * B @ np.linalg.solve(R, B.T)],
                  [-gamma * C.T @ np.linalg.solve(S, C), -Ah.T]])
    lam = np.linalg.eigvals(H)
    scale = np.maximum(np.abs(lam), np.finfo(float).tiny)
    imag = lam[(np.abs(lam.real) <= IMAG_TOL * scale) & (lam.imag >= 0)]
    return np.sort(np.abs(imag.imag))


def hinf_norm(A: ArrayLike, B: ArrayLike, C: ArrayLike, D: ArrayLike,
              rtol: float = 1e-8, max_iter: int = 60) -> tuple[float, float]:
    """Hinf norm of ``C (sI - A)^-1 B + D`` and its peak frequency (rad/s).

    Bruinsma & Steinbuch's (1990) iteration: from a lower bound ``gamma_lb`` (``D``, the
    static gain and the gain at the poles' natural frequencies), find the frequencies
    where ``sigma_max = (1 + 2 rtol) gamma_lb`` from the Hamiltonian's imaginary
    eigenvalues and raise ``gamma_lb`` to the largest gain at their midpoints, until
    none remain. The result is within ``rtol`` (relative) below the norm's upper bound.

    Parameters
    ----------
    A, B, C, D : array_like
        A stable realization.
    rtol : float
        Relative accuracy.
    max_iter : int
        Iterations before giving up.

    Returns
    -------
    norm : float
        ``inf`` if ``A`` is not stable.
    omega : float
        Frequency of the peak (rad/s).

    Raises
    ------
    ConvergenceError
        If the iteration does not converge in ``max_iter`` steps.

    Examples
    --------
    >>> import numpy as np
    >>> wn, zeta = 10.0, 0.003
    >>> A = np.array([[0.0, 1.0], [-wn ** 2, -2 * zeta * wn]])
    >>> norm, w = hinf_norm(A, [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]])
    >>> round(float(norm * 2 * zeta * wn ** 2 * np.sqrt(1 - zeta ** 2)), 9), round(w, 4)
    (1.0, 9.9999)
    """
    A, B, C, D = _realization(A, B, C, D)
    try:
        return _hinf_norm(A, B, C, D, rtol, max_iter)
    except (np.linalg.LinAlgError, OverflowError) as e:  # entries near the float range
        # (1e200 ...; a gain of 1e154 whose square, R = gamma^2 I - D^T D, overflows)
        raise ParameterError(f"arguments `A`, `B`, `C`, `D`: the frequency response "
                             f"cannot be computed in double precision ({e}; check the "
                             "units)", argument="A") from None


def _hinf_norm(A: Array, B: Array, C: Array, D: Array, rtol: float,
               max_iter: int) -> tuple[float, float]:
    poles = np.linalg.eigvals(A)
    if poles.size and poles.real.max() >= 0:
        return float("inf"), float("nan")
    candidates = [0.0] + [float(abs(p)) for p in poles]
    gains = [_sigma_max(A, B, C, D, w) for w in candidates]
    k = int(np.argmax(gains))
    lb, w_peak = max(gains[k], float(np.linalg.norm(D, 2))), candidates[k]
    if not np.isfinite(lb):
        raise ParameterError("arguments `A`, `B`, `C`, `D`: the frequency response "
                             "overflows double precision (check the units)", argument="A")
    if lb == 0.0:
        return 0.0, 0.0
    for _ in range(max_iter):
        w = hamiltonian_imaginary_frequencies(A, B, C, D, (1.0 + 2.0 * rtol) * lb)
        if w.size == 0:
            return lb, w_peak
        mids = 0.5 * (w[:-1] + w[1:]) if w.size > 1 else w
        g = [_sigma_max(A, B, C, D, m) for m in mids]
        j = int(np.argmax(g))
        if g[j] <= lb:
            return lb, w_peak
        lb, w_peak = g[j], float(mids[j])
    raise ConvergenceError(f"Hinf norm iteration did not converge in {max_iter} steps",
                           argument="max_iter", best=lb)


def _realization(*mats: ArrayLike) -> tuple[Array, ...]:
    """``A, B, C, D`` as finite real 2-D arrays of agreeing shapes (n x n, n x m,
    p x n, p x m), else a `ShapeError` / `NonFiniteError` naming the matrix."""
    out = []
    for name, a in zip("ABCD", mats):
        arr = np.atleast_2d(finite_array(name, a))
        if arr.ndim != 2:
            raise ShapeError(f"argument `{name}` must be a matrix, got shape {arr.shape}",
                             argument=name)
        out.append(arr)
    A, B, C, D = out
    n = A.shape[0]
    want = {"A": (n, n), "B": (n, B.shape[1]), "C": (C.shape[0], n),
            "D": (C.shape[0], B.shape[1])}
    for name, arr in zip("ABCD", out):
        if arr.shape != want[name]:
            raise ShapeError(f"argument `{name}` has shape {arr.shape}, expected "
                             f"{want[name]} (A n x n, B n x m, C p x n, D p x m)",
                             argument=name)
    return A, B, C, D


def closed_loop(plant: Plant, K: Array) -> tuple[Array, Array, Array, Array, Array]:
    """``(A_cl, B2, C_cl, D12, K~ C2)`` of ``u = K y_o`` (7.8-7.10), ``u = K~ C2 x``."""
    p = K.shape[1]
    M = np.eye(p) - plant.D21 @ K
    Kb = K @ np.linalg.inv(M)  # K (I - D21 K)^-1
    F = Kb @ plant.C2
    return plant.A + plant.B1 @ F, plant.B2, plant.C1 + plant.D11 @ F, plant.D12, F


@dataclass
class Verification:
    """Figures of `verify_design` (negative eigenvalues are good)."""

    lmi_hinf_max_eig: float
    lmi_h2_max_eig: float | None
    x1_min_eig: float
    closed_loop_max_real: float
    hinf_norm: float
    hinf_peak_rad_s: float
    gamma: float
    hamiltonian_at_gamma_imaginary: int
    h2_cost: float | None
    j0: float | None
    failed: list[str] = field(default_factory=list)

    def as_dict(self) -> dict[str, Any]:
        """The figures as a plain dict."""
        return asdict(self)


def _rel_max_eig(L: Array, d: Array, R: Array | None = None) -> float:
    """Largest eigenvalue of ``R D L D R^T`` (``D = diag(d)``) over its spectral radius."""
    Ls = d[:, None] * L * d
    if R is not None:
        Ls = R @ Ls @ R.T
    Ls = 0.5 * (Ls + Ls.T)
    eig = np.linalg.eigvalsh(Ls)
    return float(eig.max() / max(np.abs(eig).max(), np.finfo(float).tiny))


def verify_design(plant: Plant, scaling: Scaling, v_scaled: Variables, K: Array,
                  gamma: float, mode: str, x0: Array | None = None) -> Verification:
    """Verify a design (see the module docstring); raise if any check fails.

    Raises
    ------
    DesignVerificationError
        With ``checks`` naming the failed checks and ``verification`` the figures.
    """
    n, m, q, r, p = plant.dims
    v = unscale_variables(v_scaled, scaling)
    data0: LMIData = plant_data(plant)
    e_hinf = _rel_max_eig(lmi_hinf(data0, v), congruence_hinf(scaling, q, r))
    data_s = scale(plant, scaling)
    e_h2 = (_rel_max_eig(lmi_h2(data0, v), congruence_h2(scaling), h2_normalizer(data_s))
            if mode == "mixed" else None)
    X1s = v_scaled.X1(data_s)
    x1_min = float(np.linalg.eigvalsh(0.5 * (X1s + X1s.T)).min()
                   / max(np.abs(np.linalg.eigvalsh(0.5 * (X1s + X1s.T))).max(), 1e-300))
    Acl, Bcl, Ccl, Dcl, F = closed_loop(plant, K)
    t = scaling.t
    # Transfer functions are invariant under the state similarity x = T x_s.
    As, Bs, Cs = Acl * t / t[:, None], Bcl / t[:, None], Ccl * t
    max_real = float(np.linalg.eigvals(As).real.max())
    norm, w_peak, n_imag = float("inf"), float("nan"), -1
    failed = []
    if max_real < 0:
        try:
            norm, w_peak = hinf_norm(As, Bs, Cs / scaling.sc, Dcl / scaling.sc)
            norm *= scaling.sc
        except ConvergenceError:
            failed.append("hinf_norm_converged")
        if gamma > np.linalg.norm(Dcl, 2):  # else the Hamiltonian is undefined: n_imag = -1
            n_imag = int(hamiltonian_imaginary_frequencies(
                As, Bs, Cs / scaling.sc, Dcl / scaling.sc, gamma / scaling.sc).size)
    h2_cost = j0 = None
    if x0 is not None and max_real < 0:
        xs0 = np.asarray(x0, dtype=np.float64) / t
        Fs = F * t
        Q = t[:, None] * plant.S1 * t + Fs.T @ plant.S2 @ Fs
        P = sla.solve_continuous_lyapunov(As.T, -Q)
        h2_cost = float(xs0 @ P @ xs0)
        j0 = float(scaling.sc ** 2 * xs0 @ np.linalg.solve(X1s, xs0))
    if not e_hinf < 0:
        failed.append("lmi_7.22")
    if e_h2 is not None and not e_h2 < 0:
        failed.append("lmi_7.27")
    if not x1_min > 0:
        failed.append("X1>0")
    if not max_real < 0:
        failed.append("closed_loop_stable")
    if not norm <= gamma:
        failed.append("hinf_norm<=gamma")
    if n_imag != 0:
        failed.append("hamiltonian_at_gamma")
    if mode == "mixed" and h2_cost is not None and j0 is not None and not h2_cost <= j0:
        failed.append("h2_cost<=J0")
    ver = Verification(lmi_hinf_max_eig=e_hinf, lmi_h2_max_eig=e_h2, x1_min_eig=x1_min,
                       closed_loop_max_real=max_real, hinf_norm=float(norm),
                       hinf_peak_rad_s=float(w_peak), gamma=float(gamma),
                       hamiltonian_at_gamma_imaginary=n_imag, h2_cost=h2_cost, j0=j0,
                       failed=failed)
    if failed:
        raise DesignVerificationError(
            f"design failed verification: {', '.join(failed)} ({ver.as_dict()})",
            checks=failed, verification=ver)
    return ver

