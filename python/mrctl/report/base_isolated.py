"""Report section of Figs. 5.3-5.4: the base-isolated 10-story building (4.1-4.8)
uncontrolled, with the passive friction isolator (4.3) and hybrid (isolator + MR damper
under adaptive backstepping, 5.2, Theorem 2), peak displacement and velocity per floor
(relative, as the figures' captions say, and absolute, as the text says) with
reductions, under El Centro (bundled) and Taft (from the data folder), for both
readings of the isolator's normal force Q (docs/seed-readings.md #4, #28):
``g sum m_i`` (physical) and the printed ``sum m_i`` read as N
(`mrctl.analysis.base_isolation.base_isolated_cases`)."""

from __future__ import annotations

import time

import numpy as np

from ..analysis.base_isolation import CASES, QUANTITIES, BaseIsolationResult
from . import figures
from .readings import AS_SEED, NOT_IN_SEED
from .registry import Block, Context, Image, Missing, Table, Text, register

__all__ = ["TAFT", "READINGS"]

#: The Taft record (Kern County 1952, TAF111 S69E, one column in g, dt = 0.01 s), in
#: the data folder; not bundled (licence).
TAFT = ("ground_motions", "reference", "RSN15_KERN_TAF111_S69E_dt0.01_g.txt")

#: Q reading -> (label, one sentence).
READINGS = {
    "printed": (AS_SEED, "Q = sum m_i as printed (6e6), read as N: the seed's own runs "
                         "appear to use it (#4)"),
    "physical": (NOT_IN_SEED, "Q = g sum m_i = 5.88e7 N, the physical normal force (#4): "
                              "a correction of the printed value, which does not give the "
                              "seed's narrative"),
}

_LABELS = {"q": "peak relative displacement", "qd": "peak relative velocity",
           "abs_q": "peak absolute displacement", "abs_qd": "peak absolute velocity"}
_NAMES = {"uncontrolled": "Unc.", "passive": "Pas. (isolator)", "hybrid": "Ad. BS (hybrid)"}


def _table(res: BaseIsolationResult, q: str, reading: str) -> Table:
    unit = {"m": "cm", "m/s": "cm/s"}[QUANTITIES[q]]
    header = ["floor", *(f"{_NAMES[c]} ({unit})" for c in CASES), "Pas. vs Unc. (%)",
              "Ad. BS vs Unc. (%)", "Ad. BS vs Pas. (%)"]
    rows = []
    for i, floor in enumerate(res.floors):
        rows.append([floor, *(f"{100 * res.peaks[c][q][i]:.2f}" for c in CASES),
                     f"{res.reduction['passive'][q][i]:.1f}",
                     f"{res.reduction['hybrid'][q][i]:.1f}",
                     f"{res.hybrid_vs_passive[q][i]:.1f}"])
    label = READINGS[reading][0]
    return Table(header, rows, caption=f"{res.record}, Q {reading} ({label}): {_LABELS[q]} "
                                       "per floor; reduction 100 (1 - peak / reference) %, "
                                       "negative: it grows")


def _run(ctx: Context, rec, Q: str, uncontrolled=None) -> BaseIsolationResult:
    from ..analysis.base_isolation import base_isolated_cases

    t0 = time.perf_counter()
    res = base_isolated_cases(rec, Q=Q, uncontrolled=uncontrolled)
    # Three runs (uncontrolled, reused for the second Q; passive, hybrid), RK4 at 1e-4 s.
    steps = (3 if uncontrolled is None else 2) * int(round(rec.duration / 1e-4))
    ctx.record_run({"case": f"base-isolated (analysis.base_isolation), Q {Q}",
                    "controller": "uncontrolled, passive-off, adaptive-backstepping",
                    "options": f"Q={Q}", "record": rec.name, "scale": 1.0, "dt": 1e-4,
                    "steps": steps, "wall_s": time.perf_counter() - t0})
    return res


def _records(ctx: Context) -> list:
    """El Centro (bundled) and Taft (data folder, when given)."""
    from .. import records

    recs = [records.bundled("el-centro")]
    taft = ctx.data_file(*TAFT)
    if taft is not None:
        recs.append(records.load(taft, units="g", dt=0.01, name="taft-1952-s69e"))
    return recs


def _key(rec, reading: str) -> tuple:
    return ("base-isolated", rec.name, reading)


def _compute(ctx: Context, rec, reading: str):
    """The computation of one (record, Q reading) result; the second reading reuses the
    first's uncontrolled run (it depends on neither the isolator nor the controller)."""
    first = next(iter(READINGS))

    def compute() -> BaseIsolationResult:
        reuse = None if reading == first else \
            _result(ctx, rec, first).runs["uncontrolled"]
        return _run(ctx, rec, reading, reuse)

    return compute


