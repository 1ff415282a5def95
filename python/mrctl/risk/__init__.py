"""Seismic risk with semiactive control: incremental dynamic analysis and fragility.

* `ida`: IDA (Vamvatsikos & Cornell 2002) over a record set and intensity levels (a fixed
  grid, or `HuntFill`), for several controllers at once, through the batch layer (local
  Rust threads or a Dask client), resumable (``store``: finished runs in Parquet);
  `IdaResult` with IDA curves, collapse capacities, the median collapse intensity and the
  FEMA P695 collapse margin ratio.
* `fragility`: lognormal fragilities by maximum likelihood for drift limit states, from
  the records' interpolated capacities with censoring (`capacities`, `fit_capacities`,
  default) or the runs' binary outcomes (`fit_lognormal`, Baker 2015), with bootstrap
  bands over the records.
* `design_level_summary`: per controller, the median drift and the probability of
  exceeding each limit at a design level, with bands (the report table).
* Plots: `plot_ida`, `plot_fragility`, `plot_force`.
"""

from __future__ import annotations

from .fragility import (
    Fragility,
    capacities,
    check_limit_states,
    fit_capacities,
    fit_lognormal,
    fragility,
)
from .hunt_fill import HuntFill
from .ida import COLLAPSE_DRIFT, check_levels, ida
from .measures import IM_NAMES, IntensityMeasure, intensity_measure
from .plot import plot_force, plot_fragility, plot_ida
from .report import RiskReport, design_level_summary, risk_report
from .result import IdaResult
from .store import RunStore

__all__ = ["ida", "IdaResult", "HuntFill", "COLLAPSE_DRIFT", "check_levels", "fragility",
           "fit_lognormal", "fit_capacities", "capacities", "Fragility", "check_limit_states",
           "IntensityMeasure", "intensity_measure", "IM_NAMES", "plot_ida", "plot_fragility",
           "plot_force", "RunStore", "design_level_summary", "risk_report", "RiskReport"]
