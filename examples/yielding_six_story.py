"""The seed's 6-story building made yielding (issue 14): uncontrolled, passive and a
semiactive controller designed on the linear model, with the peak ductility and the
dissipated hysteretic energy of each story.

The structure is `structures.presets.six_story_yielding`: the seed's linear 6-story
WUSCEEL model (4.12-4.14) whose stories become bilinear springs (kinematic hardening,
OpenSees Steel01) or Bouc-Wen springs. **Assumptions** (not the seed's data; the seed's
building is linear): each spring has the story's stiffness 273 N/cm as its initial
stiffness, so before yielding the building is exactly the seed's model; story ``i``
yields at ``fraction`` (default 0.5) of the peak story shear of the uncontrolled linear
building under El Centro x 0.4 (the seed's scaling), so every story yields under that
record; 5 % post-yield stiffness; no P-Delta unless ``--story-height`` is given.

The controllers: ``uncontrolled``; ``passive-off`` and ``passive-on`` (0 V and 5 V held);
``qft-clipped``, the seed's clipped QFT controller (6.20, 6.21, 5.48), designed on the
linear model, run unchanged on the yielding one. The two shear-mode MR dampers (4.9-4.11)
sit between the ground and floors 1 and 2; RK4 at 2.5e-4 s with 4 substeps, as the
shipped 6-story cases.

Run: ``python examples/yielding_six_story.py`` (``--model bouc-wen``, ``--fraction``,
``--record``, ``--scale``, ``--duration``, ``--story-height``, ``--plot PATH``: the
hysteresis loops of story 1; about 10 s per controller on the whole record).
"""

from __future__ import annotations

import argparse

import numpy as np

from mrctl import records, simulate, structures
from mrctl.dampers import presets as damper_presets

CONTROLLERS = ["uncontrolled", "passive-off", "passive-on", "qft-clipped"]
SETTINGS = dict(dt=2.5e-4, method="rk4", substeps=4, v_max=5.0, with_uncontrolled=False)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--model", choices=("bilinear", "bouc-wen"), default="bilinear")
    p.add_argument("--fraction", type=float, default=0.5,
                   help="yield shear over the uncontrolled linear peak story shear")
    p.add_argument("--record", default="el-centro")
    p.add_argument("--scale", type=float, default=0.4)
    p.add_argument("--duration", type=float, default=None,
                   help="keep only the first part of the record (s)")
    p.add_argument("--story-height", type=float, default=None,
                   help="story height (m) for P-Delta; none by default")
    p.add_argument("--plot", default=None, metavar="PATH",
                   help="save the hysteresis loops of story 1 per controller (PNG)")
    args = p.parse_args()

    s = structures.presets.six_story_yielding(model=args.model, fraction=args.fraction,
                                              story_height=args.story_height)
    rec = records.bundled(args.record).scaled(args.scale)
    t, ag = np.asarray(rec.t), np.asarray(rec.acc)
    if args.duration is not None:
        keep = t <= t[0] + args.duration + 1e-9
        t, ag = t[keep], ag[keep]
    dampers = [damper_presets.six_story_damper() for _ in range(s.n_dampers)]
    print(f"{s.name}: yield drifts (mm) {np.round(1e3 * s.yield_drifts, 2).tolist()}, "
          f"yield shears (N) {[round(st.fy, 1) for st in s.stories]}"
          if args.model == "bilinear" else
          f"{s.name}: yield drifts (mm) {np.round(1e3 * s.yield_drifts, 2).tolist()}")
    print(f"record {args.record} x {args.scale}, {t[-1] - t[0]:.2f} s\n")
    runs = {c: simulate(s, dampers, c, (t, ag), **SETTINGS, decimate=4 if args.plot else 0)
            for c in CONTROLLERS}

    def table(title: str, key: str, fmt: str) -> None:
        print(title)
        print(f"{'story':>6} " + " ".join(f"{c:>14}" for c in CONTROLLERS))
        for j in range(s.n_dof):
            print(f"{j + 1:>6} " + " ".join(
                f"{format(runs[c].peaks[key][j], fmt):>14}" for c in CONTROLLERS))
        print()

    table("peak ductility (peak drift / yield drift)", "ductility", ".2f")
    table("dissipated hysteretic energy (J)", "energy", ".3f")
    print(f"{'':>6} " + " ".join(f"{c:>14}" for c in CONTROLLERS))
    print(f"{'max mu':>6} " + " ".join(f"{np.max(runs[c].peaks['ductility']):>14.2f}"
                                       for c in CONTROLLERS))
    print(f"{'sum E':>6} " + " ".join(f"{np.sum(runs[c].peaks['energy']):>14.3f}"
                                      for c in CONTROLLERS))
    print(f"{'J3 cm':>6} " + " ".join(f"{100 * runs[c].indices['J3']:>14.3f}"
                                      for c in CONTROLLERS))
    print(f"{'J4':>6} " + " ".join(f"{runs[c].indices['J4']:>14.3f}" for c in CONTROLLERS))
    if args.plot:
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6, 4))
        for c in CONTROLLERS:
            r = runs[c]
            ax.plot(100 * r.drift[:, 0], r.extra["shear"][:, 0], lw=0.8, label=c)
        ax.set_xlabel("story 1 drift (cm)")
        ax.set_ylabel("story 1 spring shear (N)")
        ax.legend()
        ax.grid(True, alpha=0.3)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)
        print(f"\nwrote {args.plot}")


if __name__ == "__main__":
    main()