def _result(ctx: Context, rec, reading: str) -> BaseIsolationResult:
    return ctx.task(_key(rec, reading), _compute(ctx, rec, reading))


def _tasks(ctx: Context) -> list[tuple]:
    return [(_key(rec, reading), _compute(ctx, rec, reading))
            for reading in READINGS for rec in _records(ctx)]


def _summary_rows(res: BaseIsolationResult, reading: str) -> list[list[str]]:
    label = READINGS[reading][0]
    rows = []
    for q in ("q", "abs_q"):
        hp = res.hybrid_vs_passive[q]
        rows.append([res.record, f"{reading} ({res.Q:.3g} N)", label, _LABELS[q],
                     f"{np.min(hp):.1f} to {np.max(hp):.1f}",
                     f"{np.mean(res.reduction['passive'][q]):.1f}",
                     f"{100 * res.stick_fraction:.0f}",
                     f"{res.peak_force['mr_hybrid'] / 1e3:.1f}",
                     f"{res.mean_command:.2f}"])
    return rows


@register("5.3", "Figures 5.3-5.4: base-isolated building, peak response per floor",
          order=53, runs=_tasks)
def _base_isolated(ctx: Context) -> list[Block]:
    recs = _records(ctx)
    taft = ctx.data_file(*TAFT)
    blocks: list[Block] = [Text(
        "The base-isolated 10-story building (4.1-4.8) in the seed's three configurations: "
        "uncontrolled (the base on its spring and dashpot k0, c0 alone, neither isolator "
        "nor MR damper), passive (the friction isolator 4.3 only) and hybrid (isolator + "
        "MR damper under adaptive backstepping, Theorem 2 5.29, gains h1 = 1.5, h2 = 86.3, "
        "lambda = 1, r = (10, 1, 10, 1), v_max = 5 V); records unscaled and "
        "baseline-corrected, RK4 at 1e-4 s. **The seed gives no numeric values for Figs. "
        "5.3-5.4, only bar plots**, so there is no seed column. The isolator's normal "
        "force Q is printed as sum m_i (a mass): both readings run side by side "
        "(docs/seed-readings.md #4). " + " ".join(
            f"*Q {k}* ({v[0]}): {v[1]}." for k, v in READINGS.items())
        + " The figures' captions speak of the relative response, the text of the "
        "absolute one: both are plotted (relative on top).")]
    summary: list[list[str]] = []
    results = {(r.name, q): _result(ctx, r, q) for q in READINGS for r in recs}
    for rec in recs:
        slug = "el_centro" if rec.name.startswith("el-centro") else "taft"
        for reading in READINGS:
            res = results[rec.name, reading]
            img = ctx.figure(figures.isolated_peaks(
                res, f"Base-isolated building, {rec.name}, Q {reading}: peak response per "
                     "floor"), f"base_isolated_peaks_{slug}_q_{reading}")
            f = res.peak_force
            blocks += [
                Image(img, f"Peak relative (top) and absolute (bottom) displacement and "
                           f"velocity per floor, {rec.name}, Q {reading} (Figs. 5.3-5.4)"),
                _table(res, "q", reading), _table(res, "abs_q", reading),
                Text(f"{rec.name}, Q {reading}: peak isolator force passive "
                     f"{f['isolator_passive'] / 1e6:.2f} MN, hybrid "
                     f"{f['isolator_hybrid'] / 1e6:.2f} MN; peak MR damper force "
                     f"{f['mr_hybrid'] / 1e3:.1f} kN; mean command {res.mean_command:.2f} V; "
                     f"the isolator sticks {100 * res.stick_fraction:.0f} % of the passive "
                     "run.")]
            summary += _summary_rows(res, reading)
    blocks.append(Table(
        ["record", "Q reading", "row", "quantity", "hybrid vs passive per floor (%)",
         "passive vs unc., mean over floors (%)", "isolator sticks (% of time)",
         "peak MR force (kN)", "mean command (V)"], summary,
        caption="The two readings of Q side by side: with the physical Q the isolator "
                "sticks most of the time and the hybrid stays close to passive; with the "
                "printed Q it slides more and the hybrid departs further from passive"))
    if taft is None:
        blocks.append(Missing(
            "the Taft rows (Fig. 5.4)",
            "the Taft record (Kern County 1952, TAF111 S69E) is not bundled (licence); it "
            f"is read from the data folder (`{'/'.join(TAFT)}`): run `mrctl reproduce --out "
            "DIR --data ../shared/data` (or set MRCTL_DATA), or `python "
            "examples/base_isolated_figs53_54.py --taft PATH`"))
    else:
        blocks.append(Text(f"Taft was read from the data folder: `{'/'.join(TAFT)}` (not "
                           "bundled: licence)."))
    return blocks
