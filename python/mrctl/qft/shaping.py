r"""Loop shaping: checking ``L_0 = G P_0`` against the bounds, robust closed-loop
stability over the plant set, and automatic fixed-structure loop shaping.

`auto_shape` searches the pole and zero locations of a fixed-structure compensator
(real and complex pairs, DC-normalized as in `Compensator.from_factors`). For a given
shape ``S`` (unit gain) the gain ``k`` enters the Nichols chart as a vertical shift, so
the set of admissible ``20 log10 k`` is exact: at every bound frequency the forbidden
gain intervals at the phase of ``S P_0`` (recomputed there, not interpolated), shifted by
``|S P_0|`` in dB; their union is removed. The smallest admissible ``k`` whose nominal
closed loop is stable is taken, and the shape is chosen by differential evolution to
minimize the high-frequency gain ``|G(j omega_hf)|`` subject to closed-loop stability of
every plant of the set. This is the "optimal controller ... having the minimum gain,
lying on the bounds" of the seed's 6.1 (Horowitz 1991, *Survey of quantitative feedback
theory*, Int. J. Control 53(2); the fixed-structure search follows the idea of Chait &
Yaniv 1993 and of the QFT toolbox's automatic loop shaping, Borghesani et al. 1995).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._typing import ComplexArray, FloatArray
from ..exceptions import InfeasibleDesign, ParameterError, SettingError, ShapeError
from .bounds import Bound, _merge
from .controller import Compensator
from .plants import UncertainPlant
from .specs import Spec

__all__ = ["LoopCheck", "check_loop", "StabilityReport", "closed_loop_stability",
           "ShapingResult", "auto_shape"]


def _bound_nominal(b: Bound) -> complex:
    if not b._parts:
        raise ParameterError("bound carries no template; pass `nominal`", argument="nominal")
    return complex(b._parts[0][2])


@dataclass(frozen=True)
class LoopCheck:
    """Result of `check_loop`: per bound frequency the nominal loop and its margin.

    ``margin_db[k] >= 0`` means ``L_0(j omega_k)`` lies outside the forbidden set
    (``+inf`` where the phase carries no bound); ``ok`` is True if all do.
    """

    omega: NDArray[np.float64]
    L0: NDArray[np.complex128]
    phase_deg: NDArray[np.float64]
    gain_db: NDArray[np.float64]
    margin_db: NDArray[np.float64]

    @property
    def ok(self) -> bool:
        return bool(np.all(self.margin_db >= -1e-9))


def check_loop(controller: Compensator, bound_list: Sequence[Bound],
               nominal: ArrayLike | None = None) -> LoopCheck:
    """Check the nominal loop ``L_0 = G P_0`` against bounds (one per frequency).

    Parameters
    ----------
    controller : Compensator
    bound_list : sequence of Bound
        Typically the combined bound of each frequency (`combine`).
    nominal : array_like of complex, optional
        ``P_0(j omega_k)``, one per bound; default: the bounds' own nominal values.

    Raises
    ------
    ShapeError
        If ``nominal`` does not have one value per bound.
    """
    bl = list(bound_list)
    w = np.array([b.omega for b in bl])
    if nominal is None:
        P0 = np.array([_bound_nominal(b) for b in bl])
    else:
        P0 = np.atleast_1d(np.asarray(nominal, dtype=np.complex128))
        if P0.shape != w.shape:
            raise ShapeError(f"argument `nominal` has {P0.size} values for {w.size} bounds",
                             argument="nominal")
    L0 = controller.freqresp(w) * P0
    ph = np.degrees(np.angle(L0))
    gain = 20 * np.log10(np.abs(L0))
    margin = np.array([b.margin_db(ph[k], gain[k])[0] for k, b in enumerate(bl)])
    return LoopCheck(w, L0, np.mod(ph, 360.0) - 360.0, gain, margin)


def _padd(p: NDArray[np.float64], q: NDArray[np.float64]) -> NDArray[np.float64]:
    n = max(p.size, q.size)
    return np.pad(p, (n - p.size, 0)) + np.pad(q, (n - q.size, 0))


def _roots_batch(polys: NDArray[np.float64]) -> NDArray[np.complex128]:
    """Roots of equal-length polynomials (rows, leading coefficient non-zero)."""
    c = polys[:, 1:] / polys[:, :1]
    d = c.shape[1]
    if d == 0:
        return np.empty((polys.shape[0], 0), dtype=np.complex128)
    comp = np.zeros((polys.shape[0], d, d))
    comp[:, 0, :] = -c
    if d > 1:
        comp[:, np.arange(1, d), np.arange(d - 1)] = 1.0
    return np.linalg.eigvals(comp).astype(np.complex128)


def _char_roots(num_g: FloatArray, den_g: FloatArray,
                tfs: Sequence[tuple[FloatArray, FloatArray]]) -> list[NDArray[np.complex128]]:
    polys = [_padd(np.convolve(den_g, d), np.convolve(num_g, n)) for n, d in tfs]
    size = max(p.size for p in polys)
    polys = [np.pad(p, (size - p.size, 0)) for p in polys]
    if all(p[0] != 0 for p in polys):
        return list(_roots_batch(np.array(polys)))
    return [np.roots(p).astype(np.complex128) for p in polys]


@dataclass(frozen=True)
class StabilityReport:
    """Closed-loop poles' largest real part per plant of the set (`closed_loop_stability`)."""

    max_real: NDArray[np.float64]
    unstable: tuple[dict[str, Any], ...]

    @property
    def stable(self) -> bool:
        return not self.unstable


