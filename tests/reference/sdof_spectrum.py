"""Elastic SDOF response spectra, plain numpy + scipy, written from the equation

    u'' + 2 zeta w u' + w^2 u = -a_g(t),   a_g linear between samples,

by the exact transition of each step through the matrix exponential of the augmented
system (Van Loan 1978, IEEE Trans. Autom. Control 23(3), 395-404): the state
[u, u', a_g, a_g'] with a_g' constant over the step. No closed-form coefficients (that is
mrctl's Nigam-Jennings path); one expm per period.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import expm


def transition(period: float, zeta: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """(Phi, Gamma) with x_{k+1} = Phi x_k + Gamma [a_k, a_{k+1}], x = [u, u']."""
    w = 2 * np.pi / period
    M = np.zeros((4, 4))
    M[0, 1] = 1.0
    M[1, 0], M[1, 1], M[1, 2] = -w * w, -2 * zeta * w, -1.0
    M[2, 3] = 1.0
    E = expm(M * dt)
    Phi = E[:2, :2]
    # a(t) = a_k + s (a_{k+1} - a_k)/dt: initial augmented state [a_k, (a_{k+1}-a_k)/dt]
    G0, G1 = E[:2, 2], E[:2, 3] / dt
    return Phi, np.column_stack([G0 - G1, G1])


def response(acc, dt, period, zeta):
    """u, u' at the samples, from rest."""
    Phi, Gam = transition(period, zeta, dt)
    acc = np.asarray(acc, float)
    x = np.zeros(2)
    out = np.zeros((acc.size, 2))
    for k in range(acc.size - 1):
        x = Phi @ x + Gam @ acc[k:k + 2]
        out[k + 1] = x
    return out[:, 0], out[:, 1]


def spectrum(acc, dt, periods, zeta):
    """(sd, sv, sa_abs, psa) at each period: peaks over the samples."""
    rows = []
    for T in np.atleast_1d(periods):
        w = 2 * np.pi / T
        u, v = response(acc, dt, T, zeta)
        sd = np.max(np.abs(u))
        rows.append((sd, np.max(np.abs(v)), np.max(np.abs(2 * zeta * w * v + w * w * u)),
                     w * w * sd))
    return np.array(rows).T
