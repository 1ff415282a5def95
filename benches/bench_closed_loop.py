"""Time mrctl's closed-loop engine against a plain Python RK4 loop and numba.

The 3-story RTHT building (``structures.presets.three_story``) with the RD-1005
Bouc-Wen damper (filter, S_L = 7.25, S_F = 60), passive-on (5 V), uncontrolled and
under the clipped backstepping controller (5.42, 5.48, sampled every step),
under the classic El Centro NS x 0.4 (53.76 s) at dt = 5e-4 s (107 520 RK4 steps),
through (a) ``mrctl.closed_loop.simulate`` (histories at every step) and
``_core.simulate`` with ``decimate=0`` (peaks and indices only), (b) the
plain-Python reference loop tests/reference/closed_loop.py, (c) the same equations
compiled by numba (benches/closed_loop_models.py). Checks first that the three agree
on the peak drifts, then prints ns per step and the ratios against the issue's goals.

Then where one run's time goes as seen from Python (wrapper, histories and their
page faults, damper evaluation); batch throughput: K independent passive-on runs
(record scales 0.2 ... 0.6, indices only) in one thread and split over two Python
threads (the core releases the GIL), next to the numba loop (``nogil``) in the same
threads as the machine's own scaling; and the peak memory (VmHWM) of K and 2K runs,
each in a fresh process, keeping indices only or whole histories.

Run: ``python benches/bench_closed_loop.py`` (``--quick``: the Python loop on 5 s of
the record only). Not a test: nothing here asserts a time.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # idle BLAS threads spin on 2 cores

import argparse
import resource
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "tests"))
sys.path.insert(0, str(HERE.parent / "docs" / "_ext"))

import mrctl  # noqa: E402
from mrctl import _core, structures  # noqa: E402
from mrctl.closed_loop import Settings, simulate  # noqa: E402
from mrctl.closed_loop.simulate import resolve, run_args  # noqa: E402
from mrctl.controllers import Passive  # noqa: E402
from mrctl.dampers import presets  # noqa: E402

# the project's data folder: $MRCTL_DATA, else ../shared/data beside the repository
DATA = Path(os.environ.get("MRCTL_DATA")
            or Path(__file__).resolve().parents[1] / ".." / "shared" / "data")
RECORD = DATA / "ground_motions" / "reference" / "elcentro1940_NS_classic_dt0.02_mps2.txt"
DT_RECORD, SCALE, DT, V_ON, S_L, S_F = 0.02, 0.4, 5e-4, 5.0, 7.25, 60.0
GOAL_X_NUMPY, GOAL_X_NUMBA, GOAL_NS, GOAL_SCALING = 100.0, 1.0, 1000.0, 1.8
# case: (controller for mrctl, for the core call, with the damper, numba peer)
CASES = {"passive-on": ("passive-on", Passive(V_ON), True, "passive"),
         "uncontrolled": ("uncontrolled", None, False, "passive"),
         "clipped-backstepping": ("clipped-backstepping", "clipped-backstepping", True,
                                  "backstepping")}
H1, H2 = 1e-3, 1e-6  # the seed's backstepping gains (5.3.2), mrctl's defaults


def record(scale=SCALE):
    ag = scale * np.loadtxt(RECORD)
    return DT_RECORD * np.arange(ag.size), ag


def best_of(fn, repeat):
    best, out = np.inf, None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def core_run(structure, damper, t, ag, spec, decimate=0):
    """One run of the engine without the Python wrapper (``decimate=0``: no histories):
    the run's dict built as `mrctl.simulate` builds it, then the one core call."""
    s = Settings(dt=DT, v_max=V_ON, s_l=S_L, s_f=S_F, decimate=decimate,
                 with_uncontrolled=False)
    if isinstance(spec, str):
        spec = resolve(spec, structure, [damper], s)
    return _core.simulate(run_args(structure, [damper], spec, (t, ag), s))


def ref_peak_drift(xs):
    return np.max(np.abs(np.diff(xs, axis=1, prepend=0.0)), axis=0)


def rel(a, b):
    return float(np.max(np.abs(np.asarray(a) - b)) / np.max(np.abs(b)))