def closed_loop_stability(controller: Compensator, plant: UncertainPlant) -> StabilityReport:
    """Closed-loop stability of ``1 + G P = 0`` for every plant of the set (roots of
    ``den_G den_P + num_G num_P``).

    The check covers the grid of ``plant``: refine the grid to cover an interval set.
    """
    mr = _max_real(controller.num, controller.den, plant.tfs())
    return StabilityReport(mr, tuple(plant.grid[i] for i in np.nonzero(mr >= 0)[0]))


def _max_real(num: FloatArray, den: FloatArray,
              tfs: Sequence[tuple[FloatArray, FloatArray]]) -> NDArray[np.float64]:
    return np.array([r.real.max() if r.size else -np.inf for r in _char_roots(num, den, tfs)])


@dataclass(frozen=True)
class ShapingResult:
    """Result of `auto_shape`.

    Attributes
    ----------
    controller : Compensator
    hf_gain : float
        The minimized high-frequency gain: ``lim |G(s)|`` for a biproper structure,
        else ``|G(j omega_hf)|``.
    omega_hf : float
    check : LoopCheck
        The nominal loop against the bounds (``check.ok`` is True).
    stability : StabilityReport
        Closed loop over the plant set (``stable`` is True).
    trivial : bool
        True when no bound limits the gain from below: any small enough gain, down to
        ``gain_floor_db``, meets every bound.
    """

    controller: Compensator
    hf_gain: float
    omega_hf: float
    check: LoopCheck
    stability: StabilityReport
    trivial: bool


def _shape(x: FloatArray, nz: int, npl: int, ncz: int, ncp: int, n_int: int) -> Compensator:
    i = 0
    rz = -10.0 ** x[i:i + nz]
    i += nz
    rp = -10.0 ** x[i:i + npl]
    i += npl
    cz = [(10.0 ** x[i + 2 * j], x[i + 2 * j + 1]) for j in range(ncz)]
    i += 2 * ncz
    cp = [(10.0 ** x[i + 2 * j], x[i + 2 * j + 1]) for j in range(ncp)]
    return Compensator.from_factors(1.0, rz, rp, cz, cp, integrators=n_int)


def _shape_forbidden(shapes: Sequence[Compensator], bl: Sequence[Bound],
                     P0: ComplexArray) -> list[NDArray[np.float64]]:
    """Per shape: union over bound frequencies of the forbidden compensator gains (dB)."""
    w = np.array([b.omega for b in bl])
    SP = np.array([S.freqresp(w) for S in shapes]) * P0[None, :]  # (n_shapes, n_freq)
    ph = np.degrees(np.angle(SP))
    base = 20 * np.log10(np.abs(SP))
    per: list[list[FloatArray]] = [[] for _ in shapes]
    for k, b in enumerate(bl):
        for j, iv in enumerate(b.at(ph[:, k])):
            per[j].append(iv - base[j, k])
    return [_merge(np.concatenate(p)) if p else np.empty((0, 2)) for p in per]


