"""Per-floor peak responses and their reduction percentages (Figs. 5.3-5.4).

The seed plots, per floor, the peak response of the uncontrolled building, of the
passive case and of the controlled one, with the reduction percentage
``100 (1 - peak / peak_reference)`` against the uncontrolled case. Here for the
interstory drift, the relative displacement and velocity and the absolute
acceleration, against the uncontrolled and optionally a passive run.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._validate import finite_array, float_array
from ..closed_loop import SimulationResult
from ..exceptions import NonFiniteError, ParameterError, ShapeError

__all__ = ["reductions", "reduction_percent", "Reductions", "QUANTITIES"]

#: Quantities compared, as keys of `SimulationResult.peaks`, with their units.
QUANTITIES = {"drift": "m", "q": "m", "qd": "m/s", "acc": "m/s^2"}

Peaks = SimulationResult | Mapping[str, ArrayLike]


def reduction_percent(peak: ArrayLike, reference: ArrayLike) -> NDArray[np.float64]:
    """``100 (1 - peak / reference)`` elementwise: positive when ``peak`` is smaller.

    Parameters
    ----------
    peak, reference : array_like
        Peak magnitudes of the same shape; ``reference`` > 0.

    Returns
    -------
    ndarray
        Reduction (%).

    Examples
    --------
    >>> reduction_percent([1.0, 3.0], [2.0, 2.0]).tolist()
    [50.0, -50.0]
    """
    p = float_array("peak", peak)
    r = float_array("reference", reference)
    if p.shape != r.shape:
        raise ShapeError(f"peaks of shape {p.shape} against a reference of shape {r.shape}",
                         argument="reference")
    if not (np.all(np.isfinite(p)) and np.all(np.isfinite(r))):
        raise NonFiniteError("peaks hold NaN or infinity", argument="peak")
    if np.any(r <= 0):
        raise ParameterError("a reference peak is zero: the reduction is undefined",
                             argument="reference")
    with np.errstate(over="ignore"):
        out = 100.0 * (1.0 - p / r)
    if not np.all(np.isfinite(out)):
        raise ParameterError("a peak is too large against its reference: the reduction "
                             "overflows", argument="peak")
    return out


def _peaks(name: str, run: Peaks) -> dict[str, NDArray[np.float64]]:
    src = run.peaks if isinstance(run, SimulationResult) else run
    if not isinstance(src, Mapping):
        raise ParameterError(f"argument `{name}` must be a SimulationResult or a mapping of "
                             "per-floor peaks", argument=name)
    missing = [q for q in QUANTITIES if q not in src]
    if missing:
        raise ParameterError(f"argument `{name}` lacks the peaks {', '.join(missing)}",
                             argument=name)
    return {q: np.abs(finite_array(f"{name}[{q!r}]", src[q])).ravel() for q in QUANTITIES}


@dataclass(frozen=True)
class Reductions:
    """Per-floor peaks and reductions of a controlled run.

    Attributes
    ----------
    peaks : dict
        ``peaks[case][quantity]``: per-floor peak (SI) for the cases
        ``"controlled"``, ``"uncontrolled"`` and, if given, ``"passive"``.
    vs_uncontrolled : dict
        ``vs_uncontrolled[quantity]``: per-floor reduction (%) against uncontrolled.
    vs_passive : dict or None
        The same against the passive run.
    """

    peaks: dict[str, dict[str, NDArray[np.float64]]]
    vs_uncontrolled: dict[str, NDArray[np.float64]]
    vs_passive: dict[str, NDArray[np.float64]] | None

    def rows(self) -> list[dict[str, float | int | str]]:
        """One row per quantity and floor (floor 1-based), plain Python values."""
        out = []
        for q, unit in QUANTITIES.items():
            for i, p in enumerate(self.peaks["controlled"][q]):
                row: dict[str, float | int | str] = {
                    "quantity": q, "unit": unit, "floor": i + 1, "peak": float(p),
                    "peak_uncontrolled": float(self.peaks["uncontrolled"][q][i]),
                    "reduction_vs_uncontrolled_pct": float(self.vs_uncontrolled[q][i])}
                if self.vs_passive is not None:
                    row["peak_passive"] = float(self.peaks["passive"][q][i])
                    row["reduction_vs_passive_pct"] = float(self.vs_passive[q][i])
                out.append(row)
        return out

    def markdown(self) -> str:
        """The rows as a markdown table (peaks in SI, reductions in %)."""
        passive = self.vs_passive is not None
        head = ["quantity", "floor", "uncontrolled"] + (["passive"] if passive else []) + \
            ["controlled", "red. vs unc. (%)"] + (["red. vs pas. (%)"] if passive else [])
        lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for r in self.rows():
            cells = [f"{r['quantity']} ({r['unit']})", str(r["floor"]),
                     f"{r['peak_uncontrolled']:.4g}"]
            if passive:
                cells.append(f"{r['peak_passive']:.4g}")
            cells += [f"{r['peak']:.4g}", f"{r['reduction_vs_uncontrolled_pct']:.1f}"]
            if passive:
                cells.append(f"{r['reduction_vs_passive_pct']:.1f}")
            lines.append("| " + " | ".join(cells) + " |")
        return "\n".join(lines)


def reductions(result: Peaks, uncontrolled: Peaks, passive: Peaks | None = None) -> Reductions:
    """Per-floor peak reductions of ``result`` against ``uncontrolled`` (and ``passive``).

    Parameters
    ----------
    result, uncontrolled, passive : SimulationResult or mapping
        Runs, or mappings with per-floor peaks ``"drift"``, ``"q"``, ``"qd"``,
        ``"acc"`` (as `SimulationResult.peaks`), all for the same floors.

    Returns
    -------
    Reductions
        Reductions ``100 (1 - peak / peak_reference)`` (%), positive when the
        controlled peak is smaller.

    Examples
    --------
    >>> import numpy as np
    >>> unc = {"drift": [2.0, 1.0], "q": [2.0, 3.0], "qd": [1.0, 1.0], "acc": [4.0, 5.0]}
    >>> half = {k: np.asarray(v) / 2 for k, v in unc.items()}
    >>> reductions(half, unc).vs_uncontrolled["acc"].tolist()
    [50.0, 50.0]
    """
    cases = {"controlled": _peaks("result", result), "uncontrolled": _peaks("uncontrolled",
                                                                           uncontrolled)}
    if passive is not None:
        cases["passive"] = _peaks("passive", passive)
    for case, p in cases.items():
        for q in QUANTITIES:
            if p[q].shape != cases["controlled"][q].shape:
                raise ShapeError(f"the {case} run has {p[q].size} `{q}` peaks, the controlled "
                                 f"run {cases['controlled'][q].size}",
                                 argument="passive" if case == "passive" else "uncontrolled")
    vs_u = {q: reduction_percent(cases["controlled"][q], cases["uncontrolled"][q])
            for q in QUANTITIES}
    vs_p = None if passive is None else {
        q: reduction_percent(cases["controlled"][q], cases["passive"][q]) for q in QUANTITIES}
    return Reductions(peaks=cases, vs_uncontrolled=vs_u, vs_passive=vs_p)
