"""H2/LQG design of a nominal (active) controller for a structure with dampers, after
Dyke, Spencer, Sain & Carlson (1996), "Modeling and control of magnetorheological
dampers for seismic response reduction", Smart Mater. Struct. 5: 565-575.

The structure in relative coordinates (4.12, 4.15), ``z = [q; q']``:

.. math::

    \\dot z = A z + B f + E a_g, \\quad
    A = \\begin{bmatrix} 0 & I \\\\ -M^{-1}K & -M^{-1}C \\end{bmatrix}, \\;
    B = \\begin{bmatrix} 0 \\\\ M^{-1} G_s \\end{bmatrix}, \\;
    E = \\begin{bmatrix} 0 \\\\ -L_s \\end{bmatrix},

with ``f`` the damper forces as applied (positive resisting a positive elongation
velocity, ``G_s = -D_s^T``). The measurements are the absolute floor accelerations
``y = C_y z + D_y f`` (``C_y = [-M^{-1}K, -M^{-1}C]``, ``D_y = M^{-1}G_s``) and the
damper forces ``f`` (a known input of the estimator).

- Regulator: the continuous LQR gain ``K`` minimizing
  ``int (z^T Q z + 2 z^T N f + f^T R f) dt`` (``solve_continuous_are``, ``N = 0`` by
  default), ``K = R^-1 (B^T P + N^T)``, ``f_c = -K zhat``; or, with
  ``regulator="discrete"``, the sampled-data regulator of the same cost over the
  zero-order-hold model (the cost integrated exactly over each period, Van Loan 1978,
  and the discrete Riccati equation).
  Defaults: ``Q = q_drift D_r^T diag(k_s)^2 D_r`` (the squared story shears
  ``k_s,i d_i``, ``D_r`` the drift matrix, ``k_s`` the story stiffnesses) plus
  ``q_disp diag(k_s)^2`` on the displacements, ``R = r I``: the ratio
  ``q_drift / r`` weighs story shear against damper force, both in N.
- Estimator: the discrete Kalman filter of the model sampled (zero-order hold) at the
  controller period, with the ground acceleration as white process noise of unit
  spectral density and acceleration noise of density ``1 / gamma``, Dyke et al.'s
  ``gamma = S_ag / R_v = 25`` (``solve_discrete_are``), in current-estimate form:
  ``zhat_k = zbar_k + L (y_k - C_y zbar_k - D_y f_k)``,
  ``zbar_{k+1} = Phi zhat_k + Gamma f_k``. Any other set of sensors (floor
  accelerations, drifts, damper strokes...) with per-channel noise intensities is
  `mrctl.controllers.kalman.kalman_design`'s, chosen by ``sensors`` and ``noise``;
  ``force="commanded"`` estimates with the controller's own forces (an ideal actuator)
  instead of measured ones.

The compensator from ``[acc; force]`` to ``f_c`` is returned as a discrete
``(A, B, C, D)`` for `mrctl.controllers.LinearFeedback`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._typing import FloatArray
from ..exceptions import InfeasibleDesign, NonFiniteError, ParameterError, SettingError, ShapeError
from ..structures import Structure
from .kalman import KalmanDesign, estimator_matrices, kalman_design

__all__ = ["StructureModel", "structure_model", "story_stiffness", "lqr_gain", "LqrDesign",
           "lqr_design", "kalman_gain", "LqgDesign", "lqg_design", "REGULATORS"]

#: Regulator designs of `lqr_design`.
REGULATORS = ("continuous", "discrete")


@dataclass(frozen=True)
class StructureModel:
    """``z' = A z + B f + E a_g`` of a structure in relative coordinates, ``z = [q; q']``,
    and the absolute-acceleration output ``acc = C_y z + D_y f``."""

    A: NDArray[np.float64]
    B: NDArray[np.float64]
    E: NDArray[np.float64]
    C_y: NDArray[np.float64]
    D_y: NDArray[np.float64]


def structure_model(structure: Structure) -> StructureModel:
    """The first-order model of ``structure`` (relative coordinates, 4.15).

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> m = structure_model(presets.three_story())
    >>> m.A.shape, m.B.shape, float(m.E[3, 0])
    ((6, 6), (6, 1), -1.0)
    """
    if not isinstance(structure, Structure):
        raise ParameterError("argument `structure` must be a mrctl.structures.Structure",
                             argument="structure")
    if structure.coordinates != "relative":
        raise ParameterError("argument `structure` must be in relative coordinates (4.15)",
                             argument="structure")
    n = structure.n_dof
    Minv = np.linalg.inv(structure.M)
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-Minv @ structure.K, -Minv @ structure.C]])
    B = np.vstack([np.zeros((n, structure.n_dampers)), Minv @ structure.G_s])
    E = np.concatenate([np.zeros(n), -np.asarray(structure.L_s, float)])[:, None]
    return StructureModel(A=A, B=B, E=E, C_y=A[n:, :].copy(), D_y=B[n:, :].copy())


def story_stiffness(structure: Structure) -> NDArray[np.float64]:
    """Story stiffnesses ``k_s``: the diagonal of ``D_r^{-T} K D_r^{-1}`` (exactly the
    story springs of a shear building, ``K = D_r^T diag(k_s) D_r``), N/m.

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> story_stiffness(presets.six_story()).round(1)
    array([27300., 27300., 27300., 27300., 27300., 27300.])
    """
    Dr = np.asarray(structure.drift_matrix, float)
    Dinv = np.linalg.inv(Dr)
    return np.abs(np.diag(Dinv.T @ structure.K @ Dinv))


def _weights(structure: Structure, q_drift: float, q_disp: float, r: float,
             Q: ArrayLike | None, R: ArrayLike | None,
             N: ArrayLike | None) -> tuple[FloatArray, FloatArray, FloatArray | None]:
    """The validated ``(Q, R, N)`` (``N`` None when not given)."""
    n, n_d = structure.n_dof, structure.n_dampers
    if Q is None:
        for name, w in (("q_drift", q_drift), ("q_disp", q_disp)):
            if not (np.isfinite(w) and w >= 0):
                raise ParameterError(f"argument `{name}` = {w!r}: must be finite and >= 0",
                                     argument=name)
        if q_drift == 0 and q_disp == 0:
            raise ParameterError("arguments `q_drift` and `q_disp` are both 0: nothing to "
                                 "regulate", argument="q_drift")
        ks = np.diag(story_stiffness(structure))
        Dr = np.asarray(structure.drift_matrix, float)
        Qq = q_drift * Dr.T @ ks @ ks @ Dr + q_disp * ks @ ks
        import scipy.linalg as sla  # on first use: slow to import

        Q = sla.block_diag(Qq, np.zeros((n, n)))
    else:
        Q = np.asarray(Q, float)
        if Q.shape != (2 * n, 2 * n):
            raise ShapeError(f"argument `Q` has shape {Q.shape}, expected {(2 * n, 2 * n)}",
                             argument="Q")
        if not np.all(np.isfinite(Q)):
            raise NonFiniteError("argument `Q` holds NaN or infinity", argument="Q")
        if not np.allclose(Q, Q.T) or np.linalg.eigvalsh(0.5 * (Q + Q.T)).min() < -1e-12 * (
                np.abs(Q).max() or 1.0):
            raise ParameterError("argument `Q` must be symmetric positive semidefinite",
                                 argument="Q")
    if R is None:
        if not (np.isfinite(r) and r > 0):
            raise ParameterError(f"argument `r` = {r!r}: must be finite and > 0",
                                 argument="r")
        R = r * np.eye(n_d)
    else:
        R = np.atleast_2d(np.asarray(R, float))
        if R.shape != (n_d, n_d):
            raise ShapeError(f"argument `R` has shape {R.shape}, expected {(n_d, n_d)}",
                             argument="R")
        if not np.all(np.isfinite(R)):
            raise NonFiniteError("argument `R` holds NaN or infinity", argument="R")
        if not np.allclose(R, R.T) or np.linalg.eigvalsh(0.5 * (R + R.T)).min() <= 0:
            raise ParameterError("argument `R` must be symmetric positive definite",
                                 argument="R")
    if N is not None:
        N = np.asarray(N, float)
        if N.ndim == 1 and n_d == 1:
            N = N[:, None]
        if N.shape != (2 * n, n_d):
            raise ShapeError(f"argument `N` has shape {N.shape}, expected {(2 * n, n_d)}",
                             argument="N")
        if not np.all(np.isfinite(N)):
            raise NonFiniteError("argument `N` holds NaN or infinity", argument="N")
        # z'Qz + 2z'Nf + f'Rf >= 0 for all (z, f): the Schur complement Q - N R^-1 N^T.
        schur = Q - N @ np.linalg.solve(R, N.T)
        if np.linalg.eigvalsh(0.5 * (schur + schur.T)).min() < -1e-9 * (np.abs(Q).max() or 1.0):
            raise ParameterError("argument `N`: the cost z'Qz + 2z'Nf + f'Rf must be "
                                 "nonnegative (Q - N R^-1 N^T positive semidefinite)",
                                 argument="N")
    return np.asarray(Q, float), np.asarray(R, float), N


def lqr_gain(structure: Structure, *, q_drift: float = 1.0, q_disp: float = 0.0,
             r: float = 1.0, Q: ArrayLike | None = None, R: ArrayLike | None = None,
             N: ArrayLike | None = None) -> tuple[FloatArray, FloatArray,
                                                NDArray[np.float64]]:
    """The continuous LQR gain ``K`` (``f_c = -K z``) and its weights ``(K, Q, R)``.

    Parameters
    ----------
    structure : mrctl.structures.Structure
    q_drift, q_disp : float
        Weights (>= 0, not both 0) on the squared story shears ``k_s,i d_i`` and on
        ``k_s,i q_i`` (N^2); ignored when ``Q`` is given.
    r : float
        Weight (> 0) on the squared damper forces (N^2); ignored when ``R`` is given.
    Q, R : ndarray, optional
        Full weights: ``Q (2n, 2n)`` symmetric positive semidefinite, ``R (n_d, n_d)``
        symmetric positive definite.
    N : ndarray, optional
        Cross weight ``(2n, n_d)`` of ``2 z^T N f`` (``Q - N R^-1 N^T`` positive
        semidefinite); none by default.

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> K, Q, R = lqr_gain(presets.three_story())
    >>> K.shape
    (1, 6)
    """
    d = lqr_design(structure, q_drift=q_drift, q_disp=q_disp, r=r, Q=Q, R=R, N=N)
    return d.K, d.Q, d.R


@dataclass(frozen=True, eq=False)
class LqrDesign:
    """A linear-quadratic regulator ``f = -K z`` of the structure.

    Attributes
    ----------
    K : ndarray, shape (n_d, 2n)
        The gain.
    P : ndarray, shape (2n, 2n)
        The Riccati solution (continuous, or discrete for ``regulator="discrete"``).
    Q, R, N : ndarray
        The weights of ``z'Qz + 2z'Nf + f'Rf`` (``N`` zero when not given).
    Q_d, R_d, N_d : ndarray or None
        The cost integrated over one period (discrete regulator only).
    Phi, Gamma : ndarray or None
        The zero-order-hold model (discrete regulator only).
    regulator : str
        ``"continuous"`` or ``"discrete"``.
    period : float or None
        Sampling period of the discrete regulator (s).
    poles : ndarray
        Closed-loop poles: eigenvalues of ``A - B K`` (continuous, rad/s) or of
        ``Phi - Gamma K`` (discrete, inside the unit circle).
    """

    K: NDArray[np.float64]
    P: NDArray[np.float64]
    Q: NDArray[np.float64]
    R: NDArray[np.float64]
    N: NDArray[np.float64]
    regulator: str = "continuous"
    period: float | None = None
    Q_d: NDArray[np.float64] | None = None
    R_d: NDArray[np.float64] | None = None
    N_d: NDArray[np.float64] | None = None
    Phi: NDArray[np.float64] | None = None
    Gamma: NDArray[np.float64] | None = None
    poles: NDArray[np.complex128] | None = None


def _sampled_cost(model: StructureModel, W: NDArray[np.float64],
                  period: float) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``(Phi, Gamma, W_d)``: the ZOH model and ``W_d = int_0^T e^{F^T t} W e^{F t} dt``
    with ``F = [[A, B], [0, 0]]`` (Van Loan 1978, Theorem 1). ``W_d`` is linear in
    ``W``: it is computed for ``W / max|W|`` (so the weights' scale does not drive the
    matrix exponential's squarings) and scaled back."""
    nz, n_d = model.B.shape
    m = nz + n_d
    F = np.zeros((m, m))
    F[:nz, :nz], F[:nz, nz:] = model.A, model.B
    scale = float(np.abs(W).max()) or 1.0
    big = np.zeros((2 * m, 2 * m))
    big[:m, :m], big[:m, m:], big[m:, m:] = -F.T, W / scale, F
    import scipy.linalg as sla  # on first use: slow to import

    e = sla.expm(big * period)
    Wd = scale * (e[m:, m:].T @ e[:m, m:])
    Phi, Gamma, _ = _zoh(model, period)
    return Phi, Gamma, 0.5 * (Wd + Wd.T)


