"""The risk question answered per controller: at the design level, the median peak drift
and the probability of exceeding each drift limit, with bootstrap bands; the median
collapse intensity and the collapse margin ratio (`design_level_summary`, `risk_report`).
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..exceptions import ParameterError
from .fragility import Fragility, check_limit_states, fragility
from .ida import ida
from .result import IdaResult

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["design_level_summary", "risk_report", "RiskReport"]


def design_level_summary(result: IdaResult, frag: Fragility, design_level: float, *,
                         seed: int = 0) -> pd.DataFrame:
    """One row per controller at ``design_level`` (SI units of the IM).

    Columns: ``controller``, ``median_drift`` (ratio; records interpolated on their IDA
    curves, `IdaResult.drift_at`) with ``median_drift_lo``/``_hi`` (bootstrap over the
    records, the fragility's confidence and number of resamples), then per limit ``L``
    (in %) ``P>L%`` (the fitted fragility) with ``P>L%_lo``/``_hi`` (its band), and
    ``median_collapse`` (SI, `IdaResult.median_collapse`) and ``cmr``.
    """
    import pandas as pd

    if not (np.isfinite(design_level) and design_level > 0):
        raise ParameterError(f"argument `design_level` = {design_level!r}: must be > 0 (SI "
                             "units of the IM)", argument="design_level")
    rng = np.random.default_rng(seed)
    n_boot = max(len(v) for v in frag.boot.values()) if frag.boot else 0
    q = 50 * (1 - frag.confidence)
    rows = []
    for c in dict.fromkeys(frag.table["controller"]):
        d = result.drift_at(c, design_level)
        d = d[~np.isnan(d)]
        row: dict[str, Any] = {"controller": c, "median_drift": float(np.median(d))
                               if d.size else np.nan}
        if d.size and n_boot:
            meds = [np.median(d[rng.integers(0, d.size, d.size)]) for _ in range(n_boot)]
            row["median_drift_lo"], row["median_drift_hi"] = map(
                float, np.percentile(meds, [q, 100 - q]))
        for lim in frag.table[frag.table["controller"] == c]["limit"]:
            tag = f"P>{100 * lim:g}%"
            row[tag] = float(frag.probability(c, lim, [design_level])[0])
            lo, hi = frag.band(c, lim, [design_level])
            row[f"{tag}_lo"], row[f"{tag}_hi"] = float(lo[0]), float(hi[0])
        row["median_collapse"] = result.median_collapse(c)
        row["cmr"] = result.collapse_margin_ratio(c, design_level)
        rows.append(row)
    return pd.DataFrame(rows)


@dataclass
class RiskReport:
    """What `risk_report` computed, and `save` to write it as Markdown and figures.

    Attributes
    ----------
    result : IdaResult
    fragility : Fragility
    summary : pandas.DataFrame
        `design_level_summary`.
    design_level : float
        SI units of the IM.
    figures : dict
        Name -> matplotlib Figure (``ida``, ``fragility``, ``force``).
    """

    result: IdaResult
    fragility: Fragility
    summary: pd.DataFrame
    design_level: float
    figures: dict[str, Any] = field(default_factory=dict)

    def markdown(self) -> str:
        """The summary table as Markdown (drifts and probabilities in %)."""
        s = self.result.im.scale
        lines = [f"Design level: {self.result.im.label.rsplit(' (', 1)[0]} = "
                 f"{self.design_level / s:.4g} {self.result.im.unit}; "
                 f"{len(self.result.records)} records, {self.result.method} levels, "
                 f"collapse at {100 * self.result.collapse_drift:g} % drift or divergence; "
                 f"bands: {100 * self.fragility.confidence:g} % bootstrap intervals over the "
                 "records.", ""]
        probs = [c for c in self.summary.columns if c.startswith("P>") and
                 not c.endswith(("_lo", "_hi"))]
        head = ["controller", "median drift (%)", *probs,
                f"median collapse ({self.result.im.unit})", "CMR"]
        lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]

        def band(r: pd.Series, k: str, fmt: str) -> str:
            v, lo, hi = (100 * r.get(x, np.nan) for x in (k, f"{k}_lo", f"{k}_hi"))
            return f"{v:{fmt}} [{lo:{fmt}}, {hi:{fmt}}]"

        for _, r in self.summary.iterrows():
            cells = [r["controller"], band(r, "median_drift", ".3g"),
                     *[band(r, p, ".1f") for p in probs],
                     f"{r['median_collapse'] / s:.3g}", f"{r['cmr']:.3g}"]
            lines.append("| " + " | ".join(cells) + " |")
        return "\n".join(lines) + "\n"

    def save(self, folder: str | os.PathLike[str]) -> Path:
        """Write ``report.md``, ``summary.csv``, ``runs.parquet`` (if pyarrow) and the
        figures as PNG into ``folder``; returns the Markdown file's path."""
        out = Path(folder)
        out.mkdir(parents=True, exist_ok=True)
        for name, fig in self.figures.items():
            fig.savefig(out / f"{name}.png", dpi=120, bbox_inches="tight")
        self.summary.to_csv(out / "summary.csv", index=False)
        try:
            self.result.frame.to_parquet(out / "runs.parquet", index=False)
        except ImportError:  # pragma: no cover - pyarrow is a declared extra
            pass
        text = self.markdown() + "".join(f"\n![{n}]({n}.png)\n" for n in self.figures)
        (out / "report.md").write_text(text, encoding="utf-8")
        return out / "report.md"


def risk_report(structure: Any, dampers: Sequence[Any], controllers: Sequence[Any],
                records: Any, *, levels: Any, design_level: float,
                limit_states: Sequence[float] = (0.005, 0.015, 0.025, 0.05),
                bootstrap: int = 200, figures: bool = True, seed: int = 0,
                **ida_kwargs: Any) -> RiskReport:
    """Run the IDA and answer the risk question for ``structure`` (any structure: linear,
    or yielding when the engine has it), per controller.

    Parameters
    ----------
    structure, dampers, controllers, records
        As `mrctl.risk.ida`.
    levels : sequence of float
        IM levels (SI), increasing; include ``design_level`` to read it off exactly.
    design_level : float
        The design (or MCE) level (SI units of the IM).
    limit_states : sequence of float
        Drift ratios, increasing.
    bootstrap, seed
        Resamples of the records for the bands, and their seed.
    figures : bool
        Draw the IDA curves, fragility curves and median damper force.
    **ida_kwargs
        ``im``, ``story_heights``, ``collapse_drift``, ``settings``, ``store``,
        ``threads``, ``client``, ``chunk_size``, ``progress`` of `mrctl.risk.ida`.

    Returns
    -------
    RiskReport
    """
    limits = check_limit_states(limit_states)
    result = ida(structure, dampers, controllers, records, levels=levels, **ida_kwargs)
    frag = fragility(result, list(limits), bootstrap=bootstrap, seed=seed)
    summary = design_level_summary(result, frag, float(design_level), seed=seed)
    figs: dict[str, Any] = {}
    if figures:
        figs["ida"] = np.atleast_1d(result.plot_curves())[0].figure
        figs["fragility"] = np.atleast_1d(frag.plot(x_max=float(np.max(levels))))[0].figure
        figs["force"] = result.plot_force().figure
    return RiskReport(result, frag, summary, float(design_level), figs)
