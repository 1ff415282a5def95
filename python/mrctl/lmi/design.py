r"""Mixed H2/Hinf static output feedback (seed ch. 7): `mixed_h2_hinf_sof`.

Minimizes ``gamma`` subject to 7.22 (``mode="hinf"``) or to 7.22 and 7.27
(``mode="mixed"``), with Lemma 1's ``C2 X1 = X1hat C2`` built in (7.15-7.16) and
``X1 > 0``; or, given ``gamma``, minimizes the guaranteed H2 cost
``J0 = x0^T X1^-1 x0`` (7.6) through ``[[J, x0^T], [x0, X1]] >= 0``. The conic problem
is solved with clarabel's PSD cones on an exactly scaled copy (`mrctl.lmi.scaling`),
the gain is 7.28, and every design is verified (`mrctl.lmi.verify`) before it is
returned. Interior-point optima of such problems sit on the boundary of the LMIs' set
(and for 7.30, badly conditioned, often outside it): the objective is then fixed at a
level, the LMIs' common margin maximized there, and the least level whose point verifies
is searched for (doubling and bisection) around the solver's optimum. Where those
margins are rounding noise near the optimum (the 3-story ``mode="hinf"`` problem, whose
bisection otherwise stops 5 % above it), the optimum is blended with the verified point
(the LMIs are affine in the variables: the blend stays feasible) and the blend nearest
the optimum that verifies is kept (docs/seed-readings.md #27).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import float_array, real
from ..exceptions import (
    DesignVerificationError,
    InfeasibleDesign,
    NonFiniteError,
    ParameterError,
    ShapeError,
)
from .conic import ConicSolution, MatrixInequality, solve_conic
from .problem import (
    Layout,
    Plant,
    Variables,
    gain_from_variables,
    h2_normalizer,
    lmi_h2,
    lmi_hinf,
    lmi_j0,
    plant_data,
)
from .scaling import Scaling, auto_scaling, identity_scaling, scale, unscale_variables
from .verify import Verification, verify_design

__all__ = ["mixed_h2_hinf_sof", "MixedDesign", "MODES"]

MODES = ("mixed", "hinf")
_INFEASIBLE = ("PrimalInfeasible", "AlmostPrimalInfeasible", "DualInfeasible",
               "AlmostDualInfeasible")

_CONVERGED = ("Solved", "AlmostSolved")

Array = NDArray[np.float64]
# A verified design at a point: (K, gamma, verification); an attempt: (found, error).
Found = tuple[Array, float, Verification]
Attempt = Callable[[ConicSolution, "Variables | None"], tuple["Found | None", "Exception | None"]]
AtLevel = Callable[[float], tuple[ConicSolution, "Variables | None", "Found | None",
                                  "Exception | None"]]


@dataclass(frozen=True, eq=False)
class MixedDesign:
    """Result of `mixed_h2_hinf_sof`.

    Attributes
    ----------
    K : ndarray, shape (m, p)
        The static gain 7.28: ``u = K y_o``.
    gamma : float
        The Hinf bound the LMIs certify (``||T_{y_c w}||_inf < gamma``).
    J0 : float or None
        Guaranteed H2 cost ``x0^T X1^-1 x0`` (7.4, 7.6), if ``x0`` was given and
        ``mode="mixed"`` (only 7.27 makes it a bound).
    status : str
        Clarabel's status.
    mode : str
    verification : Verification
        The figures of the checks run before returning.
    X1 : ndarray
        Lyapunov variable of the plant's own coordinates (``P1^-1`` of 7.13).
    X1hat, X1tilde : ndarray
        Lemma 1's ``X1hat`` and ``X1tilde = K~ X1hat``.
    scaling : Scaling
    variables : Variables
        The plant's own (unscaled) variables.
    solver : ConicSolution
        The solve whose point was verified and returned.
    optimum_status : str
        Clarabel's status for the optimum itself (phase 1).
    optimum_gamma, optimum_J0 : float
        The phase-1 optimum (minimized ``gamma``, or ``J0`` at fixed ``gamma``) as the
        solver reported it; not verified.
    backoff : float
        ``gamma / optimum_gamma - 1`` (or ``J0 / optimum_J0 - 1``): positive when the
        solver's optimum failed verification and the level was raised, zero or negative
        when it verified (margin-maximizing points are also tried below it).
    """

    K: Array
    gamma: float
    J0: float | None
    status: str
    mode: str
    verification: Verification
    X1: Array
    X1hat: Array
    X1tilde: Array
    scaling: Scaling
    variables: Variables
    solver: ConicSolution
    optimum_status: str
    optimum_gamma: float
    optimum_J0: float | None
    backoff: float

    def summary(self) -> dict[str, Any]:
        """Gain, bounds, status and verification figures as a plain dict."""
        return {"K": self.K.tolist(), "gamma": self.gamma, "J0": self.J0,
                "status": self.status, "mode": self.mode, "backoff": self.backoff,
                "optimum_gamma": self.optimum_gamma, "optimum_status": self.optimum_status,
                "solve_time_s": self.solver.solve_time,
                "iterations": self.solver.iterations, **self.verification.as_dict()}


def _blend(a: Variables, b: Variables, lam: float) -> Variables:
    """``lam a + (1 - lam) b``: the LMIs are affine in the variables, so a blend of a
    point that violates them by ``eps`` and one that meets them with margin ``m`` meets
    them for ``lam < m / (m + eps)``."""
    return Variables(Z1=lam * a.Z1 + (1 - lam) * b.Z1, Z2=lam * a.Z2 + (1 - lam) * b.Z2,
                     X2=lam * a.X2 + (1 - lam) * b.X2, X3=lam * a.X3 + (1 - lam) * b.X3,
                     Xt=lam * a.Xt + (1 - lam) * b.Xt, g=lam * a.g + (1 - lam) * b.g,
                     J=lam * a.J + (1 - lam) * b.J)


def _segment(attempt: Attempt, sol: ConicSolution, opt: Variables, hi: Variables,
             found: Found, level_of: Callable[[Variables], float],
             rtol: float) -> tuple[float, Found, Variables]:
    """The verified point nearest the optimum on the segment from the verified ``hi`` to
    the (unverified) optimum ``opt``, by bisection on the blend weight; ``(level,
    found, variables)`` of the best verified blend (``hi`` itself if none)."""
    best: tuple[float, Found, Variables] = (level_of(hi), found, hi)
    lo_lam, hi_lam = 0.0, 1.0  # lam = 0: hi (verified); lam = 1: the optimum (not)
    while True:
        lam = 0.5 * (lo_lam + hi_lam)
        v = _blend(opt, hi, lam)
        f, _ = attempt(sol, v)
        if f is None:
            hi_lam = lam
        else:
            lo_lam = lam
            best = (level_of(v), f, v)
        if best[0] / level_of(opt) - 1.0 <= rtol or hi_lam - lo_lam < 1e-9:
            return best


def _bisect(at_level: AtLevel, lo: float, hi: float, found: Found, hi_sol: ConicSolution,
            hi_vs: Variables, rtol: float) -> tuple[float, Found, ConicSolution, Variables]:
    """Least verified level in ``(lo, hi]`` (``hi`` verified), by bisection in log."""
    while hi / lo - 1.0 > rtol:
        mid = float(np.sqrt(lo * hi))
        s2, v2, f2, _ = at_level(mid)
        if f2 is None or v2 is None:
            lo = mid
        else:
            hi, found, hi_sol, hi_vs = mid, f2, s2, v2
    return hi, found, hi_sol, hi_vs


def _check_stabilizable(plant: Plant) -> None:
    """`InfeasibleDesign` (``status = "NotStabilizable"``) when a mode of ``A`` with
    ``Re(lambda) >= 0`` is not reachable from ``B1`` or not seen by ``C2`` (PBH rank
    test, Hautus 1969): no gain ``u = K y_o`` moves it, so the LMIs have no strictly
    feasible point, and the solver's near-boundary points only fail verification."""
    A, B, C = plant.A, plant.B1, plant.C2
    n = A.shape[0]
    scale = max(1.0, float(np.linalg.norm(A, 2)))
    for lam in np.linalg.eigvals(A):
        if lam.real < -1e-12 * scale:
            continue
        shifted = A - lam * np.eye(n)
        for which, M in (("reachable from the control input B1",
                          np.hstack([shifted, B.astype(complex)])),
                         ("seen by the measured output C2",
                          np.vstack([shifted, C.astype(complex)]))):
            sv = np.linalg.svd(M, compute_uv=False)
            if sv[-1] <= 1e-10 * max(scale, float(sv[0])):  # rank < n
                raise InfeasibleDesign(
                    f"no static output feedback stabilizes the plant: the mode "
                    f"lambda = {lam.real:.6g}{lam.imag:+.6g}j of A (Re >= 0) is not {which} "
                    "(PBH rank test)", argument="A", status="NotStabilizable",
                    eigenvalue=complex(lam))


