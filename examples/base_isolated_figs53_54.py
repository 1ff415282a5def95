"""Figs. 5.3-5.4 of the seed: the base-isolated 10-story building under El Centro and
Taft, uncontrolled (no isolator, no MR damper: the base on k0, c0 alone), passive
(friction isolator 4.3 only) and hybrid (isolator + MR damper under adaptive
backstepping, Theorem 2 by default, the seed's gains h1 = 1.5, h2 = 86.3, lambda = 1,
r = (10, 1, 10, 1)); peak absolute and relative displacement and velocity per floor
and the reduction percentages, for both readings of the isolator's normal force Q
(docs/seed-readings.md #4): the printed ``Q = sum m_i`` read as N, which gives the
seed's narrative, and the physical ``Q = g sum m_i``.

    python examples/base_isolated_figs53_54.py [--theorem 1|2] [--q printed|physical|both]
                                               [--taft PATH]

El Centro is the bundled record (`mrctl.records.bundled("el-centro")`, unscaled); Taft
(Kern County 1952, TAF111 S69E, one column in g, dt = 0.01 s) is read from ``--taft``
(default: ``$MRCTL_DATA/ground_motions/reference/``, else ../shared/data beside the
repository) and is skipped if absent. The seed states no numbers for Figs. 5.3-5.4 in
its text (the values are only drawn), so there is no seed column to print beside ours.
"""

import argparse
import os
import time
from pathlib import Path

import numpy as np

from mrctl import records
from mrctl.analysis.base_isolation import base_isolated_cases

DATA = Path(os.environ.get("MRCTL_DATA")
            or Path(__file__).resolve().parents[1] / ".." / "shared" / "data")
TAFT = DATA / "ground_motions" / "reference" / "RSN15_KERN_TAF111_S69E_dt0.01_g.txt"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--theorem", type=int, default=2, choices=(1, 2))
    ap.add_argument("--taft", type=Path, default=TAFT)
    ap.add_argument("--v-max", type=float, default=5.0)
    ap.add_argument("--q", choices=("printed", "physical", "both"), default="both",
                    help="the isolator's normal force: the seed's sum m_i read as N, "
                         "g sum m_i, or both (default)")
    args = ap.parse_args()
    readings = ("printed", "physical") if args.q == "both" else (args.q,)
    recs = [records.bundled("el-centro")]
    if args.taft.exists():
        recs.append(records.load(args.taft, units="g", dt=0.01, name="taft-1952-s69e"))
    else:
        print(f"(Taft record not found at {args.taft}: skipped)")
    for rec, q_reading in ((r, q) for r in recs for q in readings):
        t0 = time.perf_counter()
        res = base_isolated_cases(rec, theorem=args.theorem, v_max=args.v_max, Q=q_reading)
        print(f"\n## {rec.name} (PGA {rec.pga_g:.3f} g), Q {q_reading} ({res.Q:.3g} N), "
              f"adaptive backstepping Theorem {args.theorem}, v_max = {args.v_max} V "
              f"({time.perf_counter() - t0:.1f} s); the isolator sticks "
              f"{100 * res.stick_fraction:.0f} % of the passive run")
        for q, title in (("abs_q", "peak absolute displacement"),
                         ("abs_qd", "peak absolute velocity"),
                         ("q", "peak displacement relative to the ground"),
                         ("qd", "peak velocity relative to the ground")):
            print(f"\n### {title}\n")
            print(res.table(q))
        f = res.peak_force
        print(f"\npeak isolator force: passive {f['isolator_passive'] / 1e6:.2f} MN, hybrid "
              f"{f['isolator_hybrid'] / 1e6:.2f} MN; peak MR damper force "
              f"{f['mr_hybrid'] / 1e3:.1f} kN; mean command {res.mean_command:.2f} V")
        mean = {c: float(np.mean(res.reduction[c]["abs_q"])) for c in ("passive", "hybrid")}
        print(f"mean reduction of the absolute displacement vs uncontrolled: passive "
              f"{mean['passive']:.1f} %, hybrid {mean['hybrid']:.1f} %")


if __name__ == "__main__":
    main()
