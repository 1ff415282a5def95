"""The seed's Tables 7.1, 7.2 and 7.3 computed by mrctl beside the seed's values: the
mixed H2/Hinf controllers of `mrctl.controllers.h2hinf` in the closed loop.

    python examples/lmi_tables.py [--scale 0.4] [--duration 0]

3-story RTHT building (RD-1005, S_L = 7.25, S_F = 60, ideal actuator, RK4 at 5e-4 s),
El Centro, Loma Prieta and Northridge x 0.4. Each row is labelled as the report labels
it (`mrctl.report.readings`): "as the seed" runs the seed's printed gain 7.31 (through
7.29 in SI it commands about 0 V: passive-off), "reconstruction" the sensitivity row
F = -S_F K y, "not in the seed" mrctl's verified mixed design of
`mrctl.lmi.three_story_design("mixed")` (cached; 5-12 s once) and the baselines
(docs/seed-readings.md #21). Table 7.1: sqrt(||y_c||_2) / sqrt(||w||_2) over the record
(#12; `mrctl.analysis.hinf_index`, y_c of 7.30, w the ground acceleration) and the
convention-free ratio uncontrolled / controlled; Table 7.2: the H2 cost 7.4 with S_1 =
S_2 = I (x in m, m/s; u the applied force in N; `mrctl.analysis.h2_cost`), almost all
the integral of u^2 (an effort measure); Table 7.3: J1..J6.
"""

from __future__ import annotations

import argparse

import numpy as np

import mrctl
from mrctl import lmi, records, structures
from mrctl.analysis import controlled_output, h2_cost, hinf_index
from mrctl.controllers import make
from mrctl.dampers import presets
from mrctl.report import readings
from mrctl.report import seed_values as seed

RTHT = dict(s_l=7.25, s_f=60.0)
_SHORT = {readings.AS_SEED: "seed 7.31", readings.RECONSTRUCTION: "-S_F K (recon.)",
          readings.NOT_IN_SEED: "mrctl design"}
RUNS = {"uncontrolled": ("uncontrolled", {})}
for _reads in readings.TABLE_7_3.values():
    for _r in _reads:
        RUNS[f"{_r.controller.removeprefix('h2hinf-')}, {_SHORT[_r.label]}"] = (
            _r.controller, dict(_r.options))
RUNS.update({"passive-off": ("passive-off", {}), "passive-on": ("passive-on", {})})


def first(rec: records.Record, duration: float) -> records.Record:
    """The first ``duration`` seconds of ``rec`` (all of it for 0)."""
    if not duration:
        return rec
    n = min(rec.npts, int(round(duration / rec.dt)) + 1)
    return records.Record(rec.acc[:n], t=rec.t[:n], units="m/s2", name=rec.name,
                          provenance=f"{rec.provenance}\nfirst {duration:g} s")


def runs(scale: float, duration: float = 0.0) -> dict:
    s, d = structures.presets.three_story(), [presets.rd1005()]
    out = {}
    for rec_label, rec_name in seed.RECORDS.items():
        rec = first(records.bundled(rec_name).scaled(scale), duration)
        for label, (name, opts) in RUNS.items():
            ctl = make(name, s, d, **({"s_f": RTHT["s_f"]} if name == "h2hinf-clipped"
                                      else {}), **opts) if opts else name
            res = mrctl.simulate(s, d, ctl, rec, **RTHT)
            w = np.interp(res.t, rec.t, rec.acc)
            out[rec_label, label] = (res, hinf_index(controlled_output(res), w, res.t),
                                     h2_cost(res))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scale", type=float, default=0.4)
    ap.add_argument("--duration", type=float, default=0.0,
                    help="first seconds of each record (0: the whole record)")
    args = ap.parse_args()
    dsg = lmi.three_story_design("mixed")
    print(f"mixed design: K = {np.round(dsg.K.ravel(), 2).tolist()} N/(m/s^2), verified gamma "
          f"= {dsg.gamma:.4g}, closed-loop Hinf = {dsg.verification.hinf_norm:.4g}, J0 = "
          f"{dsg.J0:.3g} (seed 7.31: K = [493.90, -4.20, -95.95]; its printed gamma = 131 "
          "cannot hold: every stabilizing static gain has ||T(0)|| = 1128)")
    out = runs(args.scale, args.duration)
    cols = list(RUNS)
    print(f"\nTable 7.1: sqrt(||y_c||)/sqrt(||w||), records x {args.scale}")
    seed_cols = list(seed.TABLE_7_1["columns"])
    print(f"{'record':12s} " + " ".join(f"{'seed ' + c[:22]:>28s}" for c in seed_cols))
    for rec_label in seed.RECORDS:
        print(f"{rec_label:12s} " + " ".join(f"{v:28.2f}" for v in seed.TABLE_7_1[rec_label]))
    print(f"{'record':12s} " + " ".join(f"{c:>23s}" for c in cols))
    for rec_label in seed.RECORDS:
        print(f"{rec_label:12s} " + " ".join(f"{out[rec_label, c][1]:23.2f}" for c in cols))
    print("uncontrolled / controlled (convention-free; the seed's model-based column: "
          "1.72 / 1.81 / 1.61)")
    for rec_label in seed.RECORDS:
        unc = out[rec_label, "uncontrolled"][1]
        print(f"{rec_label:12s} " + " ".join(f"{unc / out[rec_label, c][1]:23.2f}"
                                              for c in cols))

    print(f"\nTable 7.2: H2 cost 7.4 (S_1 = S_2 = I), records x {args.scale}; seed bound J0 = "
          "1.02e9")
    seed_cols = list(seed.TABLE_7_2["columns"])
    print(f"{'record':12s} " + " ".join(f"{'seed ' + c[:22]:>28s}" for c in seed_cols))
    for rec_label in seed.RECORDS:
        print(f"{rec_label:12s} " + " ".join(f"{v:28.3g}" for v in seed.TABLE_7_2[rec_label]))
    print(f"{'record':12s} " + " ".join(f"{c:>23s}" for c in cols[1:]))
    for rec_label in seed.RECORDS:
        print(f"{rec_label:12s} " + " ".join(f"{out[rec_label, c][2]:23.3g}"
                                              for c in cols[1:]))

    print(f"\nTable 7.3: J1..J6, records x {args.scale}; J3 cm, J4 m/s^2, J6 N (physical)")
    head = f"{'record':12s} {'controller':34s} " + " ".join(
        f"{j:>7s}" for j in ("J1", "J2", "J3", "J4", "J5", "J6"))
    print(head)
    print("-" * len(head))
    for rec_label in seed.RECORDS:
        for (r_label, label), e in seed.TABLE_7_3.items():
            if r_label == rec_label:
                print(f"{rec_label:12s} {'seed ' + label:34s} " + " ".join(
                    f"{e[j]:7.2f}" for j in ("J1", "J2", "J3", "J4", "J5", "J6")))
        for c in cols[1:]:
            i = out[rec_label, c][0].indices
            print(f"{rec_label:12s} {'mrctl ' + c:34s} {i['J1']:7.2f} {i['J2']:7.2f} "
                  f"{100 * i['J3']:7.2f} {i['J4']:7.2f} {i['J5']:7.3f} {i['J6']:7.1f}")


if __name__ == "__main__":
    main()
