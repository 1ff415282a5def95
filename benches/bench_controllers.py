"""Time the closed loop with each registered controller against the passive case.

The 3-story RTHT building (``structures.presets.three_story``) with the RD-1005
Bouc-Wen damper (S_L = 7.25, S_F = 60), the classic El Centro NS x 0.4 (53.76 s) at
dt = 5e-4 s, through ``_core.simulate_closed_loop`` with ``decimate=0`` (peaks and
indices only, no Python wrapper); every controller designed by
``mrctl.controllers.make`` with its defaults. Prints ns per RK4 step (best of
``--repeat``) and the ratio to passive-on (5 V) timed in the same run: a passive run
before every controller run, the ratio over the best passive time of the whole run
(the machine is shared: the best of many runs is the least disturbed). Passive-off
runs the same code as passive-on, so its ratio shows the timing noise left. Controllers that
cannot run on this building are listed with the reason.

Run: ``python benches/bench_controllers.py [--repeat 5]``. Not a test: nothing here
asserts a time.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # idle BLAS threads spin on 2 cores

import argparse
import time
from pathlib import Path

import numpy as np

from mrctl import _core, controllers, structures
from mrctl.dampers import presets
from mrctl.exceptions import MrctlError

RECORD = (Path(__file__).resolve().parents[1] / ".." / "shared" / "data" / "ground_motions"
          / "reference" / "elcentro1940_NS_classic_dt0.02_mps2.txt")
DT_RECORD, SCALE, DT, V_MAX, S_L, S_F = 0.02, 0.4, 5e-4, 5.0, 7.25, 60.0
#: Options a factory needs to be designed for the RTHT scales.
OPTIONS = {"modified-clipped-optimal": {"s_f": S_F}}


def run(structure, damper, t, ag, spec, period=None):
    s = structure
    kw = {} if period is None else {"period": float(period)}
    return _core.simulate_closed_loop(s.M, s.C, s.K, s.G_s, s.L_s, s.D_s, [damper._model],
                                      t, ag, dt=DT, controller=spec, v_max=V_MAX, s_l=S_L,
                                      s_f=S_F, decimate=0, **kw)


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()

    b, damper = structures.presets.three_story(), presets.rd1005()
    ag = SCALE * np.loadtxt(RECORD)
    t = DT_RECORD * np.arange(ag.size)
    passive = ("passive", V_MAX)

    specs, skipped = {}, []
    for name in controllers.names():
        if name in ("passive-on",):
            continue
        try:
            c = controllers.make(name, b, [damper], v_max=V_MAX, **OPTIONS.get(name, {}))
            spec = c._spec(1, V_MAX)
            period = getattr(c, "period", None)
            run(b, damper, t[:50], ag[:50], spec, period)  # builds and runs: usable here
        except (MrctlError, NotImplementedError) as e:
            skipped.append((name, f"{type(e).__name__}: {e}"))
            continue
        specs[name] = (spec, period)

    best = {name: np.inf for name in specs}
    best_passive = {name: np.inf for name in specs}
    steps, j = {}, {}
    for _ in range(args.repeat):
        for name, (spec, period) in specs.items():
            tp, _ = timed(lambda: run(b, damper, t, ag, passive))
            tc, out = timed(lambda: run(b, damper, t, ag, spec, period))
            best_passive[name] = min(best_passive[name], tp)
            best[name] = min(best[name], tc)
            steps[name] = int(out["steps"])
            j[name] = (float(out["J3"]), float(out["J5"]))

    print(f"3-story RTHT building, RD-1005, classic El Centro NS x {SCALE} "
          f"({t[-1]:.2f} s) at dt = {DT:g} s; best of {args.repeat}; _core, indices only")
    head = (f"{'controller':26s} {'period':>8s} {'ns/step':>9s} {'passive ns/step':>16s} "
            f"{'ratio':>7s} {'J3 (cm)':>8s} {'J5':>7s}")
    print(head)
    print("-" * len(head))
    t_passive = min(best_passive.values())
    for name in specs:
        n = steps[name]
        ns, nsp = 1e9 * best[name] / n, 1e9 * t_passive / n
        per = specs[name][1]
        print(f"{name:26s} {('dt' if per is None else f'{per:g}'):>8s} {ns:9.0f} {nsp:16.0f} "
              f"{ns / nsp:7.3f} {100 * j[name][0]:8.3f} {j[name][1]:7.4f}")
    for name, why in skipped:
        print(f"skipped {name}: {why}")


if __name__ == "__main__":
    import sys as _sys
    from pathlib import Path as _Path

    _sys.path.insert(0, str(_Path(__file__).resolve().parent))
    from docs_fragment import documented  # --docs: the page of docs/benchmarks

    documented(main, "bench_controllers",
               "Time the closed loop with each registered controller against the passive case")