def _admissible_gain(S: Compensator, forb: FloatArray, gain_floor_db: float,
                     tfs_nom: Sequence[tuple[FloatArray, FloatArray]],
                     stable_nominal: bool = True) -> tuple[float | None, bool]:
    """Smallest admissible compensator gain (dB) for shape S, or None; and whether trivial."""
    # Allowed set: complement of forb, restricted to >= gain_floor_db.
    candidates = []
    lo = gain_floor_db
    for a, b in forb:
        if b <= lo:
            continue
        if a > lo:
            candidates.append((lo, a))
        lo = max(lo, b)
    candidates.append((lo, np.inf))
    trivial = bool(forb.shape[0] == 0 or forb[0, 0] > gain_floor_db)
    n0, d0 = tfs_nom[0]
    pa, pb = np.convolve(S.den, d0), np.convolve(S.num, n0)
    size = max(pa.size, pb.size)
    pa, pb = np.pad(pa, (size - pa.size, 0)), np.pad(pb, (size - pb.size, 0))
    for a, b in candidates:
        if not (np.isfinite(a) and a < b and a < 600.0):
            continue
        g0 = a + 1e-3 if a > gain_floor_db else a
        top = min(b, g0 + 60.0)
        gs = np.arange(g0, top, 1.0) if np.isfinite(top) and top > g0 else np.array([g0])
        if not stable_nominal:
            return float(gs[0]), trivial
        polys = pa[None, :] + (10.0 ** (gs / 20.0))[:, None] * pb[None, :]
        ok = polys[:, 0] != 0
        if not np.all(ok):
            continue
        r = _roots_batch(polys)
        stable = r.real.max(axis=1) < 0 if r.shape[1] else np.ones(gs.size, bool)
        if np.any(stable):
            return float(gs[np.argmax(stable)]), trivial
    return None, trivial


