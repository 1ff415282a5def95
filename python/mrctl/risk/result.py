"""`IdaResult`: the runs of an IDA, their curves, collapse capacities and plots."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..exceptions import ParameterError
from .measures import IntensityMeasure

if TYPE_CHECKING:
    import pandas as pd

    from .fragility import Fragility

__all__ = ["IdaResult"]


@dataclass
class IdaResult:
    """The runs of `mrctl.risk.ida`.

    Attributes
    ----------
    frame : pandas.DataFrame
        One row per run: ``controller``, ``record``, ``level`` (IM, SI), ``factor``,
        ``status``, ``collapsed``, ``max_drift_ratio``, ``drift_ratio_i``, ``peak_acc``,
        ``peak_force``, ``force_j`` (see `mrctl.risk.runner.run_chunk`).
    im : IntensityMeasure
    controllers, records : list of str
    collapse_drift : float
    heights : ndarray
        Story heights (m).
    method : str
        ``"grid"`` or ``"hunt-fill"``.
    executed : int
        Runs executed by this call (the others came from the store).
    """

    frame: pd.DataFrame
    im: IntensityMeasure
    controllers: list[str]
    records: list[str]
    collapse_drift: float
    heights: np.ndarray
    method: str
    executed: int = 0

    def _rows(self, controller: str) -> pd.DataFrame:
        if controller not in self.controllers:
            raise ParameterError(f"argument `controller` = {controller!r}: not in this IDA "
                                 f"({', '.join(self.controllers)})", argument="controller")
        return self.frame[self.frame["controller"] == controller]

    def curve(self, controller: str, record: str) -> tuple[np.ndarray, np.ndarray]:
        """``(levels, max drift ratio)`` of one IDA curve, by level (inf once collapsed by
        divergence)."""
        g = self._rows(controller)
        g = g[g["record"] == record].sort_values("level")
        return g["level"].to_numpy(float), g["max_drift_ratio"].to_numpy(float)

    def capacities(self, controller: str, limit: float | None = None) -> np.ndarray:
        """Per record (in order), the IM at which its IDA curve reaches ``limit`` (drift
        ratio; default the collapse drift), interpolated between the runs that bracket it
        (`mrctl.risk.fragility.capacities`); ``inf`` when it never does within the levels
        run."""
        from .fragility import capacities

        caps, cen = capacities(self, controller,
                               self.collapse_drift if limit is None else float(limit))
        return np.where(cen, np.inf, caps)

    def median_collapse(self, controller: str) -> float:
        """Median collapse intensity (SI): the median of the records' collapse capacities
        (`capacities`; FEMA P695 7.2.1, `S_CT`); ``inf`` when half or more never collapse
        within the levels run."""
        return float(np.median(self.capacities(controller)))

    def collapse_margin_ratio(self, controller: str, design_level: float) -> float:
        """P695's collapse margin ratio ``CMR = S_CT / S_MT`` (7.2.1) for the design (MCE)
        level ``S_MT`` (SI units of the IM)."""
        if not (np.isfinite(design_level) and design_level > 0):
            raise ParameterError(f"argument `design_level` = {design_level!r}: must be > 0",
                                 argument="design_level")
        return self.median_collapse(controller) / float(design_level)

    def drift_at(self, controller: str, level: float) -> np.ndarray:
        """Per record, the peak drift ratio at ``level``, interpolated linearly on its IDA
        curve (exact at a grid level); ``inf`` at or past the record's first collapse, NaN
        outside the levels run."""
        out = np.full(len(self.records), np.nan)
        for i, r in enumerate(self.records):
            x, d = self.curve(controller, r)
            g = self._rows(controller)
            coll = g[(g["record"] == r)].sort_values("level")["collapsed"].to_numpy(bool)
            if x.size == 0 or level > x[-1] * (1 + 1e-12) and not coll.any():
                continue
            first = x[coll].min() if coll.any() else np.inf
            if level >= first:
                out[i] = np.inf
            elif level >= x[0] * (1 - 1e-12):
                ok = ~coll
                out[i] = float(np.interp(level, x[ok], d[ok]))
            elif level > 0:
                out[i] = float(d[0] * level / x[0])  # below the first run: linear from 0
        return out

    def median_force(self, controller: str) -> tuple[np.ndarray, np.ndarray]:
        """``(levels, median peak damper force)`` (N) over the records that ran at each level
        without diverging (grid studies)."""
        g = self._rows(controller)
        g = g[g["status"] == "ok"]
        m = g.groupby("level")["peak_force"].median()
        return m.index.to_numpy(float), m.to_numpy(float)

    def fragility(self, limit_states: Sequence[float], **kwargs: Any) -> Fragility:
        """Lognormal fragility per controller and limit (`mrctl.risk.fragility`)."""
        from .fragility import fragility

        return fragility(self, limit_states, **kwargs)

    def plot_curves(self, axes: Any = None, **kwargs: Any) -> Any:
        """IDA curves per controller (`mrctl.risk.plot.plot_ida`)."""
        from .plot import plot_ida

        return plot_ida(self, axes=axes, **kwargs)

    def plot_force(self, ax: Any = None) -> Any:
        """Median peak damper force against intensity (`mrctl.risk.plot.plot_force`)."""
        from .plot import plot_force

        return plot_force(self, ax=ax)