def timings(args):
    import closed_loop_models as nbm  # numba and the reference: not in the memory child
    from reference import closed_loop as ref

    structure, damper = structures.presets.three_story(), presets.rd1005()
    t, ag = record()
    n_quick = int(round(5.0 / DT_RECORD)) + 1 if args.quick else t.size
    p = nbm.pack()
    nbm.simulate(ag[:3], DT_RECORD, DT, V_ON, True, p, True)  # compile
    nbm.simulate_backstepping(ag[:3], DT_RECORD, DT, V_ON, H1, H2, p, True)
    rows = []
    for case, (ctl, spec, with_damper, peer) in CASES.items():
        mr = lambda: simulate(structure, [damper], ctl, (t, ag), dt=DT, v_max=V_ON,  # noqa: E731
                              s_l=S_L, s_f=S_F, with_uncontrolled=False)
        r = mr()
        steps = r.steps
        v_ref = V_ON if with_damper else 0.0
        if peer == "passive":
            # (b) the plain-Python loop (about 1 s per 1e5 steps)
            t_np, out_np = best_of(lambda: ref.simulate(ag[:n_quick], DT_RECORD, DT, v_ref,
                                                        with_damper=with_damper),
                                   args.np_repeat)
            steps_np = out_np[0].size - 1
            nb = lambda keep: nbm.simulate(ag, DT_RECORD, DT, v_ref, with_damper, p,  # noqa
                                           keep)
            short = core_run(structure, damper, t[:n_quick], ag[:n_quick], spec)
            e_np = rel(short["peak_drift"], ref_peak_drift(out_np[1]))
        else:  # no plain-Python loop of the controller
            t_np, steps_np, e_np = np.nan, 1, 0.0
            nb = lambda keep: nbm.simulate_backstepping(ag, DT_RECORD, DT, V_ON, H1, H2,  # noqa
                                                        p, keep)
        out_nb = nb(True)
        # agreement first: peak drifts (the numpy loop on its span only)
        e_nb = rel(r.peaks["drift"], out_nb[0])
        e_core = rel(core_run(structure, damper, t, ag, spec)["peak_drift"], out_nb[0])
        worst = max(e_np, e_nb, e_core)
        if worst > 1e-8:
            raise SystemExit(f"{case}: implementations disagree on the peak drift: "
                             f"mrctl-numpy {e_np:.1e}, mrctl-numba {e_nb:.1e}")
        # interleaved, so that a busy machine penalizes all alike; best of the runs
        t_mr = t_core = t_nb = t_nb0 = t_hist = np.inf
        for _ in range(args.repeat):
            t_mr = min(t_mr, best_of(mr, 1)[0])
            t_core = min(t_core, best_of(lambda: core_run(structure, damper, t, ag, spec), 1)[0])
            t_hist = min(t_hist, best_of(lambda: core_run(structure, damper, t, ag, spec, 1),
                                         1)[0])
            t_nb = min(t_nb, best_of(lambda: nb(True), 1)[0])
            t_nb0 = min(t_nb0, best_of(lambda: nb(False), 1)[0])
        ns = lambda sec, n=steps: 1e9 * sec / n  # noqa: E731
        rows.append(dict(case=case, mr=ns(t_mr), core=ns(t_core), hist=ns(t_hist),
                         np=ns(t_np, steps_np), nb=ns(t_nb), nb0=ns(t_nb0), err=worst,
                         steps=steps, drift=r.peaks["drift"]))

    print(f"3-story + RD-1005 (S_L = {S_L:g}, S_F = {S_F:g}), El Centro NS x {SCALE:g}, "
          f"dt = {DT:g} s, {rows[0]['steps']} RK4 steps; ns per step, best of {args.repeat}"
          f" (numpy: {args.np_repeat}{', on 5 s of the record' if args.quick else ''})")
    hdr = (f"{'case':<21}{'mrctl':>7}{'core h':>8}{'core pk':>8}{'numpy':>8}{'nb h':>7}"
           f"{'nb pk':>7}{'x numpy':>8}{'x nb h':>8}{'core h':>8}{'core pk':>8}  {'agree':>6}")
    print(hdr)
    print("-" * len(hdr))
    for w in rows:
        print(f"{w['case']:<21}{w['mr']:7.0f}{w['hist']:8.0f}{w['core']:8.0f}{w['np']:8.0f}"
              f"{w['nb']:7.0f}{w['nb0']:7.0f}{w['np'] / w['mr']:8.1f}{w['nb'] / w['mr']:8.2f}"
              f"{w['nb'] / w['hist']:8.2f}{w['nb0'] / w['core']:8.2f}  {w['err']:6.0e}")
    print("mrctl: closed_loop.simulate (histories at every step, the Python wrapper); core h: "
          "_core.simulate with histories (decimate=1); core pk: _core.simulate, decimate=0 "
          "(peaks/indices only); numpy: the plain-Python reference loop (histories); nb h: "
          "the same equations @njit with histories, nb pk: peaks only. x numpy, x nb h: "
          "mrctl's speed-up (simulate vs the histories loops); core h, core pk: numba over "
          "the core call, histories and peaks only (> 1: mrctl faster); agree: worst "
          "relative peak-drift difference.")
    w = rows[0]
    print("\nGoals:")
    goals = [(f"passive-on: >= {GOAL_X_NUMPY:g}x the numpy loop",
              w["np"] / w["mr"] >= GOAL_X_NUMPY, f"{w['np'] / w['mr']:.1f}x"),
             (f"passive-on: <= {GOAL_NS / 1e3:g} us per step", w["mr"] <= GOAL_NS,
              f"{w['mr']:.0f} ns")]
    for r in rows:
        for label, got in (("histories", r["nb"] / r["hist"]), ("indices only",
                                                                  r["nb0"] / r["core"])):
            goals.append((f"{r['case']}, {label}: >= numba", got >= GOAL_X_NUMBA,
                          f"{got:.2f}x"))
    for name, ok, got in goals:
        print(f"  {name:<44} {'met' if ok else 'MISSED':<7} {got}")
    print(f"  peak drifts (m): {np.array2string(w['drift'], precision=5)}")


