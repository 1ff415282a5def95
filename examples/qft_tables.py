"""The seed's Tables 6.1 and 6.2 computed by mrctl beside the seed's values: the QFT
controllers of `mrctl.controllers.qft` in the closed loop.

    python examples/qft_tables.py [--scale 0.4] [--duration 0]

Table 6.1: the 6-story building (4.12-4.14) with two shear-mode dampers between the
ground and floors 1 and 2, G1 (6.20) on floor 1 and G2 (6.21) on floor 2, El Centro,
Loma Prieta and Northridge x 0.4 (the seed says "scaled versions"), Rosenbrock
(rtol 1e-6) with output every 2.5e-4 s: the dampers' Bouc-Wen z (phi = beta = 3e6
m^-2) makes RK4 at 2.5e-4 s diverge under the switching commands on Loma Prieta.
Both laws read U_d as a magnitude (docs/seed-readings.md #18): qft-model inverts
|U_d| = alpha_mra + alpha_mrb v (the seed's 6.9: "as the seed"), qft-clipped compares
|z_0 U_d| with |f| (the seed names no law for 6.2: a reconstruction).
Table 6.2: the 3-story RTHT building (RD-1005, S_L = 7.25, S_F = 60, ideal actuator, RK4
at 5e-4 s), qft-clipped (6.29) and qft-model (6.37) as printed (it commands 0 V: =
passive-off) and read in cm (the reconstruction of #19), each row labelled as the report
labels it (`mrctl.report.readings`).
"""

from __future__ import annotations

import argparse

import numpy as np

import mrctl
from mrctl import records, structures
from mrctl.controllers import make
from mrctl.dampers import presets
from mrctl.report import readings
from mrctl.report import seed_values as seed

SIX = dict(dt=2.5e-4, method="rosenbrock")
RTHT = dict(s_l=7.25, s_f=60.0)


def six_story_indices(res, weight: float) -> dict[str, float]:
    """Table 6.1's indices per damper floor (cm, cm/s^2, N)."""
    out = {"J1": res.indices["J1"], "J2": res.indices["J2"]}
    for i in range(2):
        out[f"J3,{i + 1}"] = 100 * float(res.peaks["q"][i])
        out[f"J4,{i + 1}"] = 100 * float(res.peaks["acc"][i])
        out[f"J5,{i + 1}"] = float(res.peaks["force"][i]) / weight
        out[f"J6,{i + 1}"] = float(np.sqrt(np.mean(res.force_physical[:, i] ** 2)))
    return out


def first(rec: records.Record, duration: float) -> records.Record:
    """The first ``duration`` seconds of ``rec`` (all of it for 0)."""
    if not duration:
        return rec
    n = min(rec.npts, int(round(duration / rec.dt)) + 1)
    return records.Record(rec.acc[:n], t=rec.t[:n], units="m/s2", name=rec.name,
                          provenance=f"{rec.provenance}\nfirst {duration:g} s")


def table_6_1(scale: float, duration: float = 0.0) -> None:
    s = structures.presets.six_story()
    d = [presets.six_story_damper(), presets.six_story_damper()]
    cols = ("qft-model", "qft-clipped", "passive-off", "passive-on")
    print(f"Table 6.1: 6-story building, QFT G1 (6.20) floor 1, G2 (6.21) floor 2, records "
          f"x {scale}, Rosenbrock, output at 2.5e-4 s")
    for rec_label, rec_name in seed.RECORDS.items():
        rec = first(records.bundled(rec_name).scaled(scale), duration)
        ours = {c: six_story_indices(mrctl.simulate(s, d, c, rec, **SIX), s.weight)
                for c in cols}
        print(f"\n{rec_label}")
        print(f"{'index':14s} {'seed':>10s} " + " ".join(f"{c:>12s}" for c in cols))
        for k, unit in seed.TABLE_6_1["units"].items():
            label = f"{k} ({unit})" if unit else k
            print(f"{label:14s} {seed.TABLE_6_1[rec_label][k]:10.4g} "
                  + " ".join(f"{ours[c][k]:12.4g}" for c in cols))


def table_6_2(scale: float, duration: float = 0.0) -> None:
    s, d = structures.presets.three_story(), [presets.rd1005()]
    print(f"\nTable 6.2: 3-story RTHT building, records x {scale}, RK4 at 5e-4 s; "
          "J3 cm, J4 m/s^2, J6 N (physical)")
    head = f"{'record':12s} {'controller':18s} {'row':36s} " + " ".join(
        f"{j:>7s}" for j in ("J1", "J2", "J3", "J4", "J5", "J6"))
    print(head)
    print("-" * len(head))
    for rec_label, rec_name in seed.RECORDS.items():
        rec = first(records.bundled(rec_name).scaled(scale), duration)
        for (r_label, label), entry in seed.TABLE_6_2.items():
            if r_label != rec_label:
                continue
            print(f"{rec_label:12s} {label:18s} {'seed (printed, RTHT)':36s} " + " ".join(
                f"{entry[j]:7.2f}" for j in ("J1", "J2", "J3", "J4", "J5", "J6")))
            for r in readings.TABLE_6_2[label]:
                ctl = make(r.controller, s, d, **r.options) if r.options else r.controller
                res = mrctl.simulate(s, d, ctl, rec, **RTHT)
                i = res.indices
                opts = " ".join(f"{k}={v}" for k, v in r.options.items())
                row = f"{r.label}: {r.controller} {opts}"
                idle = " (0 V throughout)" if np.max(res.v) == 0 else ""
                print(f"{'':12s} {'':18s} {row[:36]:36s} {i['J1']:7.2f} {i['J2']:7.2f} "
                      f"{100 * i['J3']:7.2f} {i['J4']:7.2f} {i['J5']:7.3f} {i['J6']:7.1f}"
                      + idle)
        for b in ("passive-off", "passive-on"):
            i = mrctl.simulate(s, d, b, rec, **RTHT).indices
            print(f"{'':12s} {'':18s} {'not in the seed: ' + b:36s} {i['J1']:7.2f} "
                  f"{i['J2']:7.2f} "
                  f"{100 * i['J3']:7.2f} {i['J4']:7.2f} {i['J5']:7.3f} {i['J6']:7.1f}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scale", type=float, default=0.4)
    ap.add_argument("--duration", type=float, default=0.0,
                    help="first seconds of each record (0: the whole record)")
    args = ap.parse_args()
    table_6_1(args.scale, args.duration)
    table_6_2(args.scale, args.duration)


if __name__ == "__main__":
    main()
