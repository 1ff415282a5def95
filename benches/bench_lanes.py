"""Per-core throughput of the Monte Carlo study in SIMD lanes, the scalar engine and numba.

The runs of the shipped case ``three-story-monte-carlo`` under clipped-backstepping
(5.42, 5.48, sampled every step): the 3-story building with the RD-1005 (S_L = 7.25,
S_F = 60, ideal actuator), RK4 at 5e-4 s, K and C each scaled by a factor uniform in
[0.9, 1.1] (seed 2009), El Centro, Loma Prieta and Northridge x 0.4 (full records), each
run with its uncontrolled run (J1, J2): 334 draws x 3 records = 1,002 runs by default.
The law is designed for each draw's own K and C (the study designs it on the nominal
building; numba's flat loop reads one K and C for both; the work per step is the same).

On ONE thread, from one process (per-core throughput: runs per CPU second of the
process, so that other work on a shared machine counts less; wall time printed too;
a run counts its uncontrolled run):

- lanes: ``mrctl.simulate_batch(cases, threads=1)``, the default (the engine steps the
  runs W at a time in SIMD lanes; W = ``mrctl._core.lane_width()``, 8 with AVX-512,
  4 with AVX2);
- scalar: the same call with ``lanes=False`` (one run after the other);
- numba: the same equations written flat (`closed_loop_models.simulate_backstepping` and
  `closed_loop_models.simulate` for the uncontrolled run), one run after the other.

The three are checked first: lanes and scalar give the same bits (every index and peak
of every run), numba the same peak drifts to 1e-8. The case dicts are built before any
timing (not counted). Goal (issue 13): lanes >= 3x scalar and >= 3x numba per core.

Run: ``python benches/bench_lanes.py`` (``--quick``: 60 runs, best of 3; ``--runs N``;
``--controller passive-on`` or ``passive-off`` for the passive studies; ``--docs``
writes the fragment of the docs' benchmarks page). Not a test: nothing here asserts a
time.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import math
import resource
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
GOAL = 3.0
QUICK_RUNS = 60


def _cpu():
    """CPU seconds of this process (user + system, every thread): the work of the one
    thread each engine runs on, whatever else the machine does."""
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def _cases(n_runs, controller="clipped-backstepping"):
    """The first ``n_runs`` runs of the study as `simulate_batch` cases, their specs and
    structures."""
    from mrctl import controllers
    from mrctl.batch.sweep import Sweep, runs
    from mrctl.cases import load_shipped
    from mrctl.cases.build import build

    case = load_shipped("three-story-monte-carlo")
    sweep = Sweep.from_case(case, samples=math.ceil(n_runs / 3),
                            controllers=[controller])
    specs = runs(case, sweep)[:n_runs]
    built = [build(case, controller=s.controller, record=s.record,
                   stiffness_factor=s.stiffness_factor, damping_factor=s.damping_factor)
             for s in specs]
    # The law designed for each draw's own K and C (the study designs it on the nominal
    # building): numba's flat loop reads one K and C for both; the work is the same.
    for b in built:
        b.controller = controllers.make(controller, b.structure, b.dampers,
                                        v_max=float(b.settings.v_max))
    return specs, built


def _numba_inputs(built):
    """Per run: the record and the packed parameters (the draw's C and K) of numba."""
    import closed_loop_models as nbm

    out = []
    for b in built:
        st, rec = b.structure, b.excitation
        p = nbm.pack()
        # p: 10 damper parameters, S_L, S_F, C (9), K (9), M
        p[12:21] = np.asarray(st.C, dtype=float).ravel()
        p[21:30] = np.asarray(st.K, dtype=float).ravel()
        if not np.allclose(np.diag(st.M), nbm.M):
            raise SystemExit("the numba peer has the preset's masses only")
        out.append((np.ascontiguousarray(rec.acc, dtype=float), float(rec.dt), p))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=None,
                        help="runs (default 1,002: 334 draws x 3 records)")
    parser.add_argument("--quick", action="store_true", help=f"{QUICK_RUNS} runs")
    parser.add_argument("--repeat", type=int, default=None,
                        help="best of N (default 1; 3 with --quick)")
    parser.add_argument("--controller", default="clipped-backstepping",
                        choices=["clipped-backstepping", "passive-on", "passive-off"],
                        help="the study's law (default clipped-backstepping)")
    args = parser.parse_args()
    n_runs = args.runs or (QUICK_RUNS if args.quick else 1002)
    args.repeat = args.repeat or (3 if args.quick else 1)

    sys.path.insert(0, str(HERE))
    import closed_loop_models as nbm

    import mrctl
    from mrctl import _core

    specs, built = _cases(n_runs, args.controller)
    lanes_cases = [b.as_batch_case() for b in built]
    scalar_cases = [dict(c, settings=c["settings"].replace(lanes=False)) for c in lanes_cases]
    nb_inputs = _numba_inputs(built)
    s0 = built[0].settings
    dt, v_max = float(s0.dt), float(s0.v_max)
    h1, h2 = 1e-3, 1e-6  # the seed's backstepping gains (5.3.2), mrctl's defaults
    width = _core.lane_width()
    print(f"mrctl {mrctl.__version__}, {os.cpu_count()} cores, {width} lanes per core")
    print(f"study: {n_runs} runs of three-story-monte-carlo under {args.controller} "
          f"({', '.join(sorted({s.record for s in specs}))} x 0.4, +-10 % K and C, "
          "each with its uncontrolled run), RK4 at 5e-4 s; one thread each")

    v_passive = v_max if args.controller == "passive-on" else 0.0

    def run_numba():
        out = []
        for ag, dt_rec, p in nb_inputs:
            if args.controller == "clipped-backstepping":
                c = nbm.simulate_backstepping(ag, dt_rec, dt, v_max, h1, h2, p, False)
            else:
                c = nbm.simulate(ag, dt_rec, dt, v_passive, True, p, False)
            u = nbm.simulate(ag, dt_rec, dt, 0.0, False, p, False)
            out.append((c[0], c[1], u[1]))
        return out

    # compile numba, then agreement first (a few runs)
    ag, dt_rec, p = nb_inputs[0]
    nbm.simulate_backstepping(ag[:3], dt_rec, dt, v_max, h1, h2, p, False)
    nbm.simulate(ag[:3], dt_rec, dt, 0.0, False, p, False)

    def timed(fn):
        """Best of ``repeat`` runs: (wall s, CPU s of the process, output)."""
        best = (math.inf, math.inf, None)
        for _ in range(args.repeat):
            w0, c0 = time.perf_counter(), _cpu()
            out = fn()
            w, c = time.perf_counter() - w0, _cpu() - c0
            if c < best[1]:
                best = (w, c, out)
        return best

    # interleaved, so that a busy machine penalizes all alike
    w_lanes, t_lanes, res_lanes = timed(lambda: mrctl.simulate_batch(lanes_cases, threads=1))
    w_scalar, t_scalar, res_scalar = timed(
        lambda: mrctl.simulate_batch(scalar_cases, threads=1))
    w_nb, t_nb, res_nb = timed(run_numba)

    same = all(
        a["steps"] == b["steps"]
        and all(a["indices"][k] == b["indices"][k] for k in a["indices"])
        and all(np.array_equal(a["peaks"][k], b["peaks"][k]) for k in a["peaks"])
        for a, b in zip(res_lanes, res_scalar))
    worst = max(float(np.max(np.abs(r["peaks"]["drift"] - n[0]) / np.max(np.abs(n[0]))))
                for r, n in zip(res_lanes, res_nb))
    print(f"lanes and scalar: {'the same bits' if same else 'DIFFERENT'} "
          f"(indices and peaks of all {n_runs} runs); numba: peak drifts within "
          f"{worst:.1e} relative")
    if not same or worst > 1e-8:
        raise SystemExit("the implementations disagree")

    rows = [("mrctl, lanes", w_lanes, t_lanes),
            ("mrctl, scalar (lanes=False)", w_scalar, t_scalar),
            ("numba, same equations", w_nb, t_nb)]
    print(f"\n{'':<30}{'wall (s)':>10}{'CPU (s)':>10}{'runs/s per core':>18}")
    for name, w, t in rows:
        print(f"{name:<30}{w:10.2f}{t:10.2f}{n_runs / t:18.1f}")
    print("(runs/s per core: runs per CPU second of the one thread, best of "
          f"{args.repeat}; the ratios below are of CPU time)")
    r_scalar, r_nb = t_scalar / t_lanes, t_nb / t_lanes
    print(f"\nlanes / scalar: {r_scalar:.2f}x (goal >= {GOAL:g}x: "
          f"{'met' if r_scalar >= GOAL else 'NOT met'})")
    print(f"lanes / numba:  {r_nb:.2f}x (goal >= {GOAL:g}x: "
          f"{'met' if r_nb >= GOAL else 'NOT met'})")


if __name__ == "__main__":
    sys.path.insert(0, str(HERE))
    from docs_fragment import documented  # --docs: the page of docs/benchmarks

    documented(main, "bench_lanes",
               "Monte Carlo in SIMD lanes: per-core throughput against the scalar engine "
               "and numba")