def lqr_design(structure: Structure, *, q_drift: float = 1.0, q_disp: float = 0.0,
               r: float = 1.0, Q: ArrayLike | None = None, R: ArrayLike | None = None,
               N: ArrayLike | None = None, regulator: str = "continuous",
               period: float | None = None) -> LqrDesign:
    """The LQR of ``structure`` with its Riccati solution and poles.

    Weights as `lqr_gain`. ``regulator="discrete"`` designs the sampled-data regulator
    at ``period`` (s): the continuous cost integrated exactly over each period with the
    forces held, ``sum_k [z_k; f_k]^T W_d [z_k; f_k]``, minimized on the ZOH model by
    the discrete Riccati equation; it tends to the continuous one as ``period -> 0``.

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> s = presets.three_story()
    >>> c, d = lqr_design(s), lqr_design(s, regulator="discrete", period=1e-3)
    >>> bool(np.abs(d.poles).max() < 1), bool(c.poles.real.max() < 0)
    (True, True)
    """
    if regulator not in REGULATORS:
        raise SettingError(f"argument `regulator` = {regulator!r}: expected one of "
                           f"{', '.join(REGULATORS)}", argument="regulator")
    model = structure_model(structure)
    Q, R, N_given = _weights(structure, q_drift, q_disp, r, Q, R, N)
    N = np.zeros(model.B.shape) if N_given is None else N_given
    import scipy.linalg as sla  # on first use: slow to import

    if regulator == "continuous":
        try:
            P = sla.solve_continuous_are(model.A, model.B, Q, R,
                                         s=None if N_given is None else N)
        except (np.linalg.LinAlgError, ValueError) as e:
            raise InfeasibleDesign(f"LQR Riccati equation has no stabilizing solution: {e}",
                                   argument="Q") from None
        if N_given is None:
            K = np.linalg.solve(R, model.B.T @ P)
        else:
            K = np.linalg.solve(R, model.B.T @ P + N.T)
        return LqrDesign(K=K, P=P, Q=Q, R=R, N=N, poles=np.linalg.eigvals(model.A - model.B @ K)
                         .astype(np.complex128))
    if period is None or not (np.isfinite(period) and period > 0):
        raise SettingError(f"argument `period` = {period!r}: the discrete regulator needs a "
                           "finite period > 0", argument="period")
    nz = model.A.shape[0]
    W = np.block([[Q, N], [N.T, R]])
    Phi, Gamma, Wd = _sampled_cost(model, W, period)
    Qd, Nd, Rd = Wd[:nz, :nz], Wd[:nz, nz:], Wd[nz:, nz:]
    try:
        P = sla.solve_discrete_are(Phi, Gamma, Qd, Rd, s=Nd)
    except (np.linalg.LinAlgError, ValueError) as e:
        raise InfeasibleDesign(f"discrete LQR Riccati equation has no stabilizing solution: "
                               f"{e}", argument="Q") from None
    K = np.linalg.solve(Rd + Gamma.T @ P @ Gamma, Gamma.T @ P @ Phi + Nd.T)
    return LqrDesign(K=K, P=P, Q=Q, R=R, N=N, regulator="discrete", period=float(period),
                     Q_d=Qd, R_d=Rd, N_d=Nd, Phi=Phi, Gamma=Gamma,
                     poles=np.linalg.eigvals(Phi - Gamma @ K).astype(np.complex128))


