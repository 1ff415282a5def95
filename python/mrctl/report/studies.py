"""The report's sections of the 3-story building: Tables 5.2, 6.2 and 7.3 beside the
seed's values, the peak-response figure (5.3-5.4 style) and the response figures (time
histories, hysteresis loops, PSDs 7.5-7.6).

The runs are the shipped cases ``three-story-<controller>-<record>`` (RD-1005, S_L =
7.25, S_F = 60, ideal actuator, RK4 at 5e-4 s, records x 0.4). Every mrctl row is
labelled as `mrctl.report.readings` says (as the seed / reconstruction / not in the
seed), and the passive-off (0 V) and passive-on (5 V) baselines are computed beside
every table: the seed's experiments sit between them (docs/seed-readings.md).
"""

from __future__ import annotations

import numpy as np

from ..analysis import reductions
from ..exceptions import MrctlError
from . import figures, readings
from . import seed_values as seed
from .readings import BASELINES, SEED_PRINTED, Reading
from .registry import Block, Context, Image, Missing, Table, Text, register
from .rows import activity, command_cells, our_indices, record_caption, record_cell, seed_indices

__all__ = ["THREE_STORY_CASE", "three_story_runs"]

#: The shipped case each 3-story run takes its settings from.
THREE_STORY_CASE = "three-story-passive-on-{rec}"

_HEADER = ["record", "seed's controller", "row", "what runs", "J1", "J2", "J3 (cm)",
           "J4 (m/s2)", "J5", "J6 (N)", "v mean (V)", "v peak (V)"]


def three_story_runs(table: dict[str, list[Reading]]) -> list[tuple]:
    """The ``(case, controller, record, options)`` runs of a 3-story table."""
    out = []
    for rec in seed.RECORDS.values():
        case = THREE_STORY_CASE.format(rec=rec)
        for reads in [*table.values(), BASELINES]:
            out += [(case, r.controller, rec, r.options) for r in reads]
    return out


def _indices_section(ctx: Context, printed: dict, table: dict[str, list[Reading]],
                     chapter: str) -> list[Block]:
    rows: list[list[str]] = []
    notes: list[Block] = []
    for rec_label, rec in seed.RECORDS.items():
        case = THREE_STORY_CASE.format(rec=rec)
        cell = record_cell(rec)
        off, _ = ctx.run(case, "passive-off", rec)
        for ctl_label, reads in table.items():
            rows.append([cell, ctl_label, SEED_PRINTED, "RTHT experiment with the real damper",
                         *seed_indices(printed[rec_label, ctl_label]), "-", "-"])
            for r in reads:
                if ctx.registered((r.controller,)) is None:
                    rows.append([cell, ctl_label, r.label, r.note, *(["-"] * 8)])
                    notes.append(Missing(f"the row {ctl_label!r} ({r.label})",
                                         f"needs controller `{r.controller}` (not "
                                         "registered in mrctl.controllers)"))
                    continue
                try:
                    res, _ = ctx.run(case, r.controller, rec, r.options)
                except MrctlError as e:  # one failing controller does not blank the table
                    rows.append([cell, ctl_label, r.label, r.note, *(["failed"] * 8)])
                    notes.append(Missing(f"{ctl_label!r} ({r.label}) under {rec_label}",
                                         f"the run failed: {type(e).__name__}: {e}"))
                    continue
                rows.append([cell, ctl_label, r.label, r.note + activity(res, off),
                             *our_indices(res), *command_cells(res)])
        for b in BASELINES:
            res, _ = ctx.run(case, b.controller, rec)
            rows.append([cell, b.controller, b.label, b.note, *our_indices(res),
                         *command_cells(res)])
    return [
        Text(f"The seed's {chapter} controllers on the 3-story RTHT building. J1, J2 "
             "against the uncontrolled building under the same record; J3 peak 1st-floor "
             "drift; J4 peak 1st-floor absolute acceleration; J5 peak applied damper force "
             "over the weight; J6 RMS physical damper force (docs/seed-readings.md #13). "
             "The seed's values come from a hybrid test with the real damper: the same "
             "order, not the same digits, is expected. Rows: *seed (printed)* the seed's "
             "table; *as the seed* its controller and data in our simulation; "
             "*reconstruction* a stated alternative reading; *not in the seed* baselines "
             "and mrctl's own designs. " + record_caption()),
        Table(_HEADER, rows), *_unique(notes)]


def _unique(notes: list[Block]) -> list[Block]:
    """Each note once (an unregistered controller is named once, not per record)."""
    out: list[Block] = []
    for n in notes:
        if n not in out:
            out.append(n)
    return out


def _passive_on_note(ctx: Context) -> Text | None:
    """Passive-on's J2 > 1 (RMS acceleration above the uncontrolled), where it happens."""
    over = []
    for rec_label, rec in seed.RECORDS.items():
        res, _ = ctx.run(THREE_STORY_CASE.format(rec=rec), "passive-on", rec)
        if res.indices["J2"] > 1.0:
            over.append(f"{rec_label} (J2 = {res.indices['J2']:.2f})")
    if not over:
        return None
    return Text("Passive-on has J2 > 1 under " + ", ".join(over) + ": its RMS first-floor "
                "acceleration is above the uncontrolled building's. At 5 V the RD-1005 "
                "(scaled by S_F = 60) nearly locks the first story: a near-locking damper "
                "stiffens the first story, the response moves to higher frequencies, and "
                "the acceleration grows while the drift falls (J1 < 1).")


