"""Independent formulation of the seed's LMIs 7.22 and 7.27 in cvxpy (no mrctl).

Differs from mrctl.lmi in every implementation choice that can differ: Lemma 1's
coupling is the equality ``C2 X1 = X1hat C2`` with ``X1hat`` a free variable (not the
SVD parametrization), ``X1`` is a full symmetric variable, the matrices are assembled
by cvxpy, and the solve goes through cvxpy's canonicalization (SCS or clarabel). The
only shared input is an optional diagonal scaling (``t``, ``su``, ``so``, ``sw``, ``sc``),
applied here from its definition: ``x = T x_s``, ``u = S_u u_s``, ``y_o = S_o y_os``,
``w = s_w w_s``, ``y_c = s_c y_cs`` and the variables ``X1 = T Y1 T / s_c^2`` (``X2``,
``X3`` likewise), ``X1hat = S_o Y1hat S_o^-1 / s_c^2``, ``X1tilde = S_u Yt S_o^-1 / s_c^2``.
"""

from __future__ import annotations

import warnings

import cvxpy as cp
import numpy as np


def solve(A, B1, B2, C1, D11, D12, C2, D21, S1, S2, mode="mixed", scaling=None,
          solver="CLARABEL", eps=1e-7):
    """Minimize gamma; returns ``(gamma, K, status)`` in the plant's own units."""
    n, m, q, r, p = A.shape[0], B1.shape[1], B2.shape[1], C1.shape[0], C2.shape[0]
    if scaling is None:
        t, su, so, sw, sc = np.ones(n), np.ones(m), np.ones(p), 1.0, 1.0
    else:
        t, su, so, sw, sc = (scaling[k] for k in ("t", "su", "so", "sw", "sc"))
    T, Ti = np.diag(t), np.diag(1.0 / t)
    Su, Soi = np.diag(su), np.diag(1.0 / so)
    # Scaled matrices (x = T x_s etc.).
    As, B1s, B2s = Ti @ A @ T, Ti @ B1 @ Su, Ti @ B2 * sw
    C1s, D11s, D12s = C1 @ T / sc, D11 @ Su / sc, D12 * sw / sc
    S1s, S2s = T @ S1 @ T / sc ** 2, Su @ S2 @ Su / sc ** 2
    # C2 X1 = X1hat C2 in scaled variables: (So^-1 C2 T) Y1 = Y1hat (So^-1 C2 T^-1).
    Ms, Ns = Soi @ C2 @ T, Soi @ C2 @ Ti
    Y1 = cp.Variable((n, n), symmetric=True)
    Y1hat = cp.Variable((p, p))
    Y2 = cp.Variable((n, n))
    Y3 = cp.Variable((n, n))
    Yt = cp.Variable((m, p))
    g = cp.Variable()
    low = As @ Y1 + B1s @ Yt @ Ns - Y3
    Q = cp.bmat([[Y3, Y2], [low, -Y2]])
    sym = Q + Q.T
    zn_q, zn_r, zn_m, zn_n = (np.zeros((n, k)) for k in (q, r, m, n))
    Lh = cp.bmat([
        [sym, cp.vstack([zn_q, B2s]), cp.vstack([(C1s @ Y1 + D11s @ Yt @ Ns).T, zn_r])],
        [cp.hstack([zn_q.T, B2s.T]), -g * np.eye(q), D12s.T],
        [cp.hstack([C1s @ Y1 + D11s @ Yt @ Ns, zn_r.T]), D12s, -np.eye(r)],
    ])
    cons = [0.5 * (Lh + Lh.T) << -eps * np.eye(2 * n + q + r), Y1 >> eps * np.eye(n),
            Ms @ Y1 == Y1hat @ Ns]
    if mode == "mixed":
        # 7.27 with S2 = L2 L2^T, S1 = L1 L1^T factored (the -I blocks are then a fixed
        # congruence of the seed's -S2, -S1 blocks).
        L2, L1 = np.linalg.cholesky(S2s), np.linalg.cholesky(S1s)
        L2i, L1i = np.linalg.inv(L2), np.linalg.inv(L1)
        b12 = cp.vstack([(Yt @ Ns).T @ S2s @ L2i.T, zn_m])
        b13 = cp.vstack([Y1 @ S1s @ L1i.T, zn_n])
        L2m = cp.bmat([
            [sym, b12, b13],
            [b12.T, -np.eye(m), np.zeros((m, n))],
            [b13.T, np.zeros((n, m)), -np.eye(n)],
        ])
        cons.append(0.5 * (L2m + L2m.T) << -eps * np.eye(3 * n + m))
    prob = cp.Problem(cp.Minimize(g), cons)
    try:
        with warnings.catch_warnings():  # "inaccurate" is in the returned status
            warnings.simplefilter("ignore", UserWarning)
            prob.solve(solver=solver)
    except cp.error.SolverError as err:
        return float("nan"), None, f"solver error: {err}"
    if Y1hat.value is None:
        return float("nan"), None, prob.status
    gamma = float(np.sqrt(max(g.value, 0.0)) * sc / sw)
    Kbar = Su @ Yt.value @ np.linalg.inv(Y1hat.value) @ Soi  # X1tilde X1hat^-1
    K = np.linalg.solve(np.eye(m) + Kbar @ D21, Kbar)  # 7.28
    return gamma, K, prob.status


def two_story_plant():
    """A well-conditioned 2-story shear building (unit masses, 2 and 5 % damping) with the
    structure of 7.30: damper at floor 1, absolute accelerations measured."""
    K = np.array([[2.0, -1.0], [-1.0, 1.0]]) * 4.0
    w2, V = np.linalg.eigh(K)
    zeta = np.array([0.02, 0.05])
    C = V @ np.diag(2 * zeta * np.sqrt(w2)) @ V.T
    G = np.array([[-1.0], [0.0]])
    L = np.ones(2)
    Z, I = np.zeros((2, 2)), np.eye(2)
    A = np.block([[Z, I], [-K, -C]])
    B1 = np.vstack([np.zeros((2, 1)), G])
    B2 = np.concatenate([np.zeros(2), -L])[:, None]
    Lam1, Lam2 = np.diag([1.0, 1.0]), np.diag([1.0, 0.5])
    C1 = np.block([[Z, Lam1], [-Lam2 @ K, -Lam2 @ C]])
    D11 = np.vstack([np.zeros((2, 1)), Lam2 @ G])
    D12 = np.zeros((4, 1))
    C2 = np.hstack([-K, -C])
    D21 = G.copy()
    return A, B1, B2, C1, D11, D12, C2, D21, np.eye(4), np.eye(1)