def mixed_h2_hinf_sof(A: ArrayLike, B1: ArrayLike, B2: ArrayLike, C1: ArrayLike,
                      D11: ArrayLike, D12: ArrayLike, C2: ArrayLike, D21: ArrayLike,
                      S1: ArrayLike, S2: ArrayLike, mode: str = "mixed", *,
                      x0: ArrayLike | None = None, gamma: float | None = None,
                      scaling: Scaling | str = "auto", margin: float = 1e-7,
                      tol: float = 1e-9,
                      level_rtol: float = 1e-3, max_doublings: int = 24) -> MixedDesign:
    r"""Mixed H2/Hinf static output-feedback gain by the LMIs 7.22 and 7.27.

    Plant 7.1-7.3 (``x' = A x + B1 u + B2 w``, ``y_c = C1 x + D11 u + D12 w``,
    ``y_o = C2 x + D21 u``), control ``u = K y_o`` (7.7), H2 weights ``S1``, ``S2``
    (7.4).

    Parameters
    ----------
    A, B1, B2, C1, D11, D12, C2, D21, S1, S2 : array_like
        See `mrctl.lmi.problem.Plant` for the shapes; ``C2`` of full row rank
        ``p < n``.
    mode : {"mixed", "hinf"}
        ``"mixed"``: 7.22 and 7.27; ``"hinf"``: 7.22 only.
    x0 : array_like, shape (n,), optional
        Initial state for ``J0 = x0^T X1^-1 x0`` (in the plant's units).
    gamma : float, optional
        If given, ``gamma`` is fixed and ``J0`` minimized (7.6; needs ``x0`` and
        ``mode="mixed"``); otherwise ``gamma`` is minimized.
    scaling : Scaling or {"auto", "none"}
        Scaling of the conic problem (`mrctl.lmi.scaling`); the result is in the plant's
        own units either way. ``"auto"`` solves with a uniform and with a balancing
        state scaling (`auto_scaling`) and returns the better verified design (lower
        ``gamma``, or ``J0`` at fixed ``gamma``).
    margin : float
        Strictness: the scaled LMIs are solved as ``<= -margin I`` and ``X1 >= margin I``.
    tol : float
        Clarabel's feasibility and gap tolerances.
    level_rtol : float
        If the optimum fails verification (an interior-point optimum sits on the
        boundary of the LMIs' set, within rounding, or the solver stops short), the
        objective is fixed at a level and the LMIs' common margin ``t`` maximized
        (``L + t I <= 0``); the least level whose point has ``t > 0`` and verifies is
        found by doubling ``gamma`` (or ``J0``) and bisection to ``level_rtol``
        (relative, on ``gamma^2`` or ``J0``). If the optimum verifies, levels below it
        are tried the same way (halving ``gamma``), as the solver may stop short. If the
        bisection ends farther than ``level_rtol`` from the optimum, the blend of the
        optimum and the verified point nearest the optimum that verifies is taken
        when it is lower.
    max_doublings : int
        Doublings of ``gamma`` (or of ``J0``) tried before giving up.

    Returns
    -------
    MixedDesign

    Raises
    ------
    ShapeError, NonFiniteError, ParameterError
        For bad matrices (see `Plant`; ``B2 = 0``: no disturbance), an unknown
        ``mode``, ``gamma`` without ``x0`` or with ``mode="hinf"``, or a non-positive
        ``gamma``.
    InfeasibleDesign
        If a mode of ``A`` with ``Re >= 0`` is not reachable from ``B1`` or not seen by
        ``C2`` (``status = "NotStabilizable"``, checked before solving), if the solver
        finds the LMIs infeasible, or no objective level has a point
        with margin ``t >= margin`` (``status`` holds clarabel's status, ``margin`` the
        largest margin found).
    DesignVerificationError
        If the solver's point fails verification (``checks``, ``verification``).

    Examples
    --------
    >>> from mrctl.lmi import presets
    >>> prob = presets.three_story_problem()
    >>> d = mixed_h2_hinf_sof(*prob.matrices(), mode="hinf")
    >>> d.verification.failed, d.gamma > d.verification.hinf_norm > 1128.0
    ([], True)
    """
    if mode not in MODES:
        raise ParameterError(f"argument `mode` = {mode!r}: use one of {MODES}", argument="mode")
    # Plant.__post_init__ validates the array_likes and stores them as float arrays.
    mats: dict[str, Any] = dict(A=A, B1=B1, B2=B2, C1=C1, D11=D11, D12=D12, C2=C2, D21=D21,
                                S1=S1, S2=S2)
    plant = Plant(**mats)
    n, m, q, r, p = plant.dims
    x0v = None
    if x0 is not None:
        x0v = float_array("x0", x0).ravel()
        if x0v.size != n:
            raise ShapeError(f"argument `x0` has {x0v.size} entries for {n} states",
                             argument="x0")
        if not np.all(np.isfinite(x0v)):
            raise NonFiniteError("argument `x0` holds NaN or infinite entries", argument="x0")
    if gamma is not None:
        gamma = real("gamma", gamma, positive=True)
        if mode != "mixed":
            raise ParameterError("argument `gamma`: minimizing J0 at a fixed gamma needs "
                                 "the H2 LMI 7.27, mode='mixed'", argument="gamma")
        if x0v is None:
            raise ParameterError("argument `gamma` fixes the Hinf bound and minimizes J0, "
                                 "which needs `x0`", argument="gamma")
        if not (np.isfinite(gamma) and gamma > 0):
            raise ParameterError(f"argument `gamma` = {gamma!r} must be positive and finite",
                                 argument="gamma")
    if not np.any(plant.B2):
        raise ParameterError("argument `B2` is zero: no disturbance enters the plant, so "
                             "any stabilizing gain meets every Hinf bound (7.22) and there "
                             "is nothing to design; give the disturbance input", argument="B2")
    _check_stabilizable(plant)
    if isinstance(scaling, Scaling):
        candidates = [scaling]
    elif isinstance(scaling, str) and scaling == "auto":
        candidates = [auto_scaling(plant, states="uniform"), auto_scaling(plant, states="balance")]
    elif isinstance(scaling, str) and scaling == "none":
        candidates = [identity_scaling(plant)]
    else:
        raise ParameterError(f"argument `scaling` = {scaling!r}: use 'auto', 'none' or a "
                             "Scaling", argument="scaling")
    results: list[MixedDesign] = []
    errors: list[Exception] = []
    for sc in candidates:
        try:
            results.append(_design(plant, sc, mode, x0v, gamma, margin, tol, level_rtol,
                                   max_doublings))
        except (InfeasibleDesign, DesignVerificationError) as err:
            errors.append(err)
    if not results:
        # Infeasibility is reported only if every scaling found the LMIs infeasible.
        for e in errors:
            if isinstance(e, DesignVerificationError):
                raise e
        # Prefer the solver's own infeasibility certificate to a margin search.
        certified = [e for e in errors if getattr(e, "status", "") in _INFEASIBLE]
        raise (certified or errors)[0]
    key = (lambda d: d.gamma) if gamma is None else (lambda d: d.J0)
    return min(results, key=key)


