r"""A discrete Kalman filter of a structure over a chosen set of sensors.

The structure in relative coordinates (`mrctl.controllers.lqg.structure_model`),
``z = [q; q']``, sampled at the controller period ``T`` with the damper forces held
(zero-order hold) and the ground acceleration as white process noise of intensity
``S_ag`` ((m/s^2)^2 s):

.. math::

    z_{k+1} = \Phi z_k + \Gamma f_k + w_k, \qquad
    y_k = C_m z_k + D_m f_k + v_k,

``Q_d = E[w w^T] = S_ag \int_0^T e^{A t} E E^T e^{A^T t} dt`` (Van Loan 1978) and
``R_d = diag(V_i) / T`` for measurement noise of intensity ``V_i`` per channel (white
noise seen through a sampler; the clipped-optimal design of Dyke et al. 1996 has
``S_ag / V = gamma = 25`` on the accelerations). The sensors are, per floor ``i``
(0-based) or damper ``j``:

- ``("acc", i)``: absolute acceleration (``C_y z + D_y f``), m/s^2;
- ``("drift", i)``, ``("q", i)``, ``("qd", i)``: story drift, relative displacement
  and velocity;
- ``("stroke", j)``, ``("stroke_velocity", j)``: the damper's elongation ``D_s,j q``
  and its rate (read in the loop as the combination of the floors' ``q``, ``q'``).

The damper forces ``f`` are a known input: measured (``force="measured"``, the
semiactive case: the loop's force sensors) or the controller's own command
(``force="commanded"``, an ideal actuator; then there is no force sensor and the force
acting at a sample is the command held since the previous one).

The filter is in current-estimate form (``L`` from the discrete Riccati equation,
``P`` the a-priori error covariance):

.. math::

    \hat z_k = \bar z_k + L (y_k - C_m \bar z_k - D_m f_k), \quad
    \bar z_{k+1} = \Phi \hat z_k + \Gamma f_k, \quad
    L = P C_m^T (C_m P C_m^T + R_d)^{-1},

whose error obeys ``e_{k+1} = Phi (I - L C_m) e_k`` (the estimator poles).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._typing import FloatArray
from ..exceptions import InfeasibleDesign, NonFiniteError, ParameterError, SettingError, ShapeError
from ..structures import Structure

__all__ = ["SENSORS", "FORCE_INPUTS", "KalmanDesign", "kalman_design", "estimator_matrices",
           "sensor_model", "sampled_model"]

#: Sensor kinds, per floor (``acc``, ``drift``, ``q``, ``qd``) or per damper.
SENSORS = ("acc", "drift", "q", "qd", "stroke", "stroke_velocity")

#: Where the estimator takes the damper forces from.
FORCE_INPUTS = ("measured", "commanded")


@dataclass(frozen=True, eq=False)
class KalmanDesign:
    """A discrete Kalman filter and its parts (see the module docstring).

    Attributes
    ----------
    sensors : list of (str, int)
        The sensors, in the order of the rows of ``C_m``.
    L : ndarray, shape (2n, n_s)
        Gain of the current estimate.
    P : ndarray, shape (2n, 2n)
        A-priori error covariance (the discrete Riccati equation's solution).
    P_post : ndarray, shape (2n, 2n)
        A-posteriori error covariance ``(I - L C_m) P``.
    Phi, Gamma, C_m, D_m : ndarray
        The sampled model and the sensors' output matrices.
    Q_d, R_d : ndarray
        Process and measurement noise covariances of one sample.
    channels : list of (str, int)
        The measured outputs of the loop the sensors are read from (a stroke reads the
        floors' ``q``), in the order of ``S``'s columns.
    S : ndarray, shape (n_s, len(channels))
        ``y = S y_loop``.
    force : str
        One of `FORCE_INPUTS`.
    period : float
        Sampling period (s).
    """

    sensors: list[tuple[str, int]]
    L: NDArray[np.float64]
    P: NDArray[np.float64]
    P_post: NDArray[np.float64]
    Phi: NDArray[np.float64]
    Gamma: NDArray[np.float64]
    C_m: NDArray[np.float64]
    D_m: NDArray[np.float64]
    Q_d: NDArray[np.float64]
    R_d: NDArray[np.float64]
    channels: list[tuple[str, int]]
    S: NDArray[np.float64]
    force: str
    period: float

    @property
    def poles(self) -> NDArray[np.complex128]:
        """Estimator poles: the eigenvalues of ``Phi (I - L C_m)`` (inside the unit
        circle)."""
        nz = self.Phi.shape[0]
        return np.linalg.eigvals(self.Phi @ (np.eye(nz) - self.L @ self.C_m)).astype(np.complex128)


def _sensors(sensors: Any, n: int, n_d: int) -> list[tuple[str, int]]:
    out = []
    try:
        items = list(sensors)
    except TypeError:
        raise SettingError("argument `sensors` must be a sequence of (kind, index)",
                           argument="sensors") from None
    if not items:
        raise SettingError("argument `sensors` is empty", argument="sensors")
    for item in items:
        try:
            kind, index = item
        except (TypeError, ValueError):
            raise SettingError(f"argument `sensors` item {item!r} must be (kind, index)",
                               argument="sensors") from None
        if kind not in SENSORS:
            raise SettingError(f"argument `sensors` has {kind!r}: expected one of "
                               f"{', '.join(SENSORS)}", argument="sensors")
        size = n_d if kind.startswith("stroke") else n
        if isinstance(index, bool) or int(index) != index or not 0 <= index < size:
            what = "damper" if kind.startswith("stroke") else "floor"
            raise SettingError(f"argument `sensors` item {item!r}: {what} index must be in "
                               f"0..{size - 1}", argument="sensors")
        if (kind, int(index)) in out:
            raise SettingError(f"argument `sensors` repeats {item!r}", argument="sensors")
        out.append((kind, int(index)))
    return out


def sensor_model(structure: Structure, sensors: Sequence[tuple[str, int]]
                 ) -> tuple[FloatArray, FloatArray, list[tuple[str, int]], FloatArray]:
    """``(C_m, D_m, channels, S)`` of ``sensors`` (see `KalmanDesign`).

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> C, D, ch, S = sensor_model(presets.three_story(), [("acc", 2), ("stroke", 0)])
    >>> C.shape, ch
    ((2, 6), [('acc', 2), ('q', 0)])
    """
    from .lqg import structure_model

    model = structure_model(structure)
    n, n_d = structure.n_dof, structure.n_dampers
    sensors = _sensors(sensors, n, n_d)
    T = np.asarray(structure.drift_matrix, float)
    D_s = np.asarray(structure.D_s, float)
    Z, I = np.zeros(n), np.eye(n)
    rows_c, rows_d, combos = [], [], []
    for kind, i in sensors:
        zero_f = np.zeros(n_d)
        if kind == "acc":
            rows_c.append(model.C_y[i])
            rows_d.append(model.D_y[i])
            combos.append({("acc", i): 1.0})
            continue
        rows_d.append(zero_f)
        if kind == "drift":
            rows_c.append(np.concatenate([T[i], Z]))
            combos.append({("drift", i): 1.0})
        elif kind in ("q", "qd"):
            rows_c.append(np.concatenate([I[i], Z] if kind == "q" else [Z, I[i]]))
            combos.append({(kind, i): 1.0})
        else:
            base = "q" if kind == "stroke" else "qd"
            row = D_s[i]
            rows_c.append(np.concatenate([row, Z] if base == "q" else [Z, row]))
            combos.append({(base, int(k)): float(row[k]) for k in np.flatnonzero(row)})
    channels: list[tuple[str, int]] = []
    for c in combos:
        channels += [key for key in c if key not in channels]
    S = np.zeros((len(sensors), len(channels)))
    for r, c in enumerate(combos):
        for key, w in c.items():
            S[r, channels.index(key)] = w
    return np.array(rows_c), np.array(rows_d), channels, S


def sampled_model(structure: Structure, period: float,
                  S_ag: float = 1.0) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``(Phi, Gamma, Q_d)``: the model sampled at ``period`` with the forces held and
    the process noise covariance of a white ground acceleration of intensity ``S_ag``
    (Van Loan 1978)."""
    from .lqg import _zoh, structure_model

    Phi, Gamma, Qd = _zoh(structure_model(structure), period)
    return Phi, Gamma, Qd * S_ag


def _noise(noise: Any, sensors: list[tuple[str, int]], S_ag: float, gamma: float,
           period: float) -> NDArray[np.float64]:
    """``R_d = diag(V_i) / T`` from the intensities ``V_i``: a float for all, a sequence
    per sensor or a dict kind -> float; the default is ``S_ag / gamma`` for
    accelerations (Dyke et al. 1996) and required for the other kinds."""
    kinds = [k for k, _ in sensors]
    if noise is None:
        other = sorted({k for k in kinds if k != "acc"})
        if other:
            raise ParameterError(f"argument `noise` is needed for the {', '.join(other)} "
                                 "sensors (intensities in their units^2 s)", argument="noise")
        return np.diag(np.full(len(sensors), S_ag / (gamma * period)))
    if isinstance(noise, Mapping):
        missing = sorted(set(kinds) - set(noise))
        if missing or set(noise) - set(SENSORS):
            raise ParameterError(f"argument `noise` must give every sensor kind used "
                                 f"({', '.join(sorted(set(kinds)))}); missing "
                                 f"{', '.join(missing) or 'none'}", argument="noise")
        V = np.array([float(noise[k]) for k in kinds])
    else:
        try:
            arr = np.asarray(noise, dtype=float)
        except (TypeError, ValueError):
            raise ParameterError("argument `noise` must be numbers", argument="noise") from None
        if arr.ndim == 0:
            V = np.full(len(sensors), float(arr))
        elif arr.shape == (len(sensors),):
            V = arr.copy()
        else:
            raise ParameterError(f"argument `noise` has {arr.size} values for "
                                 f"{len(sensors)} sensors", argument="noise")
    if not np.all(np.isfinite(V)):
        raise NonFiniteError("argument `noise` holds NaN or infinity", argument="noise")
    if np.any(V <= 0):
        raise ParameterError("argument `noise`: every intensity must be > 0 (a noise-free "
                             "sensor makes the filter singular)", argument="noise")
    return np.diag(V / period)


def kalman_design(structure: Structure, period: float, *,
                  sensors: Sequence[tuple[str, int]] | None = None,
                  noise: float | Sequence[float] | Mapping[str, float] | None = None,
                  S_ag: float = 1.0, gamma: float = 25.0,
                  force: str = "measured") -> KalmanDesign:
    """The discrete Kalman filter of ``structure`` at ``period`` over ``sensors``.

    Parameters
    ----------
    structure : mrctl.structures.Structure
        Relative coordinates.
    period : float
        Sampling period (s).
    sensors : sequence of (str, int), optional
        Kinds of `SENSORS` with a floor or damper index; default every floor's
        absolute acceleration.
    noise : float, sequence or dict, optional
        Measurement noise intensities ``V_i`` (units^2 s): one for all, one per sensor,
        or per kind (``{"acc": 0.04, "stroke": 1e-8}``); default ``S_ag / gamma`` on
        accelerations (required for other kinds).
    S_ag : float
        Intensity of the ground acceleration as process noise ((m/s^2)^2 s, > 0).
    gamma : float
        ``S_ag / V`` of the default acceleration noise (> 0; Dyke et al. 1996: 25).
    force : {"measured", "commanded"}
        Where the damper forces, a known input, come from (see the module docstring).

    Raises
    ------
    SettingError
        Bad ``period``, ``sensors`` or ``force``.
    ParameterError
        Bad ``noise``, ``S_ag`` or ``gamma``.
    InfeasibleDesign
        If the Riccati equation has no stabilizing solution (e.g. unobservable modes).

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> kf = kalman_design(presets.three_story(), 1e-3,
    ...                    sensors=[("acc", 0), ("acc", 2), ("stroke", 0)],
    ...                    noise={"acc": 0.04, "stroke": 1e-9})
    >>> kf.L.shape, kf.channels[-1]
    ((6, 3), ('q', 0))
    >>> bool(np.abs(kf.poles).max() < 1)
    True
    """
    if not (np.isfinite(period) and period > 0):
        raise SettingError(f"argument `period` = {period!r}: must be finite and > 0",
                           argument="period")
    for name, v in (("S_ag", S_ag), ("gamma", gamma)):
        if not (np.isfinite(v) and v > 0):
            raise ParameterError(f"argument `{name}` = {v!r}: must be finite and > 0",
                                 argument=name)
    if force not in FORCE_INPUTS:
        raise SettingError(f"argument `force` = {force!r}: expected one of "
                           f"{', '.join(FORCE_INPUTS)}", argument="force")
    n = structure.n_dof
    sensors = [("acc", i) for i in range(n)] if sensors is None else \
        _sensors(sensors, n, structure.n_dampers)
    C_m, D_m, channels, S = sensor_model(structure, sensors)
    Rd = _noise(noise, sensors, S_ag, gamma, period)
    Phi, Gamma, Qd = sampled_model(structure, period, S_ag)
    import scipy.linalg as sla  # on first use: slow to import

    try:
        P = sla.solve_discrete_are(Phi.T, C_m.T, Qd, Rd)
    except (np.linalg.LinAlgError, ValueError) as e:
        raise InfeasibleDesign(f"Kalman Riccati equation has no stabilizing solution over "
                               f"these sensors: {e}", argument="sensors") from None
    L = P @ C_m.T @ np.linalg.inv(C_m @ P @ C_m.T + Rd)
    P_post = (np.eye(2 * n) - L @ C_m) @ P
    return KalmanDesign(sensors=sensors, L=L, P=P, P_post=0.5 * (P_post + P_post.T), Phi=Phi,
                        Gamma=Gamma, C_m=C_m, D_m=D_m, Q_d=Qd, R_d=Rd, channels=channels,
                        S=S, force=force, period=float(period))


def estimator_matrices(kf: KalmanDesign, K: ArrayLike | None = None
                       ) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray,
                                  list[tuple[str, int]]]:
    """The filter as a discrete system from the loop's measured outputs to the state
    estimate: ``(A, B, C, D, outputs)`` with output ``zhat`` and inputs ``outputs``
    (``kf.channels``, then the damper forces if measured).

    Measured forces: state ``zbar``. Commanded forces (``f_k = -K zhat_k``, ``K``
    required): the forces acting when the sensors are read at ``t_k`` are the previous
    command ``f_{k-1}``, held since ``t_{k-1}``; the state is ``[zbar; f_prev]`` and
    ``zhat_k = zbar_k + L (y_k - C_m zbar_k - D_m f_{k-1})``,
    ``zbar_{k+1} = (Phi - Gamma K) zhat_k``, ``f_prev <- -K zhat_k`` (the measured-force
    filter with the force sensor replaced by the controller's memory of its command).

    Examples
    --------
    >>> from mrctl.structures import presets
    >>> kf = kalman_design(presets.three_story(), 1e-3)
    >>> A, B, C, D, outs = estimator_matrices(kf)
    >>> B.shape, outs[-1]
    ((6, 4), ('force', 0))
    """
    nz, n_d = kf.Gamma.shape
    ImLC = np.eye(nz) - kf.L @ kf.C_m
    LS = kf.L @ kf.S
    LD = kf.L @ kf.D_m
    if kf.force == "measured":
        Hy = np.hstack([LS, -LD])
        A = kf.Phi @ ImLC
        B = kf.Phi @ Hy + np.hstack([np.zeros((nz, LS.shape[1])), kf.Gamma])
        outs = list(kf.channels) + [("force", j) for j in range(n_d)]
        return A, B, ImLC, Hy, outs
    if K is None:
        raise ParameterError("a filter of the commanded forces needs the gain `K`",
                             argument="K")
    K = np.atleast_2d(np.asarray(K, dtype=float))
    if K.shape != (n_d, nz):
        raise ShapeError(f"argument `K` has shape {K.shape}, expected {(n_d, nz)}",
                         argument="K")
    Cz = np.hstack([ImLC, -LD])
    closed = kf.Phi - kf.Gamma @ K
    A = np.vstack([closed @ Cz, -K @ Cz])
    B = np.vstack([closed @ LS, -K @ LS])
    return A, B, Cz, LS, list(kf.channels)
