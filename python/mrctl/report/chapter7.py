"""Report sections of Tables 7.1 (Hinf performance) and 7.2 (H2 cost) of the 3-story
building's mixed H2/Hinf controllers (7.3).

Table 7.1: ``sqrt(||y_c||_2) / sqrt(||w||_2)`` over the record (docs/seed-readings.md
#12), y_c of 7.30. The seed states neither its norm convention, nor the units of w, nor
which record files it used, so its absolute level cannot be pinned; the ratio
uncontrolled / controlled is free of those conventions and is printed beside it, with
the variant that takes the ground acceleration in g (#25). Table 7.2: J_H2 of 7.4; here
it is almost all the integral of u^2, so it measures the control effort (#21), and it
is not comparable with J0 (an initial-condition bound of 7.6).
"""

from __future__ import annotations

import numpy as np

from ..analysis import controlled_output, h2_cost, hinf_index
from ..exceptions import MrctlError
from . import readings
from . import seed_values as seed
from .readings import BASELINES, SEED_PRINTED, Reading
from .registry import Block, Context, Missing, Table, Text, register
from .rows import activity, record_caption, record_cell
from .studies import THREE_STORY_CASE

__all__ = ["G"]

G = 9.81  # m/s^2 per g


def _runs(ctx: Context) -> list[tuple]:
    out = []
    for rec in seed.RECORDS.values():
        case = THREE_STORY_CASE.format(rec=rec)
        for reads in [*readings.TABLE_7_1.values(), BASELINES]:
            out += [(case, r.controller, rec, r.options) for r in reads]
    return out


def _hinf(res, record, g_units: bool = False) -> float:
    w = np.interp(res.t, record.t, record.acc)
    return hinf_index(controlled_output(res), w / G if g_units else w, res.t)


class _Unregistered(Exception):
    """The reading's controller is not registered."""


def _each(ctx: Context, table: dict[str, list[Reading]], rec: str):
    """``(column label, reading, result, record, error)`` of every mrctl row, then the
    baselines; a failing run gives ``result = None`` and its error."""
    case = THREE_STORY_CASE.format(rec=rec)
    items = [(label, r) for label, reads in table.items() for r in reads]
    items += [(b.controller, b) for b in BASELINES]
    for label, r in items:
        if ctx.registered((r.controller,)) is None:
            yield label, r, None, None, _Unregistered(r.controller)
            continue
        try:
            res, record = ctx.run(case, r.controller, rec, r.options)
            yield label, r, res, record, None
        except MrctlError as e:
            yield label, r, None, None, e


def _note(label: str, r: Reading, rec_label: str, err: Exception) -> Missing:
    if isinstance(err, _Unregistered):
        return Missing(f"the row {label!r} ({r.label})", f"needs controller `{r.controller}` "
                       "(not registered in mrctl.controllers)")
    return Missing(f"{label!r} ({r.label}) under {rec_label}",
                   f"the run failed: {type(err).__name__}: {err}")


