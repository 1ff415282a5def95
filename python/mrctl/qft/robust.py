r"""Robust stability of ``1 + G P = 0`` over the parameter intervals, not only the grid.

For an uncertain plant whose characteristic polynomial
``p(s; theta) = den_G(s) den_P(s; theta) + num_G(s) num_P(s; theta)`` is affine in the
interval parameters (the seed's plants 6.14, 6.17, 6.26, 6.35 are: each parameter
enters one coefficient linearly), the set of polynomials over the box of intervals is a
polytope, and by the **edge theorem** (Bartlett, Hollot & Lin 1988, Math. Control
Signals Systems 1: 61-71) it is Hurwitz-stable if and only if every edge is. The edges
of the polytope are among the images of the box's edges (``d 2^(d-1)`` for ``d``
intervals); discrete parameters (`mrctl.qft.values`, e.g. the sign of ``z_0``) give one
box each.

Each edge ``p_lambda = (1 - lambda) p_0 + lambda p_1`` is checked exactly by **Bialas'
theorem** (Bialas 1985, Bull. Polish Acad. Sci. 33: 473-480): with ``p_0``, ``p_1``
stable and the leading coefficient of one sign along the edge, the segment is stable iff
``H_0^{-1} H_1`` has no real eigenvalue in ``(-inf, 0]``, ``H`` the ``(n-1) x (n-1)``
Hurwitz matrices (a root crossing the imaginary axis at ``j omega != 0`` makes
``det H_{n-1}`` vanish, and for a stable polynomial it cannot; a crossing at 0 makes
the constant coefficient, linear along the edge, change sign).

The affinity is checked numerically before the theorem is used (along the edges, the
mixed second differences of every face, and random interior points); a model that is
not affine is refused (`SettingError`) rather than certified by a theorem that does not
apply to it.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, NoReturn

import numpy as np
from numpy.typing import NDArray

from .._typing import FloatArray
from ..exceptions import SettingError
from .controller import Compensator
from .plants import UncertainPlant

__all__ = ["EdgeReport", "robust_stability", "hurwitz_matrix", "segment_stable"]

_AFFINE_RTOL = 1e-9


def hurwitz_matrix(p: NDArray[np.float64]) -> NDArray[np.float64]:
    """The ``n x n`` Hurwitz matrix of ``p`` (coefficients, highest power first).

    ``H[i, j] = a_{2j - i + 1}`` (0-based, ``a_k`` the ``k``-th coefficient from the
    highest, zero outside ``0..n``); ``p`` with a positive leading coefficient is
    Hurwitz-stable iff every leading principal minor is positive.

    Examples
    --------
    >>> hurwitz_matrix(np.array([1.0, 3.0, 3.0, 1.0]))      # (s + 1)^3
    array([[3., 1., 0.],
           [1., 3., 0.],
           [0., 3., 1.]])
    """
    a = np.asarray(p, dtype=np.float64)
    n = a.size - 1
    H = np.zeros((n, n))
    for i in range(n):
        for j in range(n):
            k = 2 * j - i + 1
            if 0 <= k <= n:
                H[i, j] = a[k]
    return H


def _stable(p: NDArray[np.float64]) -> bool:
    r = np.roots(p)
    return bool(r.size == 0 or np.all(r.real < 0))


def segment_stable(p0: NDArray[np.float64], p1: NDArray[np.float64]) -> tuple[bool, float | None]:
    """Whether every ``(1 - lambda) p0 + lambda p1``, ``lambda`` in [0, 1], is Hurwitz.

    Returns ``(stable, lambda_bad)``: ``lambda_bad`` is where a root reaches the
    imaginary axis (0 or 1 for an unstable end), or None.

    Examples
    --------
    >>> segment_stable(np.array([1.0, 2.0, 1.0]), np.array([1.0, 0.5, 4.0]))
    (True, None)
    >>> segment_stable(np.array([1.0, 1.0, 1.0, 0.5]),
    ...                np.array([1.0, 1.0, 1.0, 2.0]))   # unstable end: a0 > a1 a2
    (False, 1.0)
    """
    a0 = np.asarray(p0, dtype=np.float64)
    a1 = np.asarray(p1, dtype=np.float64)
    if a0.size != a1.size:
        raise SettingError("the ends of an edge must have the same degree", argument="p1")
    for lam, p in ((0.0, a0), (1.0, a1)):
        if not _stable(p):
            return False, lam
    if a0[0] * a1[0] <= 0:  # the degree drops along the edge
        return False, float(a0[0] / (a0[0] - a1[0])) if a0[0] != a1[0] else 0.0
    s0, s1 = np.sign(a0[0]), np.sign(a1[0])
    a0, a1 = a0 * s0, a1 * s1
    n = a0.size - 1
    if n <= 1:
        return True, None  # first order, positive coefficients at both ends: stable
    H0 = hurwitz_matrix(a0)[: n - 1, : n - 1]
    H1 = hurwitz_matrix(a1)[: n - 1, : n - 1]
    mu = np.linalg.eigvals(np.linalg.solve(H0, H1))
    scale = max(1.0, float(np.max(np.abs(mu))))
    bad = mu[(np.abs(mu.imag) <= 1e-10 * scale) & (mu.real <= 0)]
    if bad.size == 0:
        return True, None
    # det((1 - lambda) H0 + lambda H1) = 0 at mu = -(1 - lambda) / lambda.
    m = float(np.max(bad.real))
    return False, float(1.0 / (1.0 - m))


@dataclass(frozen=True)
class EdgeReport:
    """Result of `robust_stability`.

    Attributes
    ----------
    stable : bool
        Every polynomial of every box is Hurwitz (certified by the edge theorem).
    method : str
        ``"edge theorem"``.
    intervals : dict
        The interval parameters and their ranges.
    discrete : tuple of dict
        One combination of the discrete parameters per box.
    edges : int
        Edges checked.
    unstable : tuple of dict
        Per failing edge: the discrete values, the two end parameter points and the
        ``lambda`` where a root reaches the imaginary axis.
    """

    stable: bool
    method: str
    intervals: dict[str, tuple[float, float]]
    discrete: tuple[dict[str, float], ...]
    edges: int
    unstable: tuple[dict[str, Any], ...]


def _char(G: Compensator, plant: UncertainPlant, theta: dict[str, float]) -> NDArray[np.float64]:
    num, den = plant.tf(theta)
    a = np.convolve(G.den, den)
    b = np.convolve(G.num, num)
    n = max(a.size, b.size)
    return np.pad(a, (n - a.size, 0)) + np.pad(b, (n - b.size, 0))


def _check_affine(f: Callable[[dict[str, float]], FloatArray], names: list[str],
                  lo: dict[str, float], hi: dict[str, float], rng: np.random.Generator) -> None:
    d = len(names)

    def at(u: FloatArray) -> FloatArray:
        return f({k: lo[k] + u[i] * (hi[k] - lo[k]) for i, k in enumerate(names)})

    verts = {v: at(np.array(v, float)) for v in itertools.product((0, 1), repeat=d)}
    scale = max(float(np.max(np.abs(p))) for p in verts.values())
    tol = _AFFINE_RTOL * scale

    def fail(where: str) -> NoReturn:
        raise SettingError(f"the characteristic polynomial is not affine in the interval "
                           f"parameters ({where}): the edge theorem does not apply; check "
                           "the grid with `closed_loop_stability` instead",
                           argument="plant")

    for v in verts:
        for i in range(d):
            if v[i]:
                continue
            w = tuple(1 if j == i else v[j] for j in range(d))
            for lam in (0.25, 0.5, 0.75):
                u = np.array(v, float)
                u[i] = lam
                if np.max(np.abs(at(u) - ((1 - lam) * verts[v] + lam * verts[w]))) > tol:
                    fail(f"along {names[i]}")
            for j in range(i + 1, d):
                if v[j]:
                    continue
                vi = tuple(1 if k == i else v[k] for k in range(d))
                vj = tuple(1 if k == j else v[k] for k in range(d))
                vij = tuple(1 if k in (i, j) else v[k] for k in range(d))
                if np.max(np.abs(verts[v] - verts[vi] - verts[vj] + verts[vij])) > tol:
                    fail(f"{names[i]} and {names[j]} interact")
    for _ in range(4):
        u = rng.random(d)
        want = sum(np.prod([u[i] if v[i] else 1 - u[i] for i in range(d)]) * p
                   for v, p in verts.items())
        if np.max(np.abs(at(u) - want)) > tol:
            fail("inside the box")


def robust_stability(controller: Compensator, plant: UncertainPlant) -> EdgeReport:
    """Certify ``1 + G P = 0`` stable over the plant's parameter intervals (edge theorem).

    Parameters
    ----------
    controller : Compensator
    plant : UncertainPlant
        Its interval parameters (`mrctl.qft.interval`, `mrctl.qft.percent`) span the box;
        the discrete ones (`mrctl.qft.values`) are taken one combination at a time.

    Returns
    -------
    EdgeReport

    Raises
    ------
    SettingError
        If the characteristic polynomial is not affine in the interval parameters.

    Examples
    --------
    >>> from mrctl import qft
    >>> plant = qft.UncertainPlant(lambda k, a: ([k], [1.0, a, 0.0]),
    ...                            {"k": qft.interval(1.0, 10.0), "a": qft.interval(1.0, 5.0)},
    ...                            {"k": 5.0, "a": 2.0})
    >>> r = robust_stability(qft.Compensator([1.0, 1.0], [0.01, 1.0]), plant)
    >>> r.stable, r.edges
    (True, 4)
    """
    ranges = plant.ranges
    names = list(ranges)
    lo = {k: ranges[k][0] for k in names}
    hi = {k: ranges[k][1] for k in names}
    disc_names = [k for k in plant.parameters if k not in ranges]
    combos = [dict(zip(disc_names, c)) for c in
              itertools.product(*(np.unique(plant.parameters[k]) for k in disc_names))]
    rng = np.random.default_rng(0)
    unstable: list[dict[str, Any]] = []
    edges = 0
    d = len(names)
    for fixed in combos:
        def f(theta: dict[str, float], fixed: dict[str, float] = fixed) -> FloatArray:
            return _char(controller, plant, {**theta, **fixed})

        if d == 0:
            edges += 1
            ok, _ = segment_stable(f({}), f({}))
            if not ok:
                unstable.append({"discrete": fixed, "from": {}, "to": {}, "lambda": 0.0})
            continue
        _check_affine(f, names, lo, hi, rng)
        for v in itertools.product((0, 1), repeat=d):
            for i in range(d):
                if v[i]:
                    continue
                a = {k: (hi[k] if v[j] else lo[k]) for j, k in enumerate(names)}
                b = dict(a, **{names[i]: hi[names[i]]})
                edges += 1
                ok, lam = segment_stable(f(a), f(b))
                if not ok:
                    unstable.append({"discrete": fixed, "from": a, "to": b, "lambda": lam})
    return EdgeReport(not unstable, "edge theorem", dict(ranges), tuple(combos), edges,
                      tuple(unstable))
