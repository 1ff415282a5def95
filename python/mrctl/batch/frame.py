"""Study results as a pandas DataFrame (one row per run) and Parquet files."""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import asdict
from typing import TYPE_CHECKING, Any

import numpy as np

from .sweep import RunSpec

if TYPE_CHECKING:
    import pandas as pd

__all__ = ["to_dataframe", "write_parquet", "COLUMN_UNITS"]

#: Units of the result columns (SI); per-floor / per-damper columns carry a 1-based suffix.
COLUMN_UNITS = {"stiffness_factor": "1", "damping_factor": "1", "J1": "1", "J2": "1",
                "J3": "m", "J4": "m/s2", "J5": "1", "J6": "N", "peak_drift": "m",
                "peak_q": "m", "peak_qd": "m/s", "peak_acc": "m/s2", "peak_force": "N",
                "peak_force_physical": "N", "steps": "1"}


def to_dataframe(specs: Sequence[RunSpec], results: Sequence[dict[str, Any]]) -> pd.DataFrame:
    """One row per run: the RunSpec fields, ``J1`` .. ``J6`` and per-floor peaks.

    Columns: ``run``, ``sample``, ``record``, ``controller``, ``stiffness_factor``,
    ``damping_factor``, the indices (J3 m, J4 m/s2, J6 N), ``peak_<q>_<i>`` for every
    per-floor (drift, q, qd, acc) and per-damper (force, force_physical) peak, 1-based,
    and ``steps``. Units in `COLUMN_UNITS` (also in ``df.attrs["units"]``).

    Examples
    --------
    >>> from mrctl.batch import RunSpec
    >>> spec = RunSpec(0, 0, "el-centro", "passive-on", 1.0, 1.0)
    >>> res = {"indices": {"J3": 0.01}, "peaks": {"drift": [0.01, 0.02]}, "steps": 10}
    >>> list(to_dataframe([spec], [res]).columns)[-4:]
    ['J3', 'peak_drift_1', 'peak_drift_2', 'steps']
    """
    import pandas as pd

    rows = []
    for s, r in zip(specs, results, strict=True):
        row: dict[str, Any] = asdict(s)
        row.update({k: float(v) for k, v in r["indices"].items()})
        for q, vals in r["peaks"].items():
            for i, v in enumerate(np.asarray(vals, dtype=float).ravel()):
                row[f"peak_{q}_{i + 1}"] = float(v)
        row["steps"] = int(r["steps"])
        rows.append(row)
    df = pd.DataFrame(rows)
    df.attrs["units"] = dict(COLUMN_UNITS)
    return df


def write_parquet(df: pd.DataFrame, path: str | os.PathLike[str]) -> None:
    """Write ``df`` to Parquet (pyarrow), the column units in the file's metadata."""
    import json

    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pa.Table.from_pandas(df, preserve_index=False)
    meta = dict(table.schema.metadata or {})
    meta[b"mrctl.units"] = json.dumps(df.attrs.get("units", COLUMN_UNITS)).encode()
    pq.write_table(table.replace_schema_metadata(meta), path)
