"""Time the LMI design of mrctl.lmi: clarabel called directly against cvxpy.

Two plants: the well-conditioned 2-story building of tests/reference/lmi_cvxpy.py,
where both formulations reach the same gamma, and the seed's 3-story problem (7.30).
For each mode ("hinf": 7.22; "mixed": 7.22 and 7.27) it times

- one conic solve of mrctl.lmi (assembly of the PSD-cone data from the LMIs and the
  clarabel solve, from `MixedDesign.solver`),
- the whole `mixed_h2_hinf_sof` (scaling, solve, back-off search, verification),
- the independent cvxpy formulation solved by clarabel through cvxpy (canonicalization
  included), with the same scaling,

and prints the times (median of ``--repeat`` runs) and cvxpy / direct as a ratio.
Run: ``python benches/bench_lmi.py``. Not a test: nothing here asserts a time.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import sys
import time
import warnings
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

from reference import lmi_cvxpy  # noqa: E402

from mrctl.lmi import mixed_h2_hinf_sof, presets  # noqa: E402


def median_time(fn, repeat):
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times)), out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    opts = ap.parse_args()
    plants = {"2-story": lmi_cvxpy.two_story_plant(),
              "3-story (7.30)": presets.three_story_problem().matrices()}
    print(f"{'plant':16s} {'mode':6s} {'solve':>9s} {'design':>9s} {'cvxpy':>9s} "
          f"{'cvxpy/solve':>12s}  gamma (ours | cvxpy)")
    for name, args in plants.items():
        for mode in ("hinf", "mixed"):
            t_design, d = median_time(lambda: mixed_h2_hinf_sof(*args, mode=mode),
                                      opts.repeat)
            t_solve = d.solver.solve_time + d.solver.assembly_time
            s = d.scaling
            sd = {"t": s.t, "su": s.su, "so": s.so, "sw": s.sw, "sc": s.sc}
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                t_cvx, (g_cvx, _, status) = median_time(
                    lambda: lmi_cvxpy.solve(*args, mode=mode, solver="CLARABEL",
                                            scaling=sd), opts.repeat)
            g_txt = (f"{g_cvx:.5g}" + ("" if status == "optimal" else f" ({status})")
                     if np.isfinite(g_cvx) else status.split(":")[0])
            print(f"{name:16s} {mode:6s} {1e3 * t_solve:7.1f}ms {1e3 * t_design:7.1f}ms "
                  f"{1e3 * t_cvx:7.1f}ms {t_cvx / t_solve:11.2f}x  {d.gamma:.5g} | {g_txt}")


if __name__ == "__main__":
    import sys as _sys
    from pathlib import Path as _Path

    _sys.path.insert(0, str(_Path(__file__).resolve().parent))
    from docs_fragment import documented  # --docs: the page of docs/benchmarks

    documented(main, "bench_lmi",
               "Time the LMI design of mrctl.lmi: clarabel called directly against cvxpy")