def where(args):
    """Split one passive-on run's time from Python: wrapper, histories, dampers."""
    structure, damper = structures.presets.three_story(), presets.rd1005()
    t, ag = record()
    spec = Passive(V_ON)
    runs = {
        "simulate (histories, Python wrapper)": lambda: simulate(
            structure, [damper], "passive-on", (t, ag), dt=DT, v_max=V_ON, s_l=S_L, s_f=S_F,
            with_uncontrolled=False),
        "_core, histories (decimate=1)": lambda: core_run(structure, damper, t, ag, spec, 1),
        "_core, every 20th step (decimate=20)": lambda: core_run(structure, damper, t, ag,
                                                                 spec, 20),
        "_core, indices only (decimate=0)": lambda: core_run(structure, damper, t, ag, spec),
        "_core, uncontrolled, indices only": lambda: core_run(structure, damper, t, ag, None),
    }
    best = {name: np.inf for name in runs}
    faults = {}
    for _ in range(args.repeat):
        for name, fn in runs.items():
            f0 = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
            best[name] = min(best[name], best_of(fn, 1)[0])
            faults[name] = resource.getrusage(resource.RUSAGE_SELF).ru_minflt - f0
    steps = int(round((t[-1] - t[0]) / DT))
    print(f"\nWhere the time goes (passive-on, from Python; best of {args.repeat}):")
    print(f"  {'run':<40}{'ns/step':>9}{'page faults/run':>17}")
    for name in runs:
        print(f"  {name:<40}{1e9 * best[name] / steps:9.0f}{faults[name]:17d}")
    # the part of a call that holds the GIL (conversions, Plant::new, the result dict):
    # a 2-sample record, 40 steps
    run2 = run_args(structure, [damper], spec, (t[:2], ag[:2]),
                    Settings(dt=DT, v_max=V_ON, s_l=S_L, s_f=S_F, decimate=0,
                             with_uncontrolled=False))
    t_fix, _ = best_of(lambda: _core.simulate(run2), 2000)
    print(f"  fixed cost of a _core call (2-sample record, 40 steps): {1e6 * t_fix:.1f} us, "
          f"{100 * t_fix / best['_core, indices only (decimate=0)']:.2f} % of a run")


def batch_cases(k):
    return np.linspace(0.2, 0.6, k)


