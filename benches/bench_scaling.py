"""Cost per step as the work grows: shear buildings of 3 ... 76 floors, with one damper
or one every third story, in mrctl and in numba (the same equations for matrices).

Each building: floors of 20 253 kg joined by stories of 5.661e6 N/m (the 3-story
building's upper stories, 4.16-4.18), 2 % modal damping, RD-1005 Bouc-Wen dampers
(S_L = 7.25, S_F = 60) passive-on at 5 V, under the classic El Centro NS x 0.4 at
dt = 5e-4 s; peaks and indices only (``decimate=0``). The peer is
``closed_loop_models.simulate_general`` (numba, dense ``M^-1 K``, ``M^-1 C``); the
two are checked to agree on the peak drifts first. Prints ns per step, ns per step
and floor, and the ratio numba / mrctl (> 1: mrctl faster); writes
``docs/benchmarks/scaling.json``. Not a test: nothing here asserts a time.

Run: ``python benches/bench_scaling.py [--repeat 3] [--seconds 53.76]``.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import sys
import time
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "docs" / "_ext"))

import closed_loop_models as nbm  # noqa: E402

import mrctl  # noqa: E402
from mrctl.dampers import presets  # noqa: E402
from mrctl.structures import ModalDamping, shear_building  # noqa: E402

RECORD = (HERE.parent / ".." / "shared" / "data" / "ground_motions" / "reference"
          / "elcentro1940_NS_classic_dt0.02_mps2.txt")
DT_RECORD, SCALE, DT, V_ON, S_L, S_F = 0.02, 0.4, 5e-4, 5.0, 7.25, 60.0
FLOORS = (3, 6, 10, 20, 40, 76)
M_FLOOR, K_STORY = 20253.0, 5.661e6


def building(n: int, layout: str):
    stories = [1] if layout == "1" else list(range(1, n + 1, 3))
    return shear_building([M_FLOOR] * n, [K_STORY] * n, damping=ModalDamping(0.02),
                          dampers=[(s - 1, s) for s in stories])


def best(fn, repeat):
    t = np.inf
    out = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        t = min(t, time.perf_counter() - t0)
    return t, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--seconds", type=float, default=53.76, help="span of the record used")
    ap.add_argument("--no-fragment", action="store_true")
    ap.add_argument("--docs", action="store_true", help="write the docs file (the default)")
    args = ap.parse_args()
    ag = SCALE * np.loadtxt(RECORD)
    ag = ag[: int(round(args.seconds / DT_RECORD)) + 1]
    t = DT_RECORD * np.arange(ag.size)
    damper = presets.rd1005()
    p = nbm.pack()
    print(f"passive-on shear buildings, El Centro x {SCALE:g} ({t[-1]:g} s), dt = {DT:g} s; "
          f"best of {args.repeat}; ns per step")
    hdr = (f"{'floors':>6}{'dampers':>8}{'mrctl':>10}{'numba':>10}{'x numba':>9}"
           f"{'mrctl/floor':>13}  {'agree':>7}")
    print(hdr)
    print("-" * len(hdr))
    rows = []
    for n in FLOORS:
        for layout in ("1", "every 3rd story"):
            s = building(n, layout)
            nd = s.D_s.shape[0]
            M = np.asarray(s.M)
            minv = np.linalg.inv(M)
            args_nb = (ag, DT_RECORD, DT, V_ON, p, minv @ s.K, minv @ s.C,
                       minv @ np.asarray(s.G_s).reshape(n, nd),
                       np.asarray(s.D_s).reshape(nd, n), S_L, S_F)
            nbm.simulate_general(ag[:3], *args_nb[1:])  # compile (once per signature)

            def mr():
                return mrctl.simulate(s, [damper] * nd, "passive-on", (t, ag), dt=DT,
                                      v_max=V_ON, s_l=S_L, s_f=S_F, decimate=0,
                                      with_uncontrolled=False)
            r = mr()
            steps = r.steps
            pd_nb = nbm.simulate_general(*args_nb)
            agree = float(np.max(np.abs(pd_nb - r.peaks["drift"])) / np.max(pd_nb))
            if agree > 1e-8:
                raise SystemExit(f"{n} floors: mrctl and numba disagree ({agree:.1e})")
            t_mr = t_nb = np.inf
            for _ in range(args.repeat):  # interleaved
                t_mr = min(t_mr, best(mr, 1)[0])
                t_nb = min(t_nb, best(lambda: nbm.simulate_general(*args_nb), 1)[0])
            ns_mr, ns_nb = 1e9 * t_mr / steps, 1e9 * t_nb / steps
            print(f"{n:6d}{nd:8d}{ns_mr:10.0f}{ns_nb:10.0f}{ns_nb / ns_mr:9.2f}"
                  f"{ns_mr / n:13.1f}  {agree:7.0e}")
            rows.append({"floors": n, "dampers": nd, "mrctl (ns/step)": f"{ns_mr:.0f}",
                         "numba (ns/step)": f"{ns_nb:.0f}",
                         "ratio (numba/mrctl)": f"{ns_nb / ns_mr:.2f}",
                         "mrctl ns/step/floor": f"{ns_mr / n:.1f}"})
    if not args.no_fragment:
        from benchmarks_page import write_fragment

        path = write_fragment(
            "scaling", "Cost per step against the number of floors and dampers", rows,
            columns=list(rows[0]),
            note=("benches/bench_scaling.py: passive-on shear buildings with RD-1005 "
                  "dampers, El Centro x 0.4, dt 5e-4 s, indices only; numba is the same "
                  f"equations with dense matrices; load average {os.getloadavg()[0]:.1f}."),
            machine=f"{os.cpu_count()} cores",
            date=datetime.now(timezone.utc).strftime("%Y-%m-%d"))
        print(f"wrote {path.relative_to(HERE.parent)}")


if __name__ == "__main__":
    main()
