"""Report section of the Nichols charts (seed Figs. 6.4-6.6, 6.15-6.17): the QFT bounds
(robust stability W_s1 and input disturbance W_s3, combined per design frequency) and
the nominal loop ``L0 = G P0`` of the seed's 3-story G1 (6.29) and 6-story G1 / G2
(6.20, 6.21), with what each meets or fails (`mrctl.qft`, Borghesani, Chait & Yaniv
1995; Chait & Yaniv 1993, Int. J. Robust Nonlinear Control).

The seed's plant sets hold both signs of z_0; with U_d a magnitude (docs/seed-readings.md
#18) the design set is ``|z_0|``, i.e. z_0 > 0, where the designs are checked (#23).
Robust stability is checked on the grid and certified over the parameter intervals by
the edge theorem (`mrctl.qft.robust_stability`)."""

from __future__ import annotations

import numpy as np

from . import figures
from .registry import Block, Context, Image, Table, Text, register

__all__ = ["DESIGNS"]

#: Preset -> (title, gain range of the chart in dB).
DESIGNS = {"three-story-g1": ("3-story G1 (6.29), plant 6.26, W_s1 = 2, W_s3 = 3e-2 m/N",
                              (-60.0, 80.0)),
           "six-story-g1": ("6-story G1 (6.20), plant 6.14, W_s1 = 1.2, W_s3 = 3.4e-4 "
                            "cm/(N/cm)", (-60.0, 80.0)),
           "six-story-g2": ("6-story G2 (6.21), plant 6.17, W_s1 = 1.2, W_s3 = 3.4e-4 "
                            "cm/(N/cm)", (-60.0, 80.0))}


def _summary(d) -> list[str]:
    """Spec results and linear closed-loop stability of a design, as table cells."""
    from .. import qft

    res = d.check()
    cells = []
    for r in res.values():
        worst = float(np.max(r.ratio))
        bad = [f"{w / (2 * np.pi):.2f}" for w, ok in zip(d.omegas, r.ratio <= 1.0) if not ok]
        cells.append(f"met (worst/W {worst:.2f})" if r.ok else
                     f"fails at {', '.join(bad)} Hz (worst/W {worst:.2f})")
    st = qft.closed_loop_stability(d.loop_controller, d.plant)
    n_bad = len(st.unstable)
    cells.append(f"{n_bad}/{len(d.plant)} unstable" if n_bad else f"stable ({len(d.plant)})")
    edge = qft.robust_stability(d.loop_controller, d.plant)
    cells.append(f"stable ({edge.edges} edges)" if edge.stable else
                 f"unstable ({len(edge.unstable)} of {edge.edges} edges)")
    return cells


def _misses(d, spec: str) -> list[float]:
    """Design frequencies (Hz) where ``spec`` fails."""
    r = d.check()[spec]
    return [float(w / (2 * np.pi)) for w, ok in zip(d.omegas, r.ratio <= 1.0) if not ok]


@register("qft", "Nichols charts with QFT bounds (Figs. 6.4-6.6, 6.15-6.17)", order=90)
def _nichols(ctx: Context) -> list[Block]:
    from .. import qft
    from ..qft import presets

    blocks: list[Block] = [Text(
        "For each of the seed's QFT designs: its templates over the seed's plant set at the "
        "design frequencies (the structure's natural frequencies), the bounds of robust "
        "stability |L/(1+L)| <= W_s1 and input disturbance |P/(1+L)| <= W_s3 (closed form, "
        "combined per frequency; `mrctl.qft.bounds`), and the nominal loop L0 = G P0 of the "
        "seed's controller, sampled densely near its resonances, phase unwrapped, dots at "
        "the design frequencies. Margin: signed distance of L0 from the forbidden set "
        "along the gain (dB, negative: inside it). The plant sets are the |z_0| sets "
        "(z_0 > 0): U_d is a magnitude (docs/seed-readings.md #18, #23).")]
    summary: list[list[str]] = []
    both: dict[str, tuple[int, int]] = {}
    for name, (title, lims) in DESIGNS.items():
        d = presets.design(name, z0_signs=(1,))
        tpl = qft.templates(d.plant, d.omegas)
        bl = [qft.combine([qft.bounds(t, spec=s) for s in d.specs]) for t in tpl]
        chk = qft.check_loop(d.loop_controller, bl)
        img = ctx.figure(figures.nichols(bl, d.loop_controller, d.plant,
                                         f"{title}: bounds and L0", gain_limits_db=lims),
                         f"nichols_{name.replace('-', '_')}")
        res = d.check()
        rows = []
        for k, w in enumerate(d.omegas):
            rows.append([f"{w / (2 * np.pi):.2f}", f"{w:.2f}", f"{chk.phase_deg[k]:.1f}",
                         f"{chk.gain_db[k]:.1f}", f"{chk.margin_db[k]:.2f}"
                         if np.isfinite(chk.margin_db[k]) else "free (no bound at L0's "
                         "phase)", *(f"{r.ratio[k]:.3f}" for r in res.values())])
        blocks += [Image(img, f"Nichols chart, {title}"),
                   Table(["f (Hz)", "omega (rad/s)", "L0 phase (deg)", "L0 gain (dB)",
                          "margin (dB)", *(f"{s} worst/W" for s in res)], rows,
                         caption=f"{title}: L0 against the bounds at the design "
                                 "frequencies (|z_0| plant set)")]
        summary.append([title.split(",")[0], "|z_0| (z_0 > 0)" if name != "three-story-g1"
                        else "(no z_0)", *_summary(d)])
        if name != "three-story-g1":
            full = presets.design(name)
            st = qft.closed_loop_stability(full.loop_controller, full.plant)
            both[title.split(",")[0]] = (len(st.unstable), len(full.plant))
    g1 = presets.design("six-story-g1", z0_signs=(1,))
    miss = _misses(g1, "robust stability")
    blocks += [
        Table(["design", "plant set", "W_s1 (robust stability)", "W_s3 (input disturbance)",
               "linear closed loop, grid", "linear closed loop, intervals (edge theorem)"],
              summary,
              caption="What each seed controller meets or fails (worst over the plant set)"),
        Text("Both signs of z_0, said once: a plant with z_0 < 0 flips the loop's sign, so "
             "wherever |L(0)| > 1 its closed loop has a right-half-plane pole and no LTI "
             "controller stabilizes both signs (the seed's full sets: "
             + ", ".join(f"{k} {a} of {b} plants unstable" for k, (a, b) in both.items())
             + "). The checks above use the |z_0| set (#23)."),
        Text("The 6-story G1 (6.20) misses W_s1 at "
             + " and ".join(f"{f:.2f}" for f in miss) + " Hz on the |z_0| set: the seed's "
             "own design's miss, on the seed's own plant set and specs (its Fig. 6.6 shows "
             "the same excess at the highest frequencies; docs/seed-readings.md #24), not "
             "an artefact of these bounds. The 3-story G1 (6.29) meets both bounds at the "
             "design frequencies (W_s3 is inactive: |P_1| <= 7.1e-7 m/N) but its linear "
             "loop is unstable for every plant of the set: L0 crosses -180 deg at about "
             "+46 dB near the resonance of P_1 (22.2 rad/s), between the design "
             "frequencies; it is a force reference for the clipped algorithm, not a "
             "stabilizing linear feedback (#19)."),
    ]
    return blocks