def auto_shape(bound_list: Sequence[Bound], plant: UncertainPlant, *, real_zeros: int = 1,
               real_poles: int = 1, complex_zeros: int = 0, complex_poles: int = 0,
               integrators: int = 0, omega_range: tuple[float, float] | None = None,
               omega_hf: float | None = None, gain_floor_db: float = -400.0,
               maxiter: int = 60, popsize: int = 12, seed: int = 0,
               validate_specs: Sequence[Spec] = (), validate_omegas: ArrayLike | None = None
               ) -> ShapingResult:
    """Fixed-structure compensator meeting every bound with the least HF gain.

    Parameters
    ----------
    bound_list : sequence of Bound
        One (combined) bound per design frequency.
    plant : UncertainPlant
        The plant set: its nominal plant gives ``P_0``; every plant must be stabilized.
    real_zeros, real_poles, complex_zeros, complex_poles, integrators : int
        The structure (all roots in the left half plane; complex damping in [0.05, 1.5]).
    omega_range : (float, float), optional
        Search range of root magnitudes, rad/s (default: bound frequencies / 100 to x 100).
    omega_hf : float, optional
        Where the HF gain is measured (default 100 x the highest bound frequency); for a
        biproper structure (as many zeros as poles, no integrators) the objective is the
        asymptotic gain ``lim |G(s)|`` instead (`Compensator.hf_gain`).
    gain_floor_db : float
        Lowest compensator gain considered, dB.
    maxiter, popsize, seed : int
        Differential evolution settings (`scipy.optimize.differential_evolution`).
    validate_specs, validate_omegas : optional
        Specs (e.g. ``RobustStability(2)``) that must also hold over the whole plant set
        on the dense grid ``validate_omegas`` (rad/s): a safeguard between and beyond the
        bound frequencies, where L_0 may pass close to -1. Violations are penalized in the
        search and the result must meet them.

    Raises
    ------
    SettingError
        Improper structure or bad settings.
    InfeasibleDesign
        If no compensator of the structure meets the bounds with a stable closed loop
        over the plant set (``status`` says which part failed).
    """
    bl = list(bound_list)
    if not bl:
        raise ParameterError("argument `bound_list` is empty", argument="bound_list")
    counts = (real_zeros, real_poles, complex_zeros, complex_poles)
    if any(int(c) != c or c < 0 for c in counts):
        raise SettingError("root counts must be non-negative integers", argument="real_zeros")
    if real_zeros + 2 * complex_zeros > real_poles + 2 * complex_poles + integrators:
        raise SettingError("the structure is not proper (more zeros than poles)",
                           argument="real_zeros")
    w = np.array([b.omega for b in bl])
    P0 = plant.nominal_freqresp(w)
    lo_w, hi_w = (w.min() / 100, w.max() * 100) if omega_range is None else omega_range
    if not (0 < lo_w < hi_w):
        raise SettingError("argument `omega_range` must satisfy 0 < lo < hi",
                           argument="omega_range")
    w_hf = 100.0 * w.max() if omega_hf is None else float(omega_hf)
    b_lo, b_hi = np.log10(lo_w), np.log10(hi_w)
    box = ([(b_lo, b_hi)] * (real_zeros + real_poles)
           + [(b_lo, b_hi), (0.05, 1.5)] * (complex_zeros + complex_poles))
    tfs = plant.tfs()
    tfs_nom = [plant.tf(dict(plant.nominal))]
    vspecs = list(validate_specs)
    if vspecs:
        if validate_omegas is None:
            raise SettingError("`validate_specs` needs `validate_omegas`",
                               argument="validate_omegas")
        wv = np.asarray(validate_omegas, dtype=np.float64)
        Pv = plant.freqresp(wv)
        Wv = [np.array([sp.weight(x) for x in wv]) for sp in vspecs]

    def dense_ratio(G: Compensator) -> float:
        if not vspecs:
            return 0.0
        Gv = np.broadcast_to(G.freqresp(wv), Pv.shape)
        L = Gv * Pv
        return max(float((sp.magnitude(L, Pv, Gv).max(axis=0) / W).max())
                   for sp, W in zip(vspecs, Wv))
    struct = (real_zeros, real_poles, complex_zeros, complex_poles, integrators)
    biproper = (integrators == 0 and real_zeros + 2 * complex_zeros
                == real_poles + 2 * complex_poles)

    def evaluate_many(X: FloatArray) -> list[tuple[Compensator | None, float | None, bool]]:
        shapes = [_shape(x, *struct) for x in X]
        forb = _shape_forbidden(shapes, bl, P0)
        out: list[tuple[Compensator | None, float | None, bool]] = []
        for S, f in zip(shapes, forb):
            g, trivial = _admissible_gain(S, f, gain_floor_db, tfs_nom)
            if g is None:
                out.append((None, None, trivial))
                continue
            G = S * 10.0 ** (g / 20.0)
            hf = G.hf_gain() if biproper else float(np.abs(G.freqresp(w_hf)))
            out.append((G, hf, trivial))
        return out

    def cost(XT: FloatArray) -> FloatArray:
        XT = np.atleast_2d(np.asarray(XT, dtype=np.float64).T).reshape(-1, len(box))
        res = np.empty(XT.shape[0])
        for j, (G, hf, _) in enumerate(evaluate_many(XT)):
            if G is None:
                res[j] = 1e6
                continue
            worst = _max_real(G.num, G.den, tfs).max()
            penalty = 0.0 if worst < 0 else 1e3 * (1.0 + worst)
            ratio = dense_ratio(G)
            penalty += 0.0 if ratio <= 1.0 else 1e2 * (1.0 + ratio)
            assert hf is not None  # set with G
            res[j] = np.log10(max(hf, 1e-300)) + penalty
        return res

    if box:
        import scipy.optimize  # slow to import: on first use

        res = scipy.optimize.differential_evolution(cost, box, maxiter=maxiter, popsize=popsize,
                                                    seed=seed, polish=False, tol=1e-8,
                                                    vectorized=True, updating="deferred")
        x = res.x
    else:
        x = np.zeros(0)
    G, hf, trivial = evaluate_many(np.atleast_2d(x))[0]
    if G is None or hf is None:
        raise InfeasibleDesign("no gain of the best shape meets every bound with a stable "
                               "nominal loop", status="bounds")
    stab = closed_loop_stability(G, plant)
    if not stab.stable:
        raise InfeasibleDesign(f"best compensator leaves {len(stab.unstable)} plants of the set "
                               "unstable", status="stability")
    ratio = dense_ratio(G)
    if ratio > 1.0 + 1e-9:
        raise InfeasibleDesign(f"best compensator exceeds a validation spec by a factor "
                               f"{ratio:.3g} on the dense grid", status="validation")
    chk = check_loop(G, bl, P0)
    if not chk.ok:
        raise InfeasibleDesign(f"best compensator violates the bounds by "
                               f"{-chk.margin_db.min():.3g} dB", status="bounds")
    G = Compensator(G.num, G.den, name="auto", input_unit=plant.output_unit,
                    output_unit=plant.input_unit)
    return ShapingResult(G, hf, w_hf, chk, stab, trivial)
