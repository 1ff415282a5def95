r"""Exact scaling of the LMI problem, keeping Lemma 1's structure of the plant's coordinates.

With ``x = T x_s``, ``u = S_u u_s``, ``y_o = S_o y_{o,s}``, ``w = s_w w_s`` and
``y_c = s_c y_{c,s}`` (``T``, ``S_u``, ``S_o`` positive diagonal, ``s_w``, ``s_c``
positive scalars, so that ``gamma = gamma_s s_c / s_w`` exactly), the LMIs 7.22 and
7.27 of the plant are congruent, by the diagonal

.. math::

    D_\infty = \operatorname{diag}(s_c T^{-1}, s_c T^{-1}, (s_w / s_c) I_q, I_r), \quad
    D_2 = \operatorname{diag}(s_c T^{-1}, s_c T^{-1}, S_u / s_c, T / s_c),

to the same LMIs written with the scaled matrices and the variables

.. math::

    X_{1,s} = s_c^2 T^{-1} X_1 T^{-1}, \; X_{2,s}, X_{3,s} \text{ likewise}, \;
    \tilde X_{1,s} = s_c^2 S_u^{-1} \tilde X_1 S_o, \;
    \hat X_{1,s} = s_c^2 S_o^{-1} \hat X_1 S_o .

Lemma 1 is *not* invariant under a non-uniform ``T``: ``C2 X1 = X1hat C2`` becomes
``(S_o^{-1} C_2 T) X_{1,s} = \hat X_{1,s} (S_o^{-1} C_2 T^{-1})``. So the scaled
problem keeps the SVD of the *original* ``C2``: ``X_{1,s} = W diag(Z_1, Z_2) W^T``
with ``W = T^{-1} V D_z``, the bilinear term uses ``N = S_o^{-1} C_2 T^{-1}`` and
``X1hat_s = E Z_1 F`` with ``E = S_o^{-1} U \Sigma D_{z,1}`` and
``F = D_{z,1} \Sigma^{-1} U^T S_o`` (``D_z`` a positive diagonal that normalizes ``W``'s
columns). Every scaled solution maps back to a
solution of the plant's own LMIs, and the gain is the same: ``K = S_u K_s S_o^{-1}``.
The weights become ``S_{1,s} = T S_1 T / s_c^2`` and ``S_{2,s} = S_u S_2 S_u / s_c^2``
(``J_0 = s_c^2 J_{0,s}``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla
from numpy.typing import NDArray

from ..exceptions import ParameterError
from .problem import LMIData, Plant, Variables

__all__ = ["Scaling", "auto_scaling", "identity_scaling", "scale", "unscale_variables",
           "congruence_hinf", "congruence_h2"]

Array = NDArray[np.float64]


def _pow2(x: Array) -> Array:
    """Round positive factors to powers of two (scaling then adds no rounding error)."""
    return np.exp2(np.round(np.log2(x)))


@dataclass(frozen=True, eq=False)
class Scaling:
    """Diagonal scalings: ``t`` (states), ``su`` (inputs), ``so`` (measured outputs),
    ``sw``, ``sc`` (disturbance and controlled output, scalars) and ``d`` (the
    columns of ``W``)."""

    t: Array
    su: Array
    so: Array
    sw: float
    sc: float
    d: Array

    def __post_init__(self) -> None:
        for key in ("t", "su", "so", "d"):
            a = np.asarray(getattr(self, key), dtype=np.float64)
            if not np.all(np.isfinite(a)) or np.any(a <= 0):
                raise ParameterError(f"scaling `{key}` must be positive and finite",
                                     argument=key)
            object.__setattr__(self, key, a)
        for key in ("sw", "sc"):
            value = float(getattr(self, key))
            if not np.isfinite(value) or value <= 0:
                raise ParameterError(f"scaling `{key}` must be positive and finite",
                                     argument=key)
            object.__setattr__(self, key, value)


def identity_scaling(plant: Plant) -> Scaling:
    """No scaling (the plant's own coordinates)."""
    n, m, q, r, p = plant.dims
    return Scaling(t=np.ones(n), su=np.ones(m), so=np.ones(p), sw=1.0, sc=1.0, d=np.ones(n))


def _norms(x: NDArray[np.float64]) -> NDArray[np.float64]:
    """Norms to scale by; 1 for a zero (a plant with no disturbance, ``B2 = 0``) or an
    extreme one, whose inverse would overflow the scaled problem's ``gamma``."""
    return np.where((x > 1e-100) & (x < 1e100), x, 1.0)


def auto_scaling(plant: Plant, states: str = "uniform") -> Scaling:
    """A scaling that brings the problem's entries near one (powers of two).

    ``T`` is uniform (``states="uniform"``: Lemma 1 then keeps its form, ``W = V``
    up to a factor, ``N`` proportional to ``M``) or balances ``A`` (``"balance"``:
    Parlett & Reinsch 1969, *Numer. Math.* 13, as in ``scipy.linalg.matrix_balance``;
    it spreads ``N = S_o^-1 C2 T^-1`` against ``M = S_o^-1 C2 T`` by ``T^2``, about
    ``omega^2`` for a structure); ``S_u``, ``S_o`` and ``s_w`` normalize the columns
    of ``T^-1 B1``, the rows of ``C2 T`` and ``T^-1 B2``; ``s_c`` makes
    ``||C1 T / s_c||^2`` the slowest decay rate ``min |Re lambda(A)|``, so that the
    quadratic term ``X1 C1^T C1 X1`` of 7.22 and the Lyapunov term ``A X1 + X1 A^T``
    are of one size for ``X1 ~ I`` (with ``s_c`` near the static gain instead, the
    3-story problem's ``X1`` must be ~1e-8 and no interior point is found); ``D_z``
    normalizes the columns of ``T^-1 V``.
    """
    n, m, q, r, p = plant.dims
    if states == "balance":
        _, (scale_vec, _) = sla.matrix_balance(plant.A, permute=False, separate=True)
        t = _pow2(np.asarray(scale_vec, dtype=np.float64))
    elif states == "uniform":
        t = np.ones(n)
    else:
        raise ParameterError(f"argument `states` = {states!r}: use 'uniform' or 'balance'",
                             argument="states")
    ti = 1.0 / t
    su = _pow2(1.0 / _norms(np.linalg.norm(ti[:, None] * plant.B1, axis=0)))
    so = _pow2(_norms(np.linalg.norm(plant.C2 * t, axis=1)))
    sw = float(_pow2(1.0 / _norms(np.array([np.linalg.norm(ti[:, None] * plant.B2, 2)])))[0])
    # y_c: balance the quadratic term X1 C1^T C1 X1 of 7.22 against the Lyapunov term
    # A X1 + X1 A^T for X1 ~ I: ||C1 T / s_c||^2 ~ the slowest decay rate of A.
    lam = np.linalg.eigvals(plant.A)
    decay = float(np.abs(lam.real).min()) if lam.size else 1.0
    decay = max(decay, 1e-12 * max(float(np.abs(lam).max()), 1.0), 1e-300)
    ref = float(np.linalg.norm(plant.C1 * t, 2)) / np.sqrt(decay)
    if not (np.isfinite(ref) and ref > 0):
        ref = 1.0
    sc = float(_pow2(np.array([ref]))[0])
    _, _, Vt = np.linalg.svd(plant.C2)
    d = _pow2(1.0 / np.linalg.norm(ti[:, None] * Vt.T, axis=0))
    return Scaling(t=t, su=su, so=so, sw=sw, sc=sc, d=d)


def scale(plant: Plant, s: Scaling) -> LMIData:
    """`LMIData` of the scaled problem (Lemma 1 from the SVD of the original ``C2``)."""
    t, ti = s.t, 1.0 / s.t
    U, sigma, Vt = np.linalg.svd(plant.C2)
    p = plant.C2.shape[0]
    return LMIData(
        A=ti[:, None] * plant.A * t,
        B1=ti[:, None] * plant.B1 * s.su,
        B2=ti[:, None] * plant.B2 * s.sw,
        C1=plant.C1 * t / s.sc,
        D11=plant.D11 * s.su / s.sc,
        D12=plant.D12 * s.sw / s.sc,
        D21=plant.D21 * s.su / s.so[:, None],
        S1=t[:, None] * plant.S1 * t / s.sc ** 2,
        S2=s.su[:, None] * plant.S2 * s.su / s.sc ** 2,
        W=ti[:, None] * Vt.T * s.d,
        N=plant.C2 * ti / s.so[:, None],
        E=(U * sigma) * s.d[:p] / s.so[:, None],
        F=(s.d[:p] / sigma)[:, None] * U.T * s.so,
    )


def unscale_variables(v: Variables, s: Scaling) -> Variables:
    """The plant's own variables (Lemma 1 form ``X1 = V diag(Z1, Z2) V^T``) from the
    scaled ones."""
    p = v.Z1.shape[0]
    d1, d2 = s.d[:p], s.d[p:]
    c2 = s.sc ** 2
    return Variables(
        Z1=d1[:, None] * v.Z1 * d1 / c2,
        Z2=d2[:, None] * v.Z2 * d2 / c2,
        X2=s.t[:, None] * v.X2 * s.t / c2,
        X3=s.t[:, None] * v.X3 * s.t / c2,
        Xt=s.su[:, None] * v.Xt / s.so / c2,
        g=v.g * (s.sc / s.sw) ** 2,
        J=v.J * c2,
    )


def congruence_hinf(s: Scaling, q: int, r: int) -> Array:
    """Diagonal of ``D_inf``: ``D_inf L_inf D_inf`` is the scaled 7.22 matrix."""
    ti = 1.0 / s.t
    return np.concatenate([s.sc * ti, s.sc * ti, np.full(q, s.sw / s.sc), np.ones(r)])


def congruence_h2(s: Scaling) -> Array:
    """Diagonal of ``D_2``: ``D_2 L_2 D_2`` is the scaled 7.27 matrix."""
    ti = 1.0 / s.t
    return np.concatenate([s.sc * ti, s.sc * ti, s.su / s.sc, s.t / s.sc])