def batch(args):
    structure, damper = structures.presets.three_story(), presets.rd1005()
    t, ag1 = record(1.0)
    k = args.k
    scales = batch_cases(k)
    spec = Passive(V_ON)
    one = lambda sc: core_run(structure, damper, t, sc * ag1, spec)["J3"]  # noqa: E731
    one(0.4)  # warm
    t1 = t2 = np.inf
    for _ in range(args.batch_repeat):
        t0 = time.perf_counter()
        seq = [one(sc) for sc in scales]
        t1 = min(t1, time.perf_counter() - t0)
        with ThreadPoolExecutor(2) as ex:
            t0 = time.perf_counter()
            par = list(ex.map(one, scales))
            t2 = min(t2, time.perf_counter() - t0)
    if seq != par:
        raise SystemExit("batch: threaded runs differ from sequential ones")
    # the machine's own scaling: the numba loop (nogil) in the same two threads
    import closed_loop_models as nbm

    p = nbm.pack()
    one_nb = lambda sc: nbm.simulate(sc * ag1, DT_RECORD, DT, V_ON, True, p, False)[0][1]  # noqa
    one_nb(0.4)  # compile
    n1 = n2 = np.inf
    for _ in range(args.batch_repeat):
        t0 = time.perf_counter()
        [one_nb(sc) for sc in scales]
        n1 = min(n1, time.perf_counter() - t0)
        with ThreadPoolExecutor(2) as ex:
            t0 = time.perf_counter()
            list(ex.map(one_nb, scales))
            n2 = min(n2, time.perf_counter() - t0)
    print(f"\nBatch: {k} passive-on runs (scales {scales[0]:g} ... {scales[-1]:g}, "
          f"indices only), best of {args.batch_repeat}; {os.cpu_count()} cores; runs/s")
    print(f"  {'':<24}{'1 thread':>10}{'2 threads':>11}{'scaling':>9}")
    print(f"  {'mrctl (_core)':<24}{k / t1:10.1f}{k / t2:11.1f}{t1 / t2:8.2f}x   goal >= "
          f"{GOAL_SCALING:g}x: {'met' if t1 / t2 >= GOAL_SCALING else 'MISSED'}")
    print(f"  {'numba (nogil, peaks)':<24}{k / n1:10.1f}{k / n2:11.1f}{n1 / n2:8.2f}x   "
          "(what the machine gives)")

    print("\nPeak memory (VmHWM) of a fresh process running the batch, keeping per run:")
    print(f"  {'kept':<26}{'K = ' + str(k):>12}{'2K = ' + str(2 * k):>12}{'per run':>12}")
    for keep in ("indices", "histories"):
        rss = [int(subprocess.run([sys.executable, __file__, "--memory-child", str(n), keep],
                                  check=True, capture_output=True, text=True).stdout)
               for n in (k, 2 * k)]
        per = (rss[1] - rss[0]) / k
        label = "indices (decimate=0)" if keep == "indices" else "histories (decimate=1)"
        print(f"  {label:<26}{rss[0] / 1024:10.1f} MB{rss[1] / 1024:10.1f} MB"
              f"{per:9.0f} kB")


def memory_child(n, keep):
    """Run n passive-on cases, keep their indices (or whole results), print the peak RSS (kB)."""
    structure, damper = structures.presets.three_story(), presets.rd1005()
    t, ag1 = record(1.0)
    kept = []
    for sc in batch_cases(n):
        out = core_run(structure, damper, t, sc * ag1, Passive(V_ON),
                       decimate=0 if keep == "indices" else 1)
        kept.append({j: out[j] for j in ("J3", "J4", "J5", "J6")} if keep == "indices"
                    else out)
    # VmHWM, not ru_maxrss: Linux carries ru_maxrss over fork + exec from the parent
    with open("/proc/self/status") as f:
        print(next(int(line.split()[1]) for line in f if line.startswith("VmHWM:")))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="Python loop on 5 s only")
    ap.add_argument("--repeat", type=int, default=15)
    ap.add_argument("--np-repeat", type=int, default=2, help="runs of the Python loop")
    ap.add_argument("--k", type=int, default=40, help="runs in the batch")
    ap.add_argument("--batch-repeat", type=int, default=3)
    ap.add_argument("--skip-batch", action="store_true", help="timings only")
    ap.add_argument("--memory-child", nargs=2, metavar=("N", "KEEP"), help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.memory_child:
        memory_child(int(args.memory_child[0]), args.memory_child[1])
        return
    print(f"mrctl {getattr(mrctl, '__version__', '?')}")
    timings(args)
    if not args.skip_batch:
        where(args)
        batch(args)


if __name__ == "__main__":
    import sys as _sys
    from pathlib import Path as _Path

    _sys.path.insert(0, str(_Path(__file__).resolve().parent))
    from docs_fragment import documented  # --docs: the page of docs/benchmarks

    documented(main, "bench_closed_loop",
               "Time mrctl's closed-loop engine against a plain Python RK4 loop and numba")
