"""Assembly of affine matrix inequalities into clarabel's conic form and the solve.

Clarabel solves ``min q^T x  s.t.  A x + s = b, s in K`` (Goulart & Chen 2024,
arXiv:2405.12762). An inequality ``F(x) = F0 + sum_i x_i F_i <= -eps I`` becomes the PSD
cone block ``s = svec(-F(x) - eps I)``, i.e. ``A[:, i] = svec(F_i)`` and
``b = svec(-F0 - eps I)``; ``F(x) >= eps I`` the same with the signs flipped. The
``F_i`` are read off the affine map itself (``F(e_i) - F(0)``), so the LMIs are written
once (`mrctl.lmi.problem`) and used both here and in the verification.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import clarabel
import numpy as np
import scipy.sparse as sp
from numpy.typing import NDArray

from .svec import svec

__all__ = ["MatrixInequality", "ConicSolution", "solve_conic"]

Array = NDArray[np.float64]


@dataclass(frozen=True)
class MatrixInequality:
    """``F(x) <= -margin I`` (``sense = -1``) or ``F(x) >= margin I`` (``sense = +1``),
    ``F`` affine in ``x``."""

    name: str
    F: Callable[[Array], Array]
    sense: int
    margin: float = 0.0


@dataclass(frozen=True)
class ConicSolution:
    """Solver output: ``x``, clarabel's ``status`` (a string such as ``"Solved"``),
    objective, iterations and time (s, assembly excluded)."""

    x: Array
    status: str
    objective: float
    iterations: int
    solve_time: float
    assembly_time: float


def _affine(F: Callable[[Array], Array], size: int) -> tuple[Array, Array]:
    """``svec(F(0))`` and the columns ``svec(F(e_i) - F(0))``."""
    f0 = svec(F(np.zeros(size)))
    cols = np.empty((f0.size, size))
    e = np.zeros(size)
    for i in range(size):
        e[i] = 1.0
        cols[:, i] = svec(F(e)) - f0
        e[i] = 0.0
    return f0, cols


def solve_conic(c: Array, constraints: Sequence[MatrixInequality], *,
                tol: float = 1e-9, max_iter: int = 200, verbose: bool = False) -> ConicSolution:
    """Minimize ``c^T x`` subject to ``constraints`` with clarabel's PSD cones."""
    t0 = time.perf_counter()
    size = int(np.asarray(c).size)
    rows_a, rows_b, cones = [], [], []
    for con in constraints:
        f0, cols = _affine(con.F, size)
        k = int(round((np.sqrt(8 * f0.size + 1) - 1) / 2))
        eye = svec(np.eye(k))
        if con.sense < 0:  # s = -F(x) - eps I  =>  A = +cols, b = -f0 - eps
            rows_a.append(cols)
            rows_b.append(-f0 - con.margin * eye)
        else:  # s = F(x) - eps I  =>  A = -cols, b = f0 - eps
            rows_a.append(-cols)
            rows_b.append(f0 - con.margin * eye)
        cones.append(clarabel.PSDTriangleConeT(k))
    A = sp.csc_matrix(np.vstack(rows_a))
    A.eliminate_zeros()
    b = np.concatenate(rows_b)
    P = sp.csc_matrix((size, size))
    settings = clarabel.DefaultSettings()
    settings.verbose = verbose
    settings.tol_gap_abs = tol
    settings.tol_gap_rel = tol
    settings.tol_feas = tol
    settings.max_iter = max_iter
    # clarabel's supernodal faer factorization, one thread: with "auto" (qdldl) clarabel
    # 0.11 stops the mixed 3-story design at NumericalError on some CPUs (AVX-512 EPYC),
    # and one thread keeps the design bitwise reproducible.
    settings.direct_solve_method = "faer"
    settings.max_threads = 1
    t1 = time.perf_counter()
    solver = clarabel.DefaultSolver(P, np.asarray(c, dtype=np.float64), A, b, cones, settings)
    sol = solver.solve()
    t2 = time.perf_counter()
    status = str(sol.status).split(".")[-1]
    return ConicSolution(x=np.asarray(sol.x, dtype=np.float64), status=status,
                         objective=float(sol.obj_val), iterations=int(sol.iterations),
                         solve_time=t2 - t1, assembly_time=t1 - t0)
