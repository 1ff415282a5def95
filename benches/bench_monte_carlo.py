"""The issue's Monte Carlo study, locally and on a 2-worker Dask LocalCluster.

The shipped case ``three-story-monte-carlo``: the 3-story RTHT building with the
RD-1005 (S_L = 7.25, S_F = 60), RK4 at 5e-4 s, K and C each scaled by a factor uniform
in [0.9, 1.1] (+-10 %, seed 2009), every draw under El Centro, Loma Prieta and
Northridge x 0.4 (full records: 53.7 s, 40 s, 40 s), with the uncontrolled run of each
draw for J1, J2. Controller: clipped-backstepping (5.42, 5.48) when it is registered,
else passive-on (said in the output). 334 draws x 3 records = 1,002 runs.

Prints runs per second for (a) the local Rust batch on all cores
(`mrctl.batch.run_study`, i.e. `mrctl.simulate_batch`) and (b) a
``dask.distributed.LocalCluster(n_workers=2, processes=True, host="127.0.0.1")``, and
checks that both give the same DataFrame (same bits). Cluster start-up is timed
apart from the study.

Run: ``python benches/bench_monte_carlo.py`` (``--samples N`` to change the size).
Not a test: nothing here asserts a time.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # idle BLAS threads spin on 2 cores

import argparse
import time


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--samples", type=int, default=334,
                        help="Monte Carlo draws (x 3 records; default 334: 1,002 runs)")
    args = parser.parse_args()

    import pandas as pd
    from dask.distributed import Client, LocalCluster

    import mrctl
    from mrctl.batch import Sweep, run_study
    from mrctl.cases import load_shipped

    case = load_shipped("three-story-monte-carlo")
    controller = ("clipped-backstepping" if "clipped-backstepping" in mrctl.controllers.names()
                  else "passive-on")
    sweep = Sweep.from_case(case, samples=args.samples, controllers=[controller])
    n = sweep.samples * len(sweep.records)
    print(f"mrctl {mrctl.__version__}, {os.cpu_count()} cores; controller: {controller}"
          + ("" if controller == "clipped-backstepping"
             else " (clipped-backstepping is not registered)"))
    print(f"study: {sweep.samples} draws x {len(sweep.records)} records "
          f"({', '.join(sweep.records)}) x 0.4 = {n} runs, +-{100 * sweep.stiffness:g} % K, "
          f"+-{100 * sweep.damping:g} % C, seed {sweep.seed}, RK4 at 5e-4 s, each with its "
          "uncontrolled run")

    local = run_study(case, sweep)
    df_local = local.to_dataframe()
    print(f"local  ({local.backend}): {local.wall_s:7.2f} s, "
          f"{local.runs_per_second:7.1f} runs/s")

    t0 = time.perf_counter()
    with LocalCluster(n_workers=2, processes=True, host="127.0.0.1", threads_per_worker=1,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        start = time.perf_counter() - t0
        dask = run_study(case, sweep, client=client)
    df_dask = dask.to_dataframe()
    print(f"dask   ({dask.backend}): {dask.wall_s:7.2f} s, {dask.runs_per_second:7.1f} "
          f"runs/s (cluster start-up {start:.1f} s, not counted)")

    same = df_local.equals(df_dask)
    try:
        pd.testing.assert_frame_equal(df_local, df_dask, check_exact=True)
    except AssertionError as e:
        same = False
        print(f"DIFFERENT: {e}")
    print(f"identical results (local vs dask, all {len(df_local)} rows, every column): "
          f"{'yes' if same else 'NO'}")
    g = df_local.groupby("record")[["J1", "J2", "J3", "J4", "J5", "J6"]].agg(["mean", "std"])
    print("\nper record, mean and std over the draws (J3 m, J4 m/s2, J6 N):")
    print(g.to_string(float_format=lambda v: f"{v:.4g}"))
    if not same:
        raise SystemExit(1)


if __name__ == "__main__":
    import sys as _sys
    from pathlib import Path as _Path

    _sys.path.insert(0, str(_Path(__file__).resolve().parent))
    from docs_fragment import documented  # --docs: the page of docs/benchmarks

    documented(main, "bench_monte_carlo",
               "Monte Carlo study, locally and on a 2-worker Dask LocalCluster")