@register("5.2", "Table 5.2: backstepping controllers", order=52,
          runs=lambda ctx: three_story_runs(readings.TABLE_5_2))
def _table_5_2(ctx: Context) -> list[Block]:
    blocks = _indices_section(ctx, seed.TABLE_5_2, readings.TABLE_5_2, "backstepping (5.3)")
    note = _passive_on_note(ctx)
    return blocks + ([note] if note else [])


@register("6.2", "Table 6.2: QFT controllers of the 3-story building", order=62,
          runs=lambda ctx: three_story_runs(readings.TABLE_6_2))
def _table_6_2(ctx: Context) -> list[Block]:
    from ..dampers import presets as dampers

    l_kn, l_n = _g2_dc_loop_gains()
    alpha = dampers.rd1005().params["alpha_a"]
    blocks = _indices_section(ctx, seed.TABLE_6_2, readings.TABLE_6_2, "QFT (6.3)")
    if ctx.registered(("qft-model",)) is None:
        return blocks
    try:
        idle = all(float(np.max(ctx.run(THREE_STORY_CASE.format(rec=rec), "qft-model",
                                        rec)[0].v)) == 0.0 for rec in seed.RECORDS.values())
    except MrctlError:  # reported in the table
        return blocks
    what = ("never lifts |U_d| above alpha_mra = "
            f"{alpha:g} N/m under any of the three records, so it commands 0 V throughout "
            "and equals passive-off" if idle else
            f"lifts |U_d| above alpha_mra = {alpha:g} N/m only briefly")
    return blocks + [Text(
        "The model-based row as the seed: 6.37 as printed (input in m) on the building with "
        f"K in kN/m (docs/seed-readings.md #1) {what}. Its DC loop "
        f"gain G2(0) P2(0) is {l_kn:.2g} on the plant 6.35 with K in kN/m and {l_n:.2g} with "
        "K read in N/m: the design behaves as if made on the latter. Reading 6.37's input "
        "in cm (x 100) makes it act: that row is a reconstruction (#19), not the seed's "
        "stated units.")]


def _g2_dc_loop_gains() -> tuple[float, float]:
    """``|G2(0) P2_0(0)|`` of 6.37 on the nominal 6.35 with K in kN/m and in N/m."""
    from ..qft import presets as qp

    d = qp.design("three-story-g2", z0_signs=(1,))
    g0 = abs(d.loop_controller.freqresp(np.array([1e-9]))[0])
    out = []
    for k_scale in (1.0, 1e-3):
        th = dict(d.plant.nominal)
        th["k11"] = th["k11"] * k_scale
        num, den = d.plant.model(**th)
        num, den = np.asarray(num, float), np.asarray(den, float)
        out.append(float(g0 * abs(np.polyval(num, 0.0) / np.polyval(den, 0.0))))
    return out[0], out[1]


def _lmi_design() -> tuple:
    from ..controllers import h2hinf

    return tuple(h2hinf.gain("mixed").ravel())


def _seed_demand(ctx: Context) -> tuple[float, float]:
    """Peak physical force the seed's 7.31 demands through 7.29 (K a_abs / S_F, N) on
    El Centro, and the passive-off damper's peak physical force (N)."""
    from ..lmi.presets import SEED_K

    case = THREE_STORY_CASE.format(rec="el-centro")
    res, _ = ctx.run(case, "h2hinf-model", "el-centro", {"design": "seed"})
    off, _ = ctx.run(case, "passive-off", "el-centro")
    demand = np.asarray(res.acc) @ SEED_K.ravel() / readings.S_F
    return float(np.max(np.abs(demand))), float(np.max(np.abs(off.force_physical[:, 0])))


@register("7.3", "Table 7.3: mixed H2/Hinf controllers", order=73,
          runs=lambda ctx: [(("lmi-design", "mixed"), _lmi_design),
                            *three_story_runs(readings.TABLE_7_3)])
def _table_7_3(ctx: Context) -> list[Block]:
    from ..controllers.capacity import bouc_wen_capacity
    from ..dampers import presets as dampers

    demand, off = _seed_demand(ctx)
    K = ctx.task(("lmi-design", "mixed"), _lmi_design)
    f_max = bouc_wen_capacity(dampers.rd1005(), 5.0, s_f=readings.S_F)
    return _indices_section(ctx, seed.TABLE_7_3, readings.TABLE_7_3,
                            "mixed H2/Hinf (7.3)") + [Text(
        "As the seed: the printed gain 7.31, K = [493.90, -4.20, -95.95], through 7.29 in SI "
        f"demands at most {demand:.0f} N of physical force under El Centro x 0.4, against "
        f"the 0-V damper's {off:.0f} N peak, so it commands about 0 V and equals "
        "passive-off (docs/seed-readings.md "
        "#21). The sensitivity row F = -S_F K y reproduces the seed's J4-J6 pattern; it "
        "is a reconstruction, not the seed's stated law. mrctl's own verified mixed "
        f"design (K = [{', '.join(f'{k:.0f}' for k in K)}]) is a different controller, "
        "labelled *not in the seed*. The modified clipped law commands V_max min(|F| / "
        f"f_max, 1) with the RD-1005's capacity f_max = {f_max / 1e3:.1f} kN (applied: at 5 V "
        "and 5 cm/s, times S_F): the v peak column shows how far below V_max that cap "
        "keeps it (#26).")]


