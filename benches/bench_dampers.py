"""Time mrctl's damper simulations against a plain numpy RK4 loop and numba.

For each model, ``simulate`` on a 4 Hz, 1 cm sinusoid of 10 s at 1e-4 s (100 000
RK4 steps, one per sample; the command ramps 0 -> 5 -> 0 V) against the same RK4
equations (benches/rk4_models.py) run (i) as an interpreted Python/numpy loop and
(ii) compiled by numba's ``@njit``. Prints ns per step and the ratios, checks that
the three agree, and for Bouc-Wen compares the time of one step with a flop count.

Run: ``python benches/bench_dampers.py`` (``--quick``: the numpy loop on 1 s only).
Not a test: nothing here asserts a time.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # idle BLAS threads spin on 2 cores

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from rk4_models import MODELS, make_rk4  # noqa: E402

import mrctl.dampers as dampers  # noqa: E402

DT, DURATION, FREQ, AMP = 1e-4, 10.0, 4.0, 0.01

# Flops of one RK4 step of the filtered Bouc-Wen model with n = 2 (what mrctl does):
#   per right-hand side: input fraction (t - t0)/h 2, lerp of xdot and v 4,
#   z' = kappa xdot - z^2 (phi |xdot| sgn z + beta xdot) 8, filter -eta (v_f - v) 2: 16
#   x 4 stages = 64; stage states y + c h k: 3 x 2 components x 2 = 12; final
#   y += h/6 (k1 + 2 (k2 + k3) + k4): 2 x 6 = 12; stage times and h/2, h/6: 4;
#   h and 1/h of the interval: 2; the force after the step: 12.
BW_FLOPS = 64 + 12 + 12 + 4 + 2 + 12
CLOCK_HZ = 3.0e9  # assumed core clock (this machine: AMD EPYC Zen 4, 2.6 GHz base)
SCALAR_FLOPS_PER_CYCLE = 4  # two scalar FMA pipes, an FMA counted as 2 flops
# A single trajectory is a serial chain: each stage needs the previous one. With
# z' grouped as (kappa xdot - beta xdot |z|^2) - phi |xdot| copysign(|z|^2, z), its
# critical path per stage is |z| 1 -> z^2 3 -> x beta xdot 3 -> kappa xdot - . 3
# -> - . 3 = 13 cycles, then the stage state y + c h k, 3 + 3 = 6 (Zen 4 latencies:
# add/mul 3; no FMA in the default x86-64 target); the final combination adds 9.
BW_CRITICAL_CYCLES = 3 * (13 + 6) + 13 + 9


def history(duration=DURATION):
    t = np.arange(0.0, duration + 0.5 * DT, DT)
    w = 2 * np.pi * FREQ
    x = AMP * np.sin(w * t)
    xd = AMP * w * np.cos(w * t)
    v = 2.5 * (1 - np.cos(2 * np.pi * t / DURATION))
    return t, x, xd, v


def best_of(fn, repeat):
    best = np.inf
    out = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def rel(a, b):
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="numpy loop on 1 s only")
    ap.add_argument("--repeat", type=int, default=25)
    args = ap.parse_args()

    t, x, xd, v = history()
    steps = t.size - 1
    nq = t.size if not args.quick else int(round(1.0 / DT)) + 1
    rows = []
    for label, m in MODELS.items():
        d = getattr(dampers, m.cls)(**m.kwargs)
        p = m.pack(m.kwargs)
        py = make_rk4(m.rhs, m.force, m.n_states, jit=False)
        t_np, f_np = best_of(lambda: py(t[:nq], x[:nq], xd[:nq], v[:nq], p), 1)
        nb = make_rk4(m.rhs, m.force, m.n_states, jit=True)
        nb(t[:10], x[:10], xd[:10], v[:10], p)  # compile
        # interleaved, so that a busy machine penalizes both alike; best of the runs
        t_mr = t_core = t_nb = np.inf
        for _ in range(args.repeat):
            dt_mr, f_mr = best_of(lambda: d.simulate(t, x, xd, v), 1)
            dt_core, _ = best_of(lambda: d._model.simulate(t, x, xd, v), 1)
            dt_nb, f_nb = best_of(lambda: nb(t, x, xd, v, p), 1)
            t_mr, t_core, t_nb = min(t_mr, dt_mr), min(t_core, dt_core), min(t_nb, dt_nb)
        ns = lambda sec, n=steps: 1e9 * sec / n  # noqa: E731
        rows.append((label, ns(t_mr), ns(t_core), ns(t_np, nq - 1), ns(t_nb),
                     rel(f_mr[:nq], f_np), rel(f_nb, f_mr)))

    hdr = (f"{'model':<28}{'mrctl':>9}{'(_core)':>9}{'numpy':>10}{'numba':>9}"
           f"{'x numpy':>9}{'x numba':>9}   {'|mrctl-np|':>10} {'|numba-mrctl|':>13}")
    print(f"ns per RK4 step, 4 Hz sinusoid, 10 s at {DT:g} s ({steps} steps); "
          f"best of {args.repeat}{' (numpy: 1 s)' if args.quick else ''}")
    print(hdr)
    print("-" * len(hdr))
    for label, mr, core, npy, nb, e_np, e_nb in rows:
        print(f"{label:<28}{mr:9.1f}{core:9.1f}{npy:10.0f}{nb:9.1f}{npy / mr:9.0f}"
              f"{nb / mr:9.2f}   {e_np:10.1e} {e_nb:13.1e}")
    print("(x numpy, x numba: how many times faster mrctl is; last two columns: relative "
          "force differences, same equations)")

    bw = rows[0]
    peak = CLOCK_HZ * SCALAR_FLOPS_PER_CYCLE
    print(f"\nBouc-Wen (RD-1005, n = 2, filter): ~{BW_FLOPS} flops per RK4 step.")
    print(f"  throughput bound at {SCALAR_FLOPS_PER_CYCLE} scalar flops/cycle x "
          f"{CLOCK_HZ / 1e9:.1f} GHz = {peak / 1e9:.0f} Gflop/s: "
          f"{1e9 * BW_FLOPS / peak:.1f} ns per step")
    print(f"  latency bound (one trajectory is a serial chain, ~{BW_CRITICAL_CYCLES} cycles "
          f"on its critical path): {1e9 * BW_CRITICAL_CYCLES / CLOCK_HZ:.1f} ns per step")
    print(f"  mrctl: {bw[1]:.1f} ns per step from Python ({bw[2]:.1f} ns in _core.simulate), "
          f"{BW_FLOPS / bw[1]:.2f} Gflop/s")

    # Where the time goes, Bouc-Wen: fixed cost of a call vs per-step cost.
    d = getattr(dampers, MODELS[next(iter(MODELS))].cls)(**MODELS[next(iter(MODELS))].kwargs)
    t_call, _ = best_of(lambda: d.simulate(t[:2], x[:2], xd[:2], v[:2]), 2000)
    t_conv, _ = best_of(lambda: [np.ascontiguousarray(np.asarray(a, dtype=np.float64))
                                 for a in (t, x, xd, v)], 200)
    t_states, _ = best_of(lambda: d.simulate(t, x, xd, v, return_states=True), args.repeat)
    print(f"  per call: {1e6 * t_call:.1f} us fixed (Python wrapper + argument parsing); "
          f"input conversion of float64 arrays {1e6 * t_conv:.1f} us (no copy); "
          f"return_states=True: {1e9 * t_states / steps:.1f} ns per step")


if __name__ == "__main__":
    import sys as _sys
    from pathlib import Path as _Path

    _sys.path.insert(0, str(_Path(__file__).resolve().parent))
    from docs_fragment import documented  # --docs: the page of docs/benchmarks

    documented(main, "bench_dampers",
               "Time mrctl's damper simulations against a plain numpy RK4 loop and numba")