@register("7.1", "Table 7.1: Hinf performance", order=71, runs=_runs)
def _table_7_1(ctx: Context) -> list[Block]:
    t = seed.TABLE_7_1
    cols = list(t["columns"])
    header = ["record", "seed's column", "row", "what runs", "Hinf index (w in m/s2)",
              "w in g", "uncontrolled / this"]
    rows, notes = [], []
    factors = []
    for rec_label, rec in seed.RECORDS.items():
        cell = record_cell(rec)
        printed = dict(zip(cols, t[rec_label]))
        unc_seed = printed["Uncontrolled"]
        for label in cols:
            rows.append([cell, label, SEED_PRINTED, "convention not stated",
                         f"{printed[label]:.2f}", "-", f"{unc_seed / printed[label]:.2f}"])
        case = THREE_STORY_CASE.format(rec=rec)
        unc, urec = ctx.run(case, "uncontrolled", rec)
        unc_si = _hinf(unc, urec)
        off, _ = ctx.run(case, "passive-off", rec)
        for label, r, res, record, err in _each(ctx, readings.TABLE_7_1, rec):
            if res is None:
                mark = "-" if isinstance(err, _Unregistered) else "failed"
                rows.append([cell, label, r.label, r.note, mark, mark, mark])
                notes.append(_note(label, r, rec_label, err))
                continue
            si, gi = _hinf(res, record), _hinf(res, record, True)
            factors.append(gi / si)
            extra = "" if r.controller == "uncontrolled" or r in BASELINES else \
                activity(res, off)
            rows.append([cell, label, r.label, r.note + extra, f"{si:.2f}", f"{gi:.2f}",
                         f"{unc_si / si:.2f}"])
    f = float(np.mean(factors)) if factors else float("nan")
    return [
        Text("sqrt(||y_c||_2) / sqrt(||w||_2) over the record (docs/seed-readings.md #12): "
             "y_c of 7.30 (Lambda_1 = 500 I on the relative velocities in m/s, Lambda_2 = "
             "diag(500, 150, 1000) on the absolute accelerations in m/s2), w the ground "
             "acceleration. The seed does not state its norm convention, the units of w, "
             "nor its record files, so the absolute level is not reproducible as printed; "
             "the last column, uncontrolled / controlled, is free of those conventions "
             "(the seed's: 1.72 / 1.81 / 1.61 for the model-based column). The 'w in g' "
             f"column takes w in g: every index grows by {f:.3f} = sqrt(9.81) (#25). "
             "The LMI bound of 7.31 (gamma = 131) cannot hold for the plant of 7.30: every "
             "stabilizing static gain has ||T(0)|| = 1128 (#12). " + record_caption()),
        Table(header, rows), *_unique(notes)]


def _unique(notes: list[Missing]) -> list[Missing]:
    """Each note once (an unregistered controller is named once, not per record)."""
    seen, out = set(), []
    for n in notes:
        if (n.what, n.why) not in seen:
            seen.add((n.what, n.why))
            out.append(n)
    return out


def _state_share(res, total: float) -> float:
    """Share of the integral of x^T x in J_H2 (7.4, S_1 = S_2 = I); the rest is u^2."""
    x = np.hstack([res.q, res.qd])
    state = h2_cost(x, np.zeros(res.t.size), res.t)
    return state / total if total > 0 else float("nan")


@register("7.2", "Table 7.2: H2 performance", order=72, runs=_runs)
def _table_7_2(ctx: Context) -> list[Block]:
    t = seed.TABLE_7_2
    cols = list(t["columns"])
    header = ["record", "seed's column", "row", "what runs", "J_H2", "share of int x^T x (%)"]
    rows, notes = [], []
    shares = []
    for rec_label, rec in seed.RECORDS.items():
        cell = record_cell(rec)
        for label, s in zip(cols, t[rec_label]):
            rows.append([cell, label, SEED_PRINTED, "x, u units not stated", f"{s:.3g}", "-"])
        off, _ = ctx.run(THREE_STORY_CASE.format(rec=rec), "passive-off", rec)
        for label, r, res, _rec, err in _each(ctx, readings.TABLE_7_2, rec):
            if res is None:
                mark = "-" if isinstance(err, _Unregistered) else "failed"
                rows.append([cell, label, r.label, r.note, mark, mark])
                notes.append(_note(label, r, rec_label, err))
                continue
            total = h2_cost(res)
            share = _state_share(res, total)
            shares.append(share)
            extra = "" if r in BASELINES else activity(res, off)
            rows.append([cell, label, r.label, r.note + extra, f"{total:.3g}",
                         f"{100 * share:.2e}"])
    low = 100 * (1 - max(shares)) if shares else float("nan")
    return [
        Text("J_H2 of 7.4 over the record: x = [x_r, xdot_r] (m, m/s), u the applied damper "
             "force (N, after S_F), S_1 = S_2 = I. In every mrctl row the integral of u^2 "
             f"is more than {np.floor(100 * low) / 100:.2f} % of J_H2 (the state's share is "
             "the last column): the "
             "index measures the control effort, not "
             "the response, and it is not comparable with the seed's J_0 = 1.02e9 (the "
             "initial-condition bound x0^T X1^-1 x0 of 7.6, a different quantity; "
             "docs/seed-readings.md #21). " + record_caption()),
        Table(header, rows), *_unique(notes)]
