"""The semiactive suspension rig of the seed's 4.4 under the tests of Figs. 5.12-5.14:
0.75-2 Hz chirp, 1.6 Hz resonance, frequency step 1.6 -> 0.1 Hz; upper-lever response
without control (0 A) and with the backstepping law 5.60 / current 5.62.

Run: ``python examples/suspension_figs512_514.py [--plot out.png]``.
"""

from __future__ import annotations

import argparse

import numpy as np

from mrctl.report.suspension import DT, DURATION, tests
from mrctl.suspension import SuspensionBackstepping, preset


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--plot", default=None, help="write the responses as PNG")
    args = ap.parse_args()
    rig = preset()
    a_eq = rig.equilibrium()[1]
    t = np.arange(0.0, DURATION + DT / 2, DT)
    print(f"{'test':<48} {'peak 0 A (deg)':>15} {'peak BS (deg)':>14} {'reduction':>10} "
          f"{'|f| max (N)':>12} {'i max (A)':>10}")
    curves = {}
    for name, w in tests(t).items():
        off = rig.simulate_wheel(t, w, 0.0)
        on = rig.simulate_wheel(t, w, controller=SuspensionBackstepping())
        p = [np.degrees(np.max(np.abs(r["alpha_2"] - a_eq))) for r in (off, on)]
        print(f"{name:<48} {p[0]:15.3f} {p[1]:14.3f} {100 * (1 - p[1] / p[0]):9.1f}% "
              f"{np.max(np.abs(on['f_mr'])):12.2f} {np.max(on['i']):10.3f}")
        curves[name] = (off, on)
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(len(curves), 1, figsize=(9, 8), sharex=True)
        for ax, (name, (off, on)) in zip(axes, curves.items()):
            ax.plot(t, np.degrees(off["alpha_2"] - a_eq), lw=0.8, label="0 A")
            ax.plot(t, np.degrees(on["alpha_2"] - a_eq), lw=0.8, label="backstepping")
            ax.set_title(name, fontsize=9)
            ax.set_ylabel("upper lever (deg)")
        axes[-1].set_xlabel("time (s)")
        axes[0].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=110)
        print(f"wrote {args.plot}")


if __name__ == "__main__":
    main()
