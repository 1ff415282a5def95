"""Shared cells of the report's tables: record names with their component, the seed's
and mrctl's index cells, and what a run's command did (inactive, equal to passive-off).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import seed_values as seed
from .readings import Reading

__all__ = ["record_cell", "record_caption", "seed_indices", "our_indices", "activity",
           "command_cells", "reading_cell", "J"]

J = ("J1", "J2", "J3", "J4", "J5", "J6")


def _component(meta: dict) -> str:
    return meta["component"].split(" (PEER")[0]


def record_cell(rec: str, scale: float = 0.4) -> str:
    """``"El Centro `el-centro-ns-nga` 180 (NS) x 0.4"`` for a bundled record name."""
    from ..records import bundle

    key = bundle.ALIASES.get(rec, rec)
    meta = bundle.BUNDLED[key]
    label = next((k for k, v in seed.RECORDS.items() if v == rec), rec)
    return f"{label} `{key}` {_component(meta)} x {scale:g}"


def record_caption(records: Any = None, scale: float = 0.4) -> str:
    """The records of a table with their event, station and component, as one sentence."""
    from ..records import bundle

    recs = list(seed.RECORDS.values()) if records is None else list(records)
    parts = []
    for r in recs:
        key = bundle.ALIASES.get(r, r)
        m = bundle.BUNDLED[key]
        parts.append(f"`{key}`: {m['event']}, {m['station']}, component {m['component']}, "
                     f"PGA {m['pga_g']:.3f} g, x {scale:g}")
    return "Records (bundled): " + "; ".join(parts) + "."


def seed_indices(j: dict) -> list[str]:
    """The seed's J1..J6 cells of Tables 5.2, 6.2, 7.3."""
    return [f"{j[k]:.2f}" for k in J]


def our_indices(r) -> list[str]:
    """mrctl's J1..J6 cells in the seed's units (J3 in cm)."""
    i = r.indices
    return [f"{i['J1']:.2f}", f"{i['J2']:.2f}", f"{100 * i['J3']:.2f}", f"{i['J4']:.2f}",
            f"{i['J5']:.3f}", f"{i['J6']:.2f}"]


def command_cells(r) -> list[str]:
    """Mean and peak command (V) of a run, over every damper."""
    v = np.asarray(r.v, dtype=float)
    if v.size == 0:
        return ["-", "-"]
    return [f"{float(np.mean(v)):.2f}", f"{float(np.max(v)):.2f}"]


def activity(r, passive_off, keys=J) -> str:
    """What the run's command did, when it says something the label must carry: the
    controller never acted (0 V throughout), or its indices equal passive-off's."""
    v = np.asarray(r.v, dtype=float)
    same = all(r.indices[k] == passive_off.indices[k] for k in keys if k in r.indices)
    if v.size and float(np.max(v)) == 0.0:
        return ("; **controller inactive: 0 V throughout**"
                + (" (= passive-off, bit for bit)" if same else ""))
    rel = max(abs(r.indices[k] - passive_off.indices[k])
              / max(abs(passive_off.indices[k]), 1e-300) for k in keys if k in r.indices)
    if rel < 2e-2:
        return (f"; mean command {float(np.mean(v)):.2g} V (peak {float(np.max(v)):.2g} V): "
                f"**equals passive-off** within {100 * rel:.2g} %")
    return ""


def reading_cell(reading: Reading, extra: str = "") -> str:
    """The row's reading, in one sentence."""
    return reading.note + extra