def _zoh(model: StructureModel, period: float) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``Phi, Gamma`` (ZOH of ``f``) and the process noise covariance ``Q_d`` of a
    unit-density white ``a_g`` over one period (Van Loan 1978)."""
    nz, n_d = model.B.shape
    big = np.zeros((nz + n_d, nz + n_d))
    big[:nz, :nz], big[:nz, nz:] = model.A, model.B
    import scipy.linalg as sla  # on first use: slow to import

    e = sla.expm(big * period)
    Phi, Gamma = e[:nz, :nz], e[:nz, nz:]
    vl = np.zeros((2 * nz, 2 * nz))
    vl[:nz, :nz] = -model.A
    vl[:nz, nz:] = model.E @ model.E.T
    vl[nz:, nz:] = model.A.T
    ev = sla.expm(vl * period)
    Qd = Phi @ ev[:nz, nz:]
    return Phi, Gamma, 0.5 * (Qd + Qd.T)


def kalman_gain(structure: Structure, period: float, *,
                gamma: float = 25.0) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The discrete Kalman gain ``L`` of the current estimate from the floor
    accelerations, with ``Phi, Gamma`` of the sampled model: ``(L, Phi, Gamma)``.

    ``gamma`` (> 0) is the ratio of the ground-acceleration spectral density to the
    acceleration-noise one (Dyke et al. 1996: 25). Any other sensor set:
    `mrctl.controllers.kalman.kalman_design`.

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> L, Phi, Gamma = kalman_gain(presets.three_story(), 1e-3)
    >>> L.shape
    (6, 3)
    """
    if not (np.isfinite(period) and period > 0):
        raise ParameterError(f"argument `period` = {period!r}: must be finite and > 0",
                             argument="period")
    kf = kalman_design(structure, period, gamma=gamma)
    return kf.L, kf.Phi, kf.Gamma