def _design(plant: Plant, sc: Scaling, mode: str, x0v: Array | None, gamma: float | None,
            margin: float, tol: float, level_rtol: float, max_doublings: int) -> MixedDesign:
    """`mixed_h2_hinf_sof` with one scaling."""
    n, m, q, r, p = plant.dims
    data = scale(plant, sc)
    xs0 = None if x0v is None else x0v / sc.t
    R = h2_normalizer(data) if mode == "mixed" else None
    to_scaled_g = (sc.sw / sc.sc) ** 2  # g_s = g (s_w / s_c)^2
    fixed_g = None if gamma is None else float(gamma) ** 2 * to_scaled_g

    def run(g_fix: float | None, j_fix: float | None,
            with_t: bool) -> tuple[ConicSolution, Variables | None]:
        layout = Layout(n, m, p, with_j=xs0 is not None and gamma is not None,
                        with_t=with_t)

        def unpack(x: Array) -> Variables:
            v = layout.unpack(x)
            if g_fix is not None or j_fix is not None:
                v = Variables(Z1=v.Z1, Z2=v.Z2, X2=v.X2, X3=v.X3, Xt=v.Xt,
                              g=v.g if g_fix is None else g_fix,
                              J=v.J if j_fix is None else j_fix)
            return v

        def t_of(x: Array) -> float:
            return float(x[layout.i_t]) if with_t else 0.0

        def hinf(x: Array) -> Array:
            L = lmi_hinf(data, unpack(x))
            return L + t_of(x) * np.eye(L.shape[0])

        def h2(x: Array) -> Array:
            assert R is not None  # mode == "mixed"
            L = R @ lmi_h2(data, unpack(x)) @ R.T
            return L + t_of(x) * np.eye(L.shape[0])

        def z_block(x: Array) -> Array:
            v = unpack(x)
            Z = np.zeros((n, n))
            Z[:p, :p] = v.Z1
            Z[p:, p:] = v.Z2
            return Z - t_of(x) * np.eye(n)

        cons = [MatrixInequality("7.22", hinf, -1, margin),
                MatrixInequality("X1>0", z_block, +1, margin)]
        if mode == "mixed":
            cons.append(MatrixInequality("7.27", h2, -1, margin))
        if layout.with_j:
            x0s = xs0
            assert x0s is not None  # with_j
            cons.append(MatrixInequality("J0", lambda x: lmi_j0(data, unpack(x), x0s), +1,
                                         0.0))
        c = np.zeros(layout.size)
        if with_t:  # maximize the margin t <= 1: a well-centred point
            cons.append(MatrixInequality("t<=1", lambda x: np.array([[1.0 - t_of(x)]]), +1,
                                         0.0))
            c[layout.i_t] = -1.0
        elif layout.with_j:
            c[layout.i_j] = 1.0
        else:
            c[layout.i_g] = 1.0
        sol = solve_conic(c, cons, tol=tol)
        return sol, (unpack(sol.x) if np.all(np.isfinite(sol.x)) else None)

    def attempt(sol: ConicSolution, vs: Variables | None) -> tuple[Found | None,
                                                                   Exception | None]:
        if vs is None:
            return None, None
        try:
            # A singular X1hat (or I + X1tilde X1hat^-1 D21) at the solver's point: no
            # gain 7.28 there, a point that fails like one that does not verify.
            K_s = gain_from_variables(data, vs)
            K = sc.su[:, None] * K_s / sc.so  # K = S_u K_s S_o^-1
            g_out = float(np.sqrt(max(vs.g, 0.0) / to_scaled_g))
            return (K, g_out, verify_design(plant, sc, vs, K, g_out, mode, x0v)), None
        except (DesignVerificationError, np.linalg.LinAlgError) as err:
            return None, err

    # Phase 1: the optimum (gamma, or J0 at fixed gamma).
    sol1, vs1 = run(fixed_g, None, False)
    if sol1.status in _INFEASIBLE:
        raise InfeasibleDesign(
            f"the LMIs ({mode}) are infeasible: clarabel status {sol1.status}",
            argument="mode", status=sol1.status)
    if vs1 is None:
        raise InfeasibleDesign(f"clarabel returned no solution: status {sol1.status}",
                               argument="mode", status=sol1.status)
    found, err = attempt(sol1, vs1)
    found_at_optimum = found
    level1 = vs1.g if gamma is None else vs1.J
    if not (np.isfinite(level1) and level1 > 0):
        level1 = 1.0
    margins: list[float] = []

    def at_level(level: float) -> tuple[ConicSolution, Variables | None, Found | None,
                                        Exception | None]:
        """Margin-maximizing point at a fixed objective level, verified or not."""
        g_try, j_try = (level, None) if gamma is None else (fixed_g, level)
        s2, v2 = run(g_try, j_try, True)
        if s2.status in _INFEASIBLE or v2 is None:
            return s2, v2, None, None
        if s2.status in _CONVERGED:  # a stalled solve's margin means nothing
            margins.append(float(s2.x[-1]))
        if not (np.isfinite(s2.x[-1]) and s2.x[-1] > 0):  # margin t* <= 0: infeasible
            return s2, v2, None, None
        f2, e2 = attempt(s2, v2)
        return s2, v2, f2, e2

    if found is None:
        # The optimum is too close to the boundary to verify, or not a point of the set
        # at all (the 3-story problem): the least level whose margin-maximizing point
        # verifies, by doubling then bisection.
        lo, hi, level = level1, None, level1
        sol = sol1
        for _ in range(max_doublings):
            level *= 4.0  # the objective is gamma^2 (or J0): a factor 2 in gamma
            sol, vs, found_hi, err_hi = at_level(level)
            if found_hi is not None:
                hi, found, hi_sol, hi_vs = level, found_hi, sol, vs
                break
            lo = level
            err = err_hi if err_hi is not None else err
        if hi is None:
            finite = [m for m in margins if np.isfinite(m)]
            best = max(finite) if finite else float("nan")
            if not best >= margin:  # no level has a point with the required margin
                found_margin = (f"the largest margin t (L + t I <= 0) is {best:.3g}"
                                if finite else "no margin-maximizing solve converged to a "
                                "finite margin t (L + t I <= 0)")
                raise InfeasibleDesign(
                    f"the LMIs ({mode}) are infeasible: {found_margin} up to "
                    f"{max_doublings} doublings of the objective (clarabel status "
                    f"{sol.status}; optimum status {sol1.status})",
                    argument="mode", status=sol.status, margin=best)
            if isinstance(err, DesignVerificationError):
                err.status = sol.status
                raise err
            raise DesignVerificationError(
                f"the LMIs ({mode}) have no verifiable solution up to {max_doublings} "
                f"doublings of the objective: clarabel status {sol.status}",
                checks=["solve"], status=sol.status)
    else:
        # The optimum verified, but an interior-point method may stop short on such
        # problems: look below it with margin-maximizing points.
        hi, hi_sol, hi_vs, lo, level = level1, sol1, vs1, None, level1
        for _ in range(max_doublings):
            level /= 4.0
            s2, v2, f2, _ = at_level(level)
            if f2 is None:
                lo = level
                break
            hi, found, hi_sol, hi_vs = level, f2, s2, v2
    # Either search ended at a verified level: its point and design are set.
    assert found is not None and hi_vs is not None
    if lo is not None:
        hi, found, hi_sol, hi_vs = _bisect(at_level, lo, hi, found, hi_sol, hi_vs,
                                           level_rtol)
    if found_at_optimum is None and hi / level1 - 1.0 > level_rtol:
        # The bisection did not reach its tolerance of the optimum: the margins of the
        # solves near the optimum are rounding noise (the 3-story hinf problem). The
        # optimum failed verification by a hair (an interior-point optimum on the
        # boundary of the LMIs' set): blend it with the verified point, which the LMIs'
        # affinity keeps feasible, and keep the blend nearest the optimum that verifies.
        def level_of(v: Variables) -> float:
            return v.g if gamma is None else v.J

        seg_level, seg_found, seg_vs = _segment(attempt, hi_sol, vs1, hi_vs, found,
                                                level_of, level_rtol)
        if seg_level < hi:
            hi, found, hi_vs = seg_level, seg_found, seg_vs
    sol, vs = hi_sol, hi_vs
    backoff = float(np.sqrt(hi / level1) - 1.0) if gamma is None else float(hi / level1 - 1.0)
    K, g_out, ver = found
    v = unscale_variables(vs, sc)
    d0 = plant_data(plant)
    return MixedDesign(K=K, gamma=g_out, J0=ver.j0 if mode == "mixed" else None,
                       status=sol.status, mode=mode,
                       verification=ver, X1=v.X1(d0), X1hat=v.X1hat(d0), X1tilde=v.Xt,
                       scaling=sc, variables=v, solver=sol, optimum_status=sol1.status,
                       optimum_gamma=float(np.sqrt(max(vs1.g, 0.0) / to_scaled_g)),
                       optimum_J0=(float(vs1.J * sc.sc ** 2) if gamma is not None
                                   else None),
                       backoff=float(backoff))