@register("peaks", "Peak response per floor of the 3-story building (Figs. 5.3-5.4 style)",
          order=54, runs=lambda ctx: [(THREE_STORY_CASE.format(rec="el-centro"), c,
                                       "el-centro", {}) for c in
                                      ("uncontrolled", "passive-off", "passive-on")])
def _peaks(ctx: Context) -> list[Block]:
    case = THREE_STORY_CASE.format(rec="el-centro")
    runs = {c: ctx.run(case, c, "el-centro")[0]
            for c in ("uncontrolled", "passive-off", "passive-on")}
    red = reductions(runs["passive-on"], runs["uncontrolled"], runs["passive-off"])
    img = ctx.figure(figures.peak_per_floor(
        runs, "3-story, El Centro (el-centro-ns-nga) x 0.4: peak response per floor "
              "(reduction of passive-on vs uncontrolled)"), "peaks_three_story_el_centro")
    return [
        Text("The figure of 5.3-5.4 for the 3-story building under "
             f"{record_cell('el-centro')}, uncontrolled, passive-off and passive-on, per "
             "floor (peaks in SI; reductions 100 (1 - peak / reference) %)."),
        Image(img, "Peak response per floor, 3-story, El Centro x 0.4"),
        Table(*_reduction_table(red)),
    ]


def _reduction_table(red) -> tuple[list[str], list[list[str]]]:
    lines = red.markdown().splitlines()
    header = [c.strip() for c in lines[0].strip("|").split("|")]
    rows = [[c.strip() for c in ln.strip("|").split("|")] for ln in lines[2:]]
    return header, rows


def _figure_readings() -> list[Reading]:
    out: list[Reading] = []
    for table in (readings.TABLE_5_2, readings.TABLE_6_2, readings.TABLE_7_3):
        for reads in table.values():
            out += [r for r in reads if r.label == readings.AS_SEED]
    return out


def _figure_runs(ctx: Context) -> list[tuple]:
    case = THREE_STORY_CASE.format(rec="el-centro")
    base: list[tuple] = [(case, c, "el-centro", {})
                         for c in ("uncontrolled", "passive-off", "passive-on")]
    return base + [(case, r.controller, "el-centro", r.options) for r in _figure_readings()]


def _label(r: Reading) -> str:
    return r.controller + (" (7.31)" if r.options.get("design") == "seed" else "")


@register("fig", "Figures: time histories, hysteresis loops, PSDs (7.5, 7.6)", order=80,
          runs=_figure_runs)
def _figures(ctx: Context) -> list[Block]:
    case = THREE_STORY_CASE.format(rec="el-centro")
    runs = {c: ctx.run(case, c, "el-centro")[0]
            for c in ("uncontrolled", "passive-off", "passive-on")}
    for r in _figure_readings():
        if ctx.registered((r.controller,)) is not None:
            runs[_label(r)] = ctx.run(case, r.controller, "el-centro", r.options)[0]
    damped = {k: v for k, v in runs.items() if k != "uncontrolled"}
    th = ctx.figure(figures.time_history(runs, "3-story, El Centro x 0.4"),
                    "time_history_el_centro")
    hy = ctx.figure(figures.hysteresis(damped, s_l=7.25, title="RD-1005 (physical, "
                                       "elongation / S_L), El Centro x 0.4"),
                    "hysteresis_el_centro")
    pa = ctx.figure(figures.psd_figure(runs, "acc", "Absolute acceleration PSD per floor, "
                                       "El Centro x 0.4 (Fig. 7.5)"), "psd_acc_el_centro")
    pq = ctx.figure(figures.psd_figure(runs, "q", "Relative displacement PSD per floor, "
                                       "El Centro x 0.4 (Fig. 7.6)"), "psd_disp_el_centro")
    shown = ", ".join(runs)
    return [
        Text(f"The 3-story building under {record_cell('el-centro')}: {shown} (the seed's "
             "controllers of Tables 5.2, 6.2, 7.3 as the seed defines them, and the "
             "baselines). PSDs by Welch's method (Hann, 16384-sample segments, resolution "
             "0.12 Hz)."),
        Image(th, "Time histories (Figs. 5.8, 6.18, 7.1 style)"),
        Image(hy, "Damper hysteresis loops (Figs. 5.9, 6.19, 7.2 style)"),
        Image(pa, "Acceleration PSD (Fig. 7.5)"),
        Image(pq, "Displacement PSD (Fig. 7.6)"),
    ]