@dataclass(frozen=True, eq=False)
class LqgDesign:
    """A discrete LQG compensator ``y -> f_c`` and its parts.

    Attributes
    ----------
    A, B, C, D : ndarray
        ``zbar_{k+1} = A zbar_k + B y_k``, ``f_c = C zbar_k + D y_k``; by default
        ``y = [acc_1 .. acc_n, f_1 .. f_nd]``.
    outputs : list of (str, int)
        The measured outputs in the order of ``y``.
    K : ndarray
        LQR gain (``f_c = -K zhat``).
    L : ndarray
        Kalman gain (current estimate).
    Q, R : ndarray
        LQR weights.
    period : float
        Sampling period (s).
    N : ndarray
        LQR cross weight (zero unless given).
    P : ndarray
        The regulator's Riccati solution.
    lqr : mrctl.controllers.lqg.LqrDesign
        The regulator (gain, Riccati solution, poles).
    kalman : mrctl.controllers.kalman.KalmanDesign
        The filter (sensors, gain, error covariances, noise covariances, poles).
    """

    A: NDArray[np.float64]
    B: NDArray[np.float64]
    C: NDArray[np.float64]
    D: NDArray[np.float64]
    outputs: list[tuple[str, int]]
    K: NDArray[np.float64]
    L: NDArray[np.float64]
    Q: NDArray[np.float64]
    R: NDArray[np.float64]
    period: float
    N: NDArray[np.float64] | None = None
    P: NDArray[np.float64] | None = None
    lqr: LqrDesign | None = None
    kalman: KalmanDesign | None = None

    @property
    def regulator_poles(self) -> NDArray[np.complex128]:
        """Poles of the regulated state feedback (see `LqrDesign.poles`)."""
        if self.lqr is None:
            raise ParameterError("this LqgDesign holds no regulator design (`lqr`)",
                                 argument="lqr")
        if self.lqr.poles is None:
            raise ParameterError("this LqgDesign's regulator holds no poles", argument="lqr")
        return self.lqr.poles

    @property
    def estimator_poles(self) -> NDArray[np.complex128]:
        """Poles of the estimation error, ``eig(Phi (I - L C_m))``."""
        if self.kalman is None:
            raise ParameterError("this LqgDesign holds no filter design (`kalman`)",
                                 argument="kalman")
        return self.kalman.poles

    @property
    def compensator_poles(self) -> NDArray[np.complex128]:
        """Poles of the discrete compensator, ``eig(A)``."""
        return np.linalg.eigvals(self.A).astype(np.complex128)


