"""What the engine's guards cost and how quickly Ctrl-C stops a run (issue 16, 1-3).

In one run: the 3-story passive-on run (El Centro x 0.4, dt 5e-4 s, indices only)
with the plausibility bound (the default) and without (``plausibility=None``), from
the main thread (which polls for signals) and from a worker thread (which does not):
ns per step and the differences. Then the time from SIGINT to the exit of a process
running a long single run and a long batch (tests/test_closed_loop_guards.py's script), over
``--signals`` tries. With ``--docs``, keeps its report in ``docs/benchmarks/bench_guards.json``
(benches/docs_fragment.py). Not a test.

Run: ``python benches/bench_guards.py [--repeat 15] [--signals 5] [--docs]``.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import signal
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "docs" / "_ext"))
sys.path.insert(0, str(HERE.parent / "tests"))

import mrctl  # noqa: E402
from mrctl import structures  # noqa: E402
from mrctl.dampers import presets  # noqa: E402

RECORD = (Path(os.environ.get("MRCTL_DATA", HERE.parents[1] / "shared" / "data"))
          / "ground_motions" / "reference"
          / "elcentro1940_NS_classic_dt0.02_mps2.txt")


def run(plausibility):
    ag = 0.4 * np.loadtxt(RECORD)
    t = 0.02 * np.arange(ag.size)
    s, d = structures.presets.three_story(), presets.rd1005()
    return lambda: mrctl.simulate(s, [d], "passive-on", (t, ag), s_l=7.25, s_f=60.0,
                                  decimate=0, with_uncontrolled=False,
                                  plausibility=plausibility)


def latency(kind: str) -> float:
    from test_closed_loop_guards import LONG_RUN

    p = subprocess.Popen([sys.executable, "-c", LONG_RUN, kind], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    try:
        p.stdout.readline()
        time.sleep(2.0)
        t0 = time.perf_counter()
        p.send_signal(signal.SIGINT)
        out, _ = p.communicate(timeout=120)
        dt = time.perf_counter() - t0
    finally:
        p.kill()
    if "interrupted" not in out:
        raise SystemExit(f"{kind}: SIGINT did not interrupt the run ({out!r})")
    return dt


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=15)
    ap.add_argument("--signals", type=int, default=5)
    args = ap.parse_args()
    with_bound, without = run(10.0), run(None)
    steps = with_bound().steps
    pool = ThreadPoolExecutor(1)
    cases = {"bound, main thread (polls signals)": lambda: with_bound(),
             "no bound, main thread": lambda: without(),
             "bound, worker thread (no signal poll)": lambda: pool.submit(with_bound).result(),
             "no bound, worker thread": lambda: pool.submit(without).result()}
    best = dict.fromkeys(cases, np.inf)
    for _ in range(args.repeat):  # interleaved
        for name, fn in cases.items():
            t0 = time.perf_counter()
            fn()
            best[name] = min(best[name], time.perf_counter() - t0)
    ns = {k: 1e9 * v / steps for k, v in best.items()}
    print(f"3-story passive-on, {steps} steps, indices only, best of {args.repeat}: ns/step")
    for k, v in ns.items():
        print(f"  {k:<42}{v:8.1f}")
    bound_cost = ns["bound, worker thread (no signal poll)"] - ns["no bound, worker thread"]
    poll_cost = (ns["bound, main thread (polls signals)"]
                 - ns["bound, worker thread (no signal poll)"])
    print(f"  the bound costs {bound_cost:+.1f} ns/step, the signal poll {poll_cost:+.1f} "
          "ns/step (differences within the noise of the machine mean nothing measurable)")
    lat = {kind: [latency(kind) for _ in range(args.signals)] for kind in ("single", "batch")}
    print(f"SIGINT to exit, {args.signals} tries (goal ~0.2 s, test bound 10 s):")
    for kind, v in lat.items():
        print(f"  {kind:<8} median {np.median(v):.3f} s, worst {max(v):.3f} s")


if __name__ == "__main__":
    from docs_fragment import documented  # --docs: the page of docs/benchmarks

    documented(main, "bench_guards", "What the engine's guards cost and how quickly Ctrl-C stops")
