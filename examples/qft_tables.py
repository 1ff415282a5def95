"""The seed's Tables 6.1 and 6.2 computed by mrctl beside the seed's values: the QFT
controllers of `mrctl.controllers.qft` in the closed loop.

    python examples/qft_tables.py [--scale 0.4] [--duration 0]

Table 6.1: the 6-story building (4.12-4.14) with two shear-mode dampers between the
ground and floors 1 and 2, G1 (6.20) on floor 1 and G2 (6.21) on floor 2, El Centro,
Loma Prieta and Northridge x 0.4 (the seed says "scaled versions"), Rosenbrock
(rtol 1e-6) with output every 2.5e-4 s: the dampers' Bouc-Wen z (phi = beta = 3e6
m^-2) makes RK4 at 2.5e-4 s diverge under the switching commands on Loma Prieta.
The seed does not say which voltage law it ran; both are shown.
Table 6.2: the 3-story RTHT building (RD-1005, S_L = 7.25, S_F = 60, ideal actuator, RK4
at 5e-4 s), qft-clipped (6.29) and qft-model (6.37).
"""

from __future__ import annotations

import argparse

import numpy as np

import mrctl
from mrctl import records, structures
from mrctl.dampers import presets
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
    head = f"{'record':12s} {'controller':18s} {'source':18s} " + " ".join(
        f"{j:>7s}" for j in ("J1", "J2", "J3", "J4", "J5", "J6"))
    print(head)
    print("-" * len(head))
    for rec_label, rec_name in seed.RECORDS.items():
        rec = first(records.bundled(rec_name).scaled(scale), duration)
        for (r_label, label), entry in seed.TABLE_6_2.items():
            if r_label != rec_label:
                continue
            print(f"{rec_label:12s} {label:18s} {'seed (RTHT)':18s} " + " ".join(
                f"{entry[j]:7.2f}" for j in ("J1", "J2", "J3", "J4", "J5", "J6")))
            name = entry["names"][0]
            i = mrctl.simulate(s, d, name, rec, **RTHT).indices
            print(f"{'':12s} {'':18s} {'mrctl ' + name:18s} {i['J1']:7.2f} {i['J2']:7.2f} "
                  f"{100 * i['J3']:7.2f} {i['J4']:7.2f} {i['J5']:7.3f} {i['J6']:7.1f}")
        for b in ("passive-off", "passive-on"):
            i = mrctl.simulate(s, d, b, rec, **RTHT).indices
            print(f"{'':12s} {'':18s} {'mrctl ' + b:18s} {i['J1']:7.2f} {i['J2']:7.2f} "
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