def lqg_design(structure: Structure, period: float = 1e-3, *, q_drift: float = 1.0,
               q_disp: float = 0.0, r: float = 1.0, Q: ArrayLike | None = None,
               R: ArrayLike | None = None, gamma: float = 25.0, N: ArrayLike | None = None,
               regulator: str = "continuous", sensors: Any = None, noise: Any = None,
               S_ag: float = 1.0,
               force: str = "measured") -> LqgDesign:
    """The LQG compensator of ``structure`` at ``period`` (see the module docstring).

    Parameters
    ----------
    structure : mrctl.structures.Structure
        Relative coordinates.
    period : float
        Controller period (s).
    q_drift, q_disp, r, Q, R, N
        Regulator weights of ``z'Qz + 2z'Nf + f'Rf`` (see `lqr_gain`).
    regulator : {"continuous", "discrete"}
        The continuous LQR gain, or the sampled-data one at ``period``
        (`lqr_design`).
    sensors, noise, S_ag, gamma, force
        The Kalman filter (`mrctl.controllers.kalman.kalman_design`): default every
        floor's absolute acceleration with noise ``S_ag / gamma`` and the measured
        damper forces as known input (Dyke et al. 1996).

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> d = lqg_design(presets.three_story())
    >>> d.A.shape, d.B.shape, d.C.shape, d.D.shape
    ((6, 6), (6, 4), (1, 6), (1, 4))
    >>> bool(np.abs(np.linalg.eigvals(d.A)).max() < 1)
    True

    Over the first-floor acceleration and the damper's stroke, with the cross weight of
    the damper force against the first-story velocity:

    >>> s = presets.three_story()
    >>> N = np.zeros((6, 1)); N[3, 0] = 10.0
    >>> d = lqg_design(s, sensors=[("acc", 0), ("stroke", 0)],
    ...                noise={"acc": 0.04, "stroke": 1e-9}, N=N)
    >>> d.outputs
    [('acc', 0), ('q', 0), ('force', 0)]
    >>> bool(np.abs(d.estimator_poles).max() < 1)
    True
    """
    if not (np.isfinite(period) and period > 0):
        raise ParameterError(f"argument `period` = {period!r}: must be finite and > 0",
                             argument="period")
    lqr = lqr_design(structure, q_drift=q_drift, q_disp=q_disp, r=r, Q=Q, R=R, N=N,
                     regulator=regulator, period=period)
    kf = kalman_design(structure, period, sensors=sensors, noise=noise, S_ag=S_ag,
                       gamma=gamma, force=force)
    K = lqr.K
    Ae, Be, Ce, De, outputs = estimator_matrices(kf, K)
    return LqgDesign(A=Ae, B=Be, C=-K @ Ce, D=-K @ De, outputs=outputs, K=K, L=kf.L,
                     Q=lqr.Q, R=lqr.R, period=float(period), N=lqr.N, P=lqr.P, lqr=lqr,
                     kalman=kf)
