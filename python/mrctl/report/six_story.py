"""Report section of Table 6.1: the QFT controllers 6.20-6.21 on the 6-story building.

The runs are the shipped cases ``six-story-<controller>-<record>`` (two shear-mode
dampers at floors 1 and 2, records x 0.4, 2.5e-4 s steps in 4 RK4 substeps, controllers
sampled at 5e-4 s). The seed's 6.2.1 defines the demand through 6.9 (``u_d =
alpha_mra + alpha_mrb v``) and names no voltage law for its simulations: the model-based
inversion on ``|U_d|`` (docs/seed-readings.md #18) is the seed's; the clipped law on
``z_0 |U_d|`` is a reconstruction.
"""

from __future__ import annotations

import numpy as np

from ..exceptions import MrctlError
from . import readings
from . import seed_values as seed
from .readings import BASELINES, SEED_PRINTED
from .registry import Block, Context, Missing, Table, Text, register
from .rows import activity, command_cells, record_caption, record_cell

__all__ = ["SIX_STORY_CASE", "six_story_indices"]

SIX_STORY_CASE = "six-story-passive-on-{rec}"

_KEYS = tuple(seed.TABLE_6_1["units"])


def _fmt(v: float, digits: int = 4) -> str:
    return f"{v:.{digits}g}" if abs(v) < 1e5 else f"{v:.3e}"


def six_story_indices(res, weight: float) -> dict[str, float]:
    """Table 6.1's indices of a 6-story run, in the seed's units (cm, cm/s^2, N)."""
    out = {"J1": res.indices["J1"], "J2": res.indices["J2"]}
    for i in range(2):
        out[f"J3,{i + 1}"] = 100 * float(res.peaks["q"][i])
        out[f"J4,{i + 1}"] = 100 * float(res.peaks["acc"][i])
        out[f"J5,{i + 1}"] = float(res.peaks["force"][i]) / weight
        out[f"J6,{i + 1}"] = float(np.sqrt(np.mean(res.force_physical[:, i] ** 2)))
    return out


def _runs(ctx: Context) -> list[tuple]:
    out = []
    for rec in seed.RECORDS.values():
        case = SIX_STORY_CASE.format(rec=rec)
        out += [(case, r.controller, rec, r.options) for r in
                [*readings.TABLE_6_1, *BASELINES]]
    return out


@register("6.1", "Table 6.1: QFT controllers of the 6-story building", order=61, runs=_runs)
def _table_6_1(ctx: Context) -> list[Block]:
    from ..structures import presets

    weight = presets.six_story().weight
    t = seed.TABLE_6_1
    header = ["record", "row", "what runs",
              *(f"{k} ({u})" if u else k for k, u in t["units"].items()),
              "v mean (V)", "v peak (V)"]
    rows: list[list[str]] = []
    notes: list[Block] = []
    j1: dict[str, tuple[float, float]] = {}
    for rec_label, rec in seed.RECORDS.items():
        case = SIX_STORY_CASE.format(rec=rec)
        cell = record_cell(rec)
        rows.append([cell, SEED_PRINTED, "the seed's simulation (6.2.2)",
                     *(_fmt(t[rec_label][k]) for k in _KEYS), "-", "-"])
        off, _ = ctx.run(case, "passive-off", rec)
        for r in [*readings.TABLE_6_1, *BASELINES]:
            try:
                res, _ = ctx.run(case, r.controller, rec, r.options)
            except MrctlError as e:
                rows.append([cell, r.label, r.note, *(["failed"] * (len(_KEYS) + 2))])
                notes.append(Missing(f"{r.controller} under {rec_label}",
                                     f"the run failed: {type(e).__name__}: {e}"))
                continue
            ind = six_story_indices(res, weight)
            extra = activity(res, off, ("J1", "J2")) if r in readings.TABLE_6_1 else ""
            rows.append([cell, r.label, r.note + extra, *(_fmt(ind[k]) for k in _KEYS),
                         *command_cells(res)])
            if r.label == readings.AS_SEED:
                j1[rec_label] = (ind["J1"], t[rec_label]["J1"])
    diff = ", ".join(f"{k} {a:.3f} (seed {b:.3f})" for k, (a, b) in j1.items())
    return [
        Text("6-story building (4.12-4.14) with two dampers between the ground and floors "
             "1 and 2, records x 0.4 (the seed says 'scaled versions' without the factor), "
             "loop step 2.5e-4 s in 4 RK4 substeps (6.25e-5 s: the damper's z is stiff), "
             "controllers sampled at 5e-4 s. G1 (6.20) on damper 1, G2 (6.21) on damper 2, "
             "input the floor's displacement in cm as printed. Per damper floor i: J3,i "
             "peak relative displacement (cm), J4,i peak absolute acceleration (cm/s2), "
             "J5,i peak damper force over the weight, J6,i RMS damper force (N). "
             + record_caption()),
        Table(header, rows),
        Text(f"J1 as the seed against the seed's: {diff}. The law reads U_d as a magnitude "
             "(docs/seed-readings.md #18): u_d = alpha_mra + alpha_mrb v is never below "
             "alpha_mra, and the force's sign is z_0's; the signed reading commands 0 V on "
             "half of every cycle."),
        *notes]
