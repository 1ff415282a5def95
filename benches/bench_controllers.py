"""Time the closed loop with each registered controller against the passive case, and
a user's Python controller (`mrctl.controllers.Callback`) per call.

The 3-story RTHT building (``structures.presets.three_story``) with the RD-1005
Bouc-Wen damper (S_L = 7.25, S_F = 60), the classic El Centro NS x 0.4 (53.76 s) at
dt = 5e-4 s, through ``_core.simulate`` with ``decimate=0`` (peaks and indices only,
no uncontrolled reference, the run's dict built once); every controller designed by
``mrctl.controllers.make`` with its defaults. Prints ns per RK4 step (best of
``--repeat``) and the ratio to passive-on (5 V) timed in the same run: a passive run
before every controller run, the ratio over the best passive time of the whole run
(the machine is shared: the best of many runs is the least disturbed). Passive-off
runs the same code as passive-on, so its ratio shows the timing noise left. Controllers
that cannot run on this building are listed with the reason.

Then the Callback: a Python function restating bang-bang (``v = 5 H(q'_1 f)``),
called every step (5e-4 s) and every 1 ms, and a no-op returning a constant; its cost
per call is ``(t_callback - t_rust) / calls`` against the Rust bang-bang at the same
period (the same trajectory, so the difference is the calls).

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
from mrctl.closed_loop import Settings
from mrctl.closed_loop.simulate import run_args
from mrctl.controllers import BangBang, Callback, Passive
from mrctl.dampers import presets
from mrctl.exceptions import MrctlError

RECORD = (Path(os.environ.get("MRCTL_DATA", Path(__file__).resolve().parents[2] / "shared"
                             / "data")) / "ground_motions"
          / "reference" / "elcentro1940_NS_classic_dt0.02_mps2.txt")
DT_RECORD, SCALE, DT, V_MAX, S_L, S_F = 0.02, 0.4, 5e-4, 5.0, 7.25, 60.0
#: Options a factory needs to be designed for the RTHT scales.
OPTIONS = {"modified-clipped-optimal": {"s_f": S_F}}
SETTINGS = Settings(dt=DT, v_max=V_MAX, s_l=S_L, s_f=S_F, decimate=0, with_uncontrolled=False)


def prepared(structure, damper, t, ag, controller):
    """The run's dict, built once: the timed part is the core call alone."""
    return run_args(structure, [damper], controller, (t, ag), SETTINGS)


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
    passive = prepared(b, damper, t, ag, Passive(V_MAX))

    runs, skipped = {}, []
    for name in controllers.names():
        if name in ("passive-on",):
            continue
        try:
            c = controllers.make(name, b, [damper], v_max=V_MAX, **OPTIONS.get(name, {}))
            _core.simulate(prepared(b, damper, t[:50], ag[:50], c))  # usable here
        except MrctlError as e:
            skipped.append((name, f"{type(e).__name__}: {e}"))
            continue
        runs[name] = (prepared(b, damper, t, ag, c), getattr(c, "period", None))

    best = {name: np.inf for name in runs}
    best_passive = {name: np.inf for name in runs}
    steps, j = {}, {}
    for _ in range(args.repeat):
        for name, (run, _) in runs.items():
            tp, _ = timed(lambda: _core.simulate(passive))
            tc, out = timed(lambda: _core.simulate(run))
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
    for name in runs:
        n = steps[name]
        ns, nsp = 1e9 * best[name] / n, 1e9 * t_passive / n
        per = runs[name][1]
        print(f"{name:26s} {('dt' if per is None else f'{per:g}'):>8s} {ns:9.0f} {nsp:16.0f} "
              f"{ns / nsp:7.3f} {100 * j[name][0]:8.3f} {j[name][1]:7.4f}")
    for name, why in skipped:
        print(f"skipped {name}: {why}")
    callbacks(b, damper, t, ag, args.repeat)


def callbacks(b, damper, t, ag, repeat):
    """The Python controller's cost per call, against the Rust law it restates."""
    print(f"\nCallback (a Python function called from the Rust loop), best of {repeat}:")
    head = (f"{'controller':34s} {'period':>8s} {'calls':>8s} {'ns/step':>9s} "
            f"{'us/call':>8s} {'same bits':>10s}")
    print(head)
    print("-" * len(head))
    for period in (DT, 1e-3):
        rust = prepared(b, damper, t, ag, BangBang(b, period=period))
        py = prepared(b, damper, t, ag, Callback(
            lambda t_, y: V_MAX if y[0] * y[1] > 0.0 else 0.0, period=period,
            outputs=[("qd", 0), ("force", 0)]))
        noop = prepared(b, damper, t, ag, Callback(lambda t_, y: 0.0, period=period,
                                                   outputs=[("qd", 0)]))
        off = prepared(b, damper, t, ag, Passive(0.0, period=period))
        best = {"rust": np.inf, "py": np.inf, "noop": np.inf, "off": np.inf}
        outs = {}
        for _ in range(repeat):
            for key, run in (("rust", rust), ("py", py), ("noop", noop), ("off", off)):
                dt_, outs[key] = timed(lambda: _core.simulate(run))
                best[key] = min(best[key], dt_)
        n = int(outs["rust"]["steps"])
        calls = n // round(period / DT) + 1
        same = outs["py"]["J3"] == outs["rust"]["J3"] and outs["py"]["J6"] == outs["rust"]["J6"]
        for label, key, ref in (("bang-bang (Rust)", "rust", None),
                                ("bang-bang as a Python Callback", "py", "rust"),
                                ("no-op Python Callback", "noop", "off")):
            per_call = "" if ref is None else f"{1e6 * (best[key] - best[ref]) / calls:8.2f}"
            print(f"{label:34s} {period:8g} {calls:8d} {1e9 * best[key] / n:9.0f} "
                  f"{per_call:>8s} {('yes' if same else 'NO') if key == 'py' else '':>10s}")
    print("us/call: (callback run - Rust run on the same trajectory) / calls; the no-op "
          "against passive-off at the same period (a Passive samples once).")


if __name__ == "__main__":
    import sys as _sys
    from pathlib import Path as _Path

    _sys.path.insert(0, str(_Path(__file__).resolve().parent))
    from docs_fragment import documented  # --docs: the page of docs/benchmarks

    documented(main, "bench_controllers",
               "Time the closed loop with each registered controller against the passive case")
