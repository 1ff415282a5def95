r"""The plant of 7.1-7.3 and the descriptor-form LMIs 7.22 (Hinf) and 7.27 (H2).

Static output feedback ``u = K y_o`` (7.7) of

.. math::

    \dot x = A x + B_1 u + B_2 w, \quad y_c = C_1 x + D_{11} u + D_{12} w, \quad
    y_o = C_2 x + D_{21} u ,

with the descriptor Lyapunov matrix ``X = [[X1, 0], [X3, X2]]`` (7.13, 7.21; the
descriptor approach of Fridman & Shaked 2002, *IEEE Trans. Automat. Control* 47(2)) and
Lemma 1 (Ho & Lu 2003, *IEE Proc. Control Theory Appl.* 150(3)) for the coupling
``C2 X1 = X1hat C2``: with the SVD ``C2 = U [Sigma 0] V^T``,

.. math::

    X_1 = V \operatorname{diag}(Z_1, Z_2) V^T, \qquad
    \hat X_1 = U \Sigma Z_1 \Sigma^{-1} U^T .

``X1hat`` then never enters the LMIs: the bilinear term ``B1 K~ C2 X1`` is
``B1 X1tilde C2`` with the free ``X1tilde = K~ X1hat`` (``K~ = K (I - D21 K)^-1``), and
the gain is 7.28. The 7.19-7.20 misprint (``B1`` for the disturbance column) is
corrected to ``B2`` as 7.21-7.22 have it (docs/seed-readings.md #11).

`LMIData` holds the matrices the LMIs are written with. In the plant's own
coordinates ``W = V``, ``N = C2``, ``E = U Sigma``, ``F = E^-1``; a scaled problem
(`mrctl.lmi.scaling`) has other ``W``, ``N``, ``E`` that carry Lemma 1's structure of
the *original* coordinates over exactly.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import float_array
from ..exceptions import NonFiniteError, ParameterError, ShapeError

__all__ = ["Plant", "LMIData", "Variables", "Layout", "lmi_hinf", "lmi_h2", "lmi_j0",
           "gain_from_variables", "plant_data", "h2_normalizer"]

Array = NDArray[np.float64]


def _matrix(name: str, value: ArrayLike) -> Array:
    a = float_array(name, value)  # strings, complex, booleans: a ShapeError naming it
    if a.ndim == 1:
        a = a[:, None]
    if a.ndim != 2:
        raise ShapeError(f"argument `{name}` must be a matrix, got {a.ndim} dimensions",
                         argument=name)
    if not np.all(np.isfinite(a)):
        raise NonFiniteError(f"argument `{name}` holds NaN or infinite entries", argument=name)
    return a


def _shape(name: str, a: Array, rows: int, cols: int) -> None:
    if a.shape != (rows, cols):
        raise ShapeError(f"argument `{name}` has shape {a.shape}, expected ({rows}, {cols})",
                         argument=name)


def _spd(name: str, a: Array) -> None:
    if not np.allclose(a, a.T, rtol=1e-12, atol=0.0):
        raise ParameterError(f"argument `{name}` must be symmetric", argument=name)
    if np.linalg.eigvalsh(0.5 * (a + a.T)).min() <= 0.0:
        raise ParameterError(f"argument `{name}` must be positive definite", argument=name)


@dataclass(frozen=True, eq=False)
class Plant:
    r"""The generalized plant of 7.1-7.3 with the H2 weights of 7.4, validated.

    Parameters
    ----------
    A : array_like, shape (n, n)
    B1 : array_like, shape (n, m)
        Control input ``u``.
    B2 : array_like, shape (n, q)
        Disturbance ``w``.
    C1, D11, D12 : array_like, shapes (r, n), (r, m), (r, q)
        Controlled output ``y_c``.
    C2, D21 : array_like, shapes (p, n), (p, m)
        Measured output ``y_o``; ``C2`` must have full row rank ``p < n`` (Lemma 1).
    S1, S2 : array_like, shapes (n, n), (m, m)
        H2 weights of 7.4, symmetric positive-definite.

    Raises
    ------
    ShapeError
        If a matrix has the wrong shape (names it).
    NonFiniteError
        If an entry is NaN or infinite.
    ParameterError
        If ``C2`` is not of full row rank ``p < n`` or ``S1``, ``S2`` are not
        symmetric positive-definite.
    """

    A: Array
    B1: Array
    B2: Array
    C1: Array
    D11: Array
    D12: Array
    C2: Array
    D21: Array
    S1: Array
    S2: Array

    def __post_init__(self) -> None:
        names = ("A", "B1", "B2", "C1", "D11", "D12", "C2", "D21", "S1", "S2")
        mats = {k: _matrix(k, getattr(self, k)) for k in names}
        n = mats["A"].shape[0]
        _shape("A", mats["A"], n, n)
        m = mats["B1"].shape[1]
        q = mats["B2"].shape[1]
        r = mats["C1"].shape[0]
        p = mats["C2"].shape[0]
        for key, rows, cols in (("B1", n, m), ("B2", n, q), ("C1", r, n), ("D11", r, m),
                                ("D12", r, q), ("C2", p, n), ("D21", p, m), ("S1", n, n),
                                ("S2", m, m)):
            _shape(key, mats[key], rows, cols)
        if not 0 < p < n or np.linalg.matrix_rank(mats["C2"]) != p:
            raise ParameterError(f"argument `C2` (shape {mats['C2'].shape}) must have full "
                                 "row rank p < n (Lemma 1)", argument="C2")
        _spd("S1", mats["S1"])
        _spd("S2", mats["S2"])
        for key, value in mats.items():
            value.flags.writeable = False
            object.__setattr__(self, key, value)

    @property
    def dims(self) -> tuple[int, int, int, int, int]:
        """``(n, m, q, r, p)``: states, inputs, disturbances, controlled, measured."""
        return (self.A.shape[0], self.B1.shape[1], self.B2.shape[1], self.C1.shape[0],
                self.C2.shape[0])


@dataclass(frozen=True, eq=False)
class LMIData:
    """Matrices the LMIs 7.22 and 7.27 are written with (see the module docstring).

    ``X1 = W diag(Z1, Z2) W^T``, the bilinear terms use ``X1tilde N``, and
    ``X1hat = E Z1 F``.
    """

    A: Array
    B1: Array
    B2: Array
    C1: Array
    D11: Array
    D12: Array
    D21: Array
    S1: Array
    S2: Array
    W: Array
    N: Array
    E: Array
    F: Array

    @property
    def dims(self) -> tuple[int, int, int, int, int]:
        """``(n, m, q, r, p)``."""
        return (self.A.shape[0], self.B1.shape[1], self.B2.shape[1], self.C1.shape[0],
                self.N.shape[0])


def plant_data(plant: Plant) -> LMIData:
    """`LMIData` of ``plant`` in its own coordinates: Lemma 1 by the SVD of ``C2``."""
    U, sigma, Vt = np.linalg.svd(plant.C2)
    return LMIData(A=plant.A, B1=plant.B1, B2=plant.B2, C1=plant.C1, D11=plant.D11,
                   D12=plant.D12, D21=plant.D21, S1=plant.S1, S2=plant.S2, W=Vt.T,
                   N=plant.C2, E=U * sigma, F=U.T / sigma[:, None])


@dataclass(frozen=True, eq=False)
class Variables:
    """Decision variables of the LMIs (7.15, 7.21-7.22, 7.27).

    ``g`` is ``gamma^2``; ``J`` the bound on ``x0^T X1^-1 x0`` (0 when unused).
    """

    Z1: Array
    Z2: Array
    X2: Array
    X3: Array
    Xt: Array
    g: float
    J: float = 0.0

    def X1(self, data: LMIData) -> Array:
        """``X1 = W diag(Z1, Z2) W^T`` (7.15)."""
        p = self.Z1.shape[0]
        n = p + self.Z2.shape[0]
        Z = np.zeros((n, n))
        Z[:p, :p] = self.Z1
        Z[p:, p:] = self.Z2
        return data.W @ Z @ data.W.T

    def X1hat(self, data: LMIData) -> Array:
        """``X1hat = E Z1 F`` (7.16: ``U Sigma Z1 Sigma^-1 U^T`` unscaled)."""
        return data.E @ self.Z1 @ data.F


class Layout:
    """Positions of the decision variables in the solver's vector ``x``.

    ``Z1`` and ``Z2`` are stored by their upper triangles (entry ``(i, j)`` is the
    coefficient of ``E_ij + E_ji``), ``X2``, ``X3``, ``Xt`` by rows, then ``g`` and
    ``J`` (if ``with_j``), then a margin ``t`` (if ``with_t``, read by the caller).
    """

    def __init__(self, n: int, m: int, p: int, with_j: bool = False,
                 with_t: bool = False) -> None:
        self.n, self.m, self.p, self.with_j, self.with_t = n, m, p, with_j, with_t
        self.t1 = p * (p + 1) // 2
        self.t2 = (n - p) * (n - p + 1) // 2
        sizes = [self.t1, self.t2, n * n, n * n, m * p, 1, 1 if with_j else 0,
                 1 if with_t else 0]
        self.offsets = np.concatenate([[0], np.cumsum(sizes)]).astype(int)
        self.size = int(self.offsets[-1])
        self.i_g = int(self.offsets[5])
        self.i_j = int(self.offsets[6]) if with_j else -1
        self.i_t = int(self.offsets[7]) if with_t else -1

    @staticmethod
    def _sym(v: Array, k: int) -> Array:
        S = np.zeros((k, k))
        i, j = np.triu_indices(k)
        S[i, j] = v
        S[j, i] = v
        return S

    def unpack(self, x: ArrayLike) -> Variables:
        """`Variables` from the solver vector ``x``."""
        x = np.asarray(x, dtype=np.float64)
        o, n, m, p = self.offsets, self.n, self.m, self.p
        return Variables(
            Z1=self._sym(x[o[0]:o[1]], p),
            Z2=self._sym(x[o[1]:o[2]], n - p),
            X2=x[o[2]:o[3]].reshape(n, n),
            X3=x[o[3]:o[4]].reshape(n, n),
            Xt=x[o[4]:o[5]].reshape(m, p),
            g=float(x[self.i_g]),
            J=float(x[self.i_j]) if self.with_j else 0.0,
        )

    def pack(self, v: Variables) -> Array:
        """Inverse of `unpack`."""
        iu1 = np.triu_indices(self.p)
        iu2 = np.triu_indices(self.n - self.p)
        parts = [v.Z1[iu1], v.Z2[iu2], v.X2.ravel(), v.X3.ravel(), v.Xt.ravel(), [v.g]]
        if self.with_j:
            parts.append([v.J])
        if self.with_t:
            parts.append([0.0])
        return np.concatenate([np.asarray(a, dtype=np.float64) for a in parts])


def _descriptor_block(data: LMIData, v: Variables, X1: Array) -> Array:
    """``sym([[X3, X2], [A X1 + B1 X1tilde N - X3, -X2]])``, the (1,1) block of 7.22/7.27."""
    low = data.A @ X1 + data.B1 @ v.Xt @ data.N - v.X3
    Q = np.block([[v.X3, v.X2], [low, -v.X2]])
    return Q + Q.T


def lmi_hinf(data: LMIData, v: Variables) -> Array:
    """The matrix of 7.22 (negative definite for ``||T_{y_c w}||_inf < gamma``)."""
    n, m, q, r, p = data.dims
    X1 = v.X1(data)
    L11 = _descriptor_block(data, v, X1)
    L12 = np.vstack([np.zeros((n, q)), data.B2])
    L13 = np.vstack([(data.C1 @ X1 + data.D11 @ v.Xt @ data.N).T, np.zeros((n, r))])
    return np.block([[L11, L12, L13],
                     [L12.T, -v.g * np.eye(q), data.D12.T],
                     [L13.T, data.D12, -np.eye(r)]])


def lmi_h2(data: LMIData, v: Variables) -> Array:
    """The matrix of 7.27 (negative definite for ``J_H2 <= x0^T X1^-1 x0``)."""
    n, m, q, r, p = data.dims
    X1 = v.X1(data)
    L11 = _descriptor_block(data, v, X1)
    L12 = np.vstack([(v.Xt @ data.N).T @ data.S2, np.zeros((n, m))])
    L13 = np.vstack([X1 @ data.S1, np.zeros((n, n))])
    return np.block([[L11, L12, L13],
                     [L12.T, -data.S2, np.zeros((m, n))],
                     [L13.T, np.zeros((n, m)), -data.S1]])


def lmi_j0(data: LMIData, v: Variables, x0: Array) -> Array:
    """``[[J, x0^T], [x0, X1]]``, positive semidefinite iff ``J >= x0^T X1^-1 x0``."""
    X1 = v.X1(data)
    x0 = np.asarray(x0, dtype=np.float64).reshape(-1, 1)
    return np.block([[np.array([[v.J]]), x0.T], [x0, X1]])


def _inv_sqrt(S: Array) -> Array:
    w, Q = np.linalg.eigh(0.5 * (S + S.T))
    return (Q / np.sqrt(w)) @ Q.T


def h2_normalizer(data: LMIData) -> Array:
    """``R = diag(I, S2^-1/2, S1^-1/2)``: ``R L_2 R^T`` is 7.27 with ``-I`` blocks."""
    n, m, q, r, p = data.dims
    R = np.zeros((3 * n + m, 3 * n + m))
    R[:2 * n, :2 * n] = np.eye(2 * n)
    R[2 * n:2 * n + m, 2 * n:2 * n + m] = _inv_sqrt(data.S2)
    R[2 * n + m:, 2 * n + m:] = _inv_sqrt(data.S1)
    return R


def gain_from_variables(data: LMIData, v: Variables) -> Array:
    """The gain 7.28, ``K = (I + X1tilde X1hat^-1 D21)^-1 X1tilde X1hat^-1``."""
    Kt = np.linalg.solve(v.X1hat(data).T, v.Xt.T).T  # X1tilde X1hat^-1
    m = Kt.shape[0]
    return np.linalg.solve(np.eye(m) + Kt @ data.D21, Kt)

