"""The issue's IDA study: 44 records x 20 levels x 4 controllers (3,520 runs), its speed
locally and on a 2-worker Dask LocalCluster, and its wall time on 64 workers (simulated).

Study: the shipped 6-story case (``six-story-passive-on-el-centro``: two shear-mode MR
dampers, RK4 at 2.5e-4 s with 4 substeps) under the FEMA P695 far-field set (44
motions), Sa(T1) = 0.05, 0.10, ... 1.00 g, controllers uncontrolled, passive-off,
passive-on and qft-clipped, on the 6-story building made yielding
(`mrctl.structures.presets.six_story_yielding`, bilinear stories, its stated assumptions)
with the case's dampers and settings (``STRUCTURE`` below).

A run costs about its number of steps, so on a machine where the full study takes hours
the script runs a *sample* of it (``--records``: every k-th record of the set, spread over
the set; ``--levels``: levels spread over the grid), measures steps per second, and
extrapolates to the full study by its total number of steps (said in the output; the
sample's records' mean length is printed beside the set's). ``--full`` runs it all.

The 64-worker figure is **simulated**, not measured: the per-task overhead of the Dask
scheduler is measured with no-op tasks on LocalClusters of 2, 4 and 8 worker processes,
and the study's chunks (their costs from the measured seconds per step of each
controller) are list-scheduled on W workers with that overhead serialized at the
scheduler. Not a test: nothing here asserts a time.

Run: ``python benches/bench_ida.py`` (``--records 4 --levels 2``, the default sample:
32 runs) or ``--full``.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # idle BLAS threads spin on 2 cores

import argparse
import heapq
import time

import numpy as np

CASE = "six-story-passive-on-el-centro"
CONTROLLERS = ["uncontrolled", "passive-off", "passive-on", "qft-clipped"]
LEVELS_G = np.round(np.arange(1, 21) * 0.05, 10)       # Sa(T1) = 0.05 ... 1.00 g
STORY_HEIGHT = 0.3  # m, assumed: the seed does not give the model's story height


def STRUCTURE(case):  # noqa: N802 - the case's dampers and settings, the yielding building
    from mrctl import structures
    from mrctl.risk.case import case_model

    _, dampers, settings = case_model(case)
    return structures.presets.six_story_yielding(), dampers, settings


def _spread(n_total: int, n: int) -> list[int]:
    return sorted({int(round(i)) for i in np.linspace(0, n_total - 1, n)})


def _noop(i):
    return i


def _warm() -> None:
    import mrctl.risk  # noqa: F401


def scheduler_overhead(n_workers: int, tasks: int = 300) -> float:
    """Seconds per no-op task through a LocalCluster of ``n_workers`` processes."""
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                      host="127.0.0.1", dashboard_address=None) as lc, Client(lc) as client:
        client.gather(client.map(_noop, range(20), pure=False))   # warm up
        t0 = time.perf_counter()
        client.gather(client.map(_noop, range(tasks), pure=False))
        return (time.perf_counter() - t0) / tasks


def simulate_schedule(costs: list[float], workers: int, overhead: float) -> float:
    """Makespan of chunks ``costs`` (s) list-scheduled in order on ``workers``, the
    scheduler dispatching one task per ``overhead`` seconds."""
    free = [0.0] * workers
    heapq.heapify(free)
    dispatch = 0.0
    end = 0.0
    for c in costs:
        w = heapq.heappop(free)
        dispatch += overhead
        start = max(w, dispatch)
        heapq.heappush(free, start + c)
        end = max(end, start + c)
    return end


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--records", type=int, default=4, help="records of the sample")
    parser.add_argument("--levels", type=int, default=2, help="levels of the sample")
    parser.add_argument("--full", action="store_true", help="run all 3,520 runs")
    parser.add_argument("--no-dask", action="store_true", help="local only")
    args = parser.parse_args()

    from dask.distributed import Client, LocalCluster

    import mrctl
    from mrctl import records, risk
    from mrctl.cases import load_shipped

    case = load_shipped(CASE)
    structure, dampers, settings = STRUCTURE(case)
    ff = records.record_set("far-field")
    levels = LEVELS_G * records.G0
    n_rec = len(ff) if args.full else args.records
    n_lev = len(levels) if args.full else args.levels
    rec_idx = _spread(len(ff), n_rec)
    lev_idx = _spread(len(levels), n_lev)
    sample = [ff[i] for i in rec_idx]
    lv = levels[lev_idx]
    loop_dt = settings["dt"]
    steps = {r.name: int(np.floor(r.duration / loop_dt + 1e-9)) + 1 for r in ff}
    full_steps = sum(steps.values()) * len(levels) * len(CONTROLLERS)
    n_runs = len(sample) * len(lv) * len(CONTROLLERS)
    sample_steps = sum(steps[r.name] for r in sample) * len(lv) * len(CONTROLLERS)
    print(f"mrctl {mrctl.__version__}, {os.cpu_count()} cores; case {CASE} "
          f"(dt {loop_dt:g} s, {settings.get('method', 'rk4')} x "
          f"{settings.get('substeps', 1)} substeps); controllers {', '.join(CONTROLLERS)}")
    print(f"full study: {len(ff)} records x {len(levels)} levels x {len(CONTROLLERS)} "
          f"controllers = {len(ff) * len(levels) * len(CONTROLLERS)} runs, "
          f"{full_steps / 1e6:.1f} M loop steps")
    mean_len = np.mean([r.duration for r in sample])
    print(f"run here: {len(sample)} records ({', '.join(r.name for r in sample)}; mean "
          f"{mean_len:.1f} s, the set's {np.mean([r.duration for r in ff]):.1f} s) x "
          f"levels {', '.join(f'{x:g}' for x in LEVELS_G[lev_idx])} g x "
          f"{len(CONTROLLERS)} = {n_runs} runs, {sample_steps / 1e6:.2f} M steps")

    kw = dict(levels=lv, im="sa-t1", story_heights=STORY_HEIGHT, settings=settings)
    t0 = time.perf_counter()
    local = risk.ida(structure, dampers, CONTROLLERS, sample, threads=os.cpu_count(), **kw)
    t_local = time.perf_counter() - t0
    print(f"local  (Rust, {os.cpu_count()} threads): {t_local:8.2f} s, "
          f"{n_runs / t_local:6.2f} runs/s, {sample_steps / t_local / 1e6:6.3f} M steps/s; "
          f"full study extrapolated: {full_steps / (sample_steps / t_local) / 3600:.2f} h")
    # seconds per step of each controller, for the schedule simulation
    per_ctl = {}
    for c in CONTROLLERS:
        t1 = time.perf_counter()
        risk.ida(structure, dampers, [c], sample[:1], threads=1, **dict(kw, levels=lv[:1]))
        per_ctl[c] = (time.perf_counter() - t1) / steps[sample[0].name]
    print("  s/step, one thread: " + ", ".join(f"{c} {v * 1e6:.2f} us"
                                                for c, v in per_ctl.items()))
    if not args.no_dask:
        t0 = time.perf_counter()
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                          host="127.0.0.1", dashboard_address=None) as lc, \
                Client(lc) as client:
            client.run(_warm)            # import mrctl on the workers before the clock
            t_start = time.perf_counter() - t0
            t0 = time.perf_counter()
            dask = risk.ida(structure, dampers, CONTROLLERS, sample, client=client, **kw)
            t_dask = time.perf_counter() - t0
        same = np.array_equal(local.frame["max_drift_ratio"], dask.frame["max_drift_ratio"])
        print(f"dask   (LocalCluster, 2 workers x 1 thread): {t_dask:8.2f} s, "
              f"{n_runs / t_dask:6.2f} runs/s (cluster start and worker imports "
              f"{t_start:.1f} s apart); "
              f"same results as local: {same}")
    print("scheduler overhead, no-op tasks (measured):")
    over = {}
    for w in (2, 4, 8):
        over[w] = scheduler_overhead(w)
        print(f"  {w} local workers: {over[w] * 1e3:.2f} ms per task")
    o = max(over.values())
    print(f"wall time of the full study on W workers (simulated: list scheduling of its "
          f"chunks, costs from the s/step above, {o * 1e3:.2f} ms per task at the "
          "scheduler):")
    for w in (2, 8, 16, 32, 64):
        size = min(32, max(1, -(-len(ff) * len(levels) // (4 * w))))
        costs = []
        for c in CONTROLLERS:
            runs = [steps[r.name] * per_ctl[c] for r in ff for _ in levels]
            costs += [sum(runs[i:i + size]) for i in range(0, len(runs), size)]
        wall = simulate_schedule(costs, w, o)
        ideal = sum(costs) / w
        print(f"  W = {w:2d}: {len(costs):4d} tasks of <= {size} runs, "
              f"{wall / 60:7.1f} min (ideal {ideal / 60:7.1f} min, efficiency "
              f"{ideal / wall:.2f})")


if __name__ == "__main__":
    import sys as _sys
    from pathlib import Path as _Path

    _sys.path.insert(0, str(_Path(__file__).resolve().parent))
    from docs_fragment import documented  # --docs: the page of docs/benchmarks

    documented(main, "bench_ida",
               "IDA study: 44 records x 20 levels x 4 controllers (3,520 runs)")
