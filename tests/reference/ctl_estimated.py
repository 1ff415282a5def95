"""Reference of a state law fed by a Kalman estimate (issue 12), plain numpy/scipy: the
discrete Kalman filter over a list of sensors written from the equations (absolute
floor acceleration rows ``[-M^-1 K, -M^-1 C]`` with feedthrough ``M^-1 G_s``, damper
strokes ``D_s q``), the ZOH model and Van Loan's process noise, run step by step
(current estimate, then time update); the inner law then sees ``q, q'`` = the
estimate."""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla

from .ctl_clipped_optimal import model


def sensor_rows(M, C, K, G_s, sensors):
    """``(C_m, D_m)`` for ``sensors``: ``("acc", i)`` or ``("stroke", j)``."""
    n, n_d = G_s.shape
    Mi = np.linalg.inv(M)
    D_s = -G_s.T
    rows_c, rows_d = [], []
    for kind, i in sensors:
        if kind == "acc":
            rows_c.append(np.concatenate([-(Mi @ K)[i], -(Mi @ C)[i]]))
            rows_d.append((Mi @ G_s)[i])
        elif kind == "stroke":
            rows_c.append(np.concatenate([D_s[i], np.zeros(n)]))
            rows_d.append(np.zeros(n_d))
        else:
            raise ValueError(kind)
    return np.array(rows_c), np.array(rows_d)


def kalman(M, C, K, G_s, L_s, period, sensors, V, S_ag=1.0):
    """``(L, Phi, Gamma, C_m, D_m)`` of the filter (intensities ``V`` per sensor)."""
    A, B, E = model(M, C, K, G_s, L_s)
    nz = A.shape[0]
    Phi = sla.expm(A * period)
    Gamma = np.linalg.solve(A, (Phi - np.eye(nz)) @ B)
    big = np.block([[-A, S_ag * E @ E.T], [np.zeros((nz, nz)), A.T]])
    F = sla.expm(big * period)
    Qd = F[nz:, nz:].T @ F[:nz, nz:]
    Qd = 0.5 * (Qd + Qd.T)
    Cm, Dm = sensor_rows(M, C, K, G_s, sensors)
    Rd = np.diag(np.asarray(V, float) / period)
    P = sla.solve_discrete_are(Phi.T, Cm.T, Qd, Rd)
    L = P @ Cm.T @ np.linalg.inv(Cm @ P @ Cm.T + Rd)
    return L, Phi, Gamma, Cm, Dm


def estimates(des, y, f):
    """``zhat`` per sample for sensor readings ``y (k, n_s)`` and forces ``f (k, n_d)``."""
    L, Phi, Gamma, Cm, Dm = des
    zbar = np.zeros(Phi.shape[0])
    out = np.zeros((len(y), Phi.shape[0]))
    for k in range(len(y)):
        zhat = zbar + L @ (y[k] - Cm @ zbar - Dm @ f[k])
        out[k] = zhat
        zbar = Phi @ zhat + Gamma @ f[k]
    return out
