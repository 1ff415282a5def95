"""The risk question for the 6-story building (issue 14): at the design level, the median
peak drift and the probability of exceeding each drift limit, per controller, with
bootstrap bands; the IDA curves, fragility curves and the median damper force.

The structure is the seed's 6-story WUSCEEL building (4.12-4.14) made yielding
(`structures.presets.six_story_yielding`: bilinear stories of the seed's stiffness yielding
at half the uncontrolled linear peak story shear under El Centro x 0.4, 5 % hardening, no
P-Delta; stated assumptions, not the seed's data) with its two MR dampers between the
ground and floors 1 and 2 (RK4 at 2.5e-4 s, 4 substeps, as the shipped 6-story cases);
`building()` is the one line to change (`structures.presets.six_story()` for the seed's
linear building). The
records are spread over the FEMA P695 far-field set; the IM is Sa(T1) (5 %). The seed
gives neither a story height nor a design level: the story height is assumed 0.3 m, and
the design level is the level the seed tests the building at, Sa(T1) of its El Centro
record x 0.4 (6.2.2; the bundled NGA El Centro 180: 0.175 g). Limit states 0.5 / 1.5 /
2.5 / 5 % drift; collapse at 10 % drift or divergence.

Run: ``python examples/ida_fragility.py`` (6 records x 7 levels (6 and the design level) x 4
controllers = 168 runs, about 6 minutes on 2 cores; ``--records 44 --levels 20`` for the
full study). Writes
``ida-fragility/report.md`` with the figures; the runs are kept in
``ida-fragility/runs/`` (Parquet), so a stopped run resumes.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse

import numpy as np

from mrctl import records, risk, structures
from mrctl.dampers import presets as damper_presets

CONTROLLERS = ["uncontrolled", "passive-off", "passive-on", "qft-clipped"]
SETTINGS = {"dt": 2.5e-4, "method": "rk4", "substeps": 4, "v_max": 5.0}
STORY_HEIGHT = 0.3          # m, assumed (not in the seed)
LIMITS = (0.005, 0.015, 0.025, 0.05)


def building() -> structures.Structure:
    """The structure of the study (the one line to change: `six_story()` for the linear one)."""
    return structures.presets.six_story_yielding()


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--records", type=int, default=6, help="records, spread over the set")
    p.add_argument("--levels", type=int, default=6,
                   help="Sa(T1) levels from 0.05 g to 0.8 g, log-spaced (the design level is "
                        "added)")
    p.add_argument("--bootstrap", type=int, default=200)
    p.add_argument("--out", default="ida-fragility")
    args = p.parse_args()

    s = building()
    dampers = [damper_presets.six_story_damper() for _ in range(s.n_dampers)]
    im = risk.intensity_measure("sa-t1", s)
    design = 0.4 * im.of(records.bundled("el-centro"))      # the seed's level (6.2.2)
    ff = records.record_set("far-field")
    pick = sorted({int(round(i)) for i in np.linspace(0, len(ff) - 1, args.records)})
    recs = ff.subset([ff.names[i] for i in pick])
    levels = np.unique(np.r_[np.geomspace(0.05, 0.8, args.levels) * records.G0, design])
    n = len(recs) * len(levels) * len(CONTROLLERS)
    done = [0]

    def progress(k: int) -> None:
        done[0] += k
        print(f"\r{done[0]}/{n} runs", end="", flush=True)

    report = risk.risk_report(s, dampers, CONTROLLERS, recs, levels=levels,
                              design_level=design,
                              limit_states=LIMITS, bootstrap=args.bootstrap,
                              im=im, story_heights=STORY_HEIGHT, settings=SETTINGS,
                              store=os.path.join(args.out, "runs"), progress=progress)
    print()
    path = report.save(args.out)
    print(f"{s.name}: {len(recs)} far-field records ({', '.join(recs.names)}) x "
          f"{len(levels)} levels x {len(CONTROLLERS)} controllers; T1 = "
          f"{report.result.im.period:.3f} s")
    print(report.markdown())
    print(f"written: {path}")


if __name__ == "__main__":
    main()
