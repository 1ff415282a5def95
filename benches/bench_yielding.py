"""Yielding stories: how the bilinear kinks are integrated, and mrctl against OpenSees.

The yielding 6-story building (``structures.presets.six_story_yielding``: bilinear
stories, yield at half the uncontrolled linear peak story shear under El Centro x 0.4,
b = 0.05), no dampers, under the first 10 s of El Centro (bundled, NS) at scale
``--scale`` (default 1.0: peak ductilities 2-6).

1. Convergence. mrctl (RK4, the kinks located as events) against the independent
   reference tests/reference/yielding_shear_building.py (scipy DOP853 at rtol 1e-11,
   scipy's event location), at dt = 5e-3 ... 6.25e-4 s; beside it the alternative that was
   not chosen, RK4 with Steel01's return map from the state committed at the start of
   each step (written here in numpy), on the same building. Prints the max drift error
   over the largest drift, and the observed orders.
2. Speed and accuracy against OpenSees: the same building of zeroLength/Steel01
   stories (tests/opensees_shear.py), Newmark average acceleration with Newton at
   dt = 5e-4 s, against mrctl at 5e-4 s: wall time per step, the ratio, and each one's
   error against the reference.
3. The closed loop: the seed's 6-story building with its two Bouc-Wen dampers
   (passive-on; RK4 at 2.5e-4 s with 4 substeps, as its case files) on the whole
   El Centro x 0.4, linear against yielding (bilinear and Bouc-Wen stories): wall time
   per loop step and the ratio (the price of the story states and the event location).

Run: ``python benches/bench_yielding.py [--scale 1.0] [--docs]`` (``--docs``: keep the report
in ``docs/benchmarks/bench_yielding.json``, benches/docs_fragment.py). Not a test: nothing
here asserts a time.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "tests"))

from reference import yielding_shear_building as ref  # noqa: E402

from mrctl import records  # noqa: E402
from mrctl.structures import Rayleigh, presets, shear_building  # noqa: E402

T_END = 10.0
STEPS = (5e-3, 2.5e-3, 1.25e-3, 6.25e-4)


def committed_return_map(structure, t, ag, dt):
    """RK4 with the story shears from Steel01's return map on the state committed at
    the start of each step (V = clip(V_n + k0 (d - d_n), lower(d), upper(d)))."""
    M, C, K = structure.M, structure.C, structure.K
    n = M.shape[0]
    T = np.eye(n) - np.eye(n, k=-1)
    Minv = np.linalg.inv(M)
    s = structure.stories
    k0 = np.array([x.k0 for x in s])
    fy = np.array([x.fy for x in s])
    b = np.array([x.b for x in s])
    Kf = K - T.T @ np.diag(k0) @ T

    def shear(d, vn, dn):
        c, r = b * k0 * d, (1 - b) * fy
        return np.clip(vn + k0 * (d - dn), c - r, c + r)

    def rhs(tau, y, vn, dn):
        q, qd = y[:n], y[n:]
        a = np.interp(tau, t, ag)
        return np.concatenate([qd, Minv @ (-C @ qd - Kf @ q - T.T @ shear(T @ q, vn, dn)) - a])

    steps = int(round((t[-1] - t[0]) / dt))
    every = int(round((t[1] - t[0]) / dt))
    y, vn, dn = np.zeros(2 * n), np.zeros(n), np.zeros(n)
    out = [T @ y[:n]]
    for k in range(steps):
        tau = k * dt
        k1 = rhs(tau, y, vn, dn)
        k2 = rhs(tau + dt / 2, y + dt / 2 * k1, vn, dn)
        k3 = rhs(tau + dt / 2, y + dt / 2 * k2, vn, dn)
        k4 = rhs(tau + dt, y + dt * k3, vn, dn)
        y = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        d = T @ y[:n]
        vn, dn = shear(d, vn, dn), d
        if (k + 1) % every == 0:
            out.append(d)
    return np.array(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scale", type=float, default=1.0)
    args = ap.parse_args()
    rec = records.bundled("el-centro").scaled(args.scale)
    t, ag = np.asarray(rec.t), np.asarray(rec.acc)
    keep = t <= T_END + 1e-9
    t, ag = t[keep], ag[keep]
    s = presets.six_story_yielding(dampers=())
    n = s.n_dof
    stories_ref = [ref.bilinear(x.k0, x.fy, x.b) for x in s.stories]
    tic = time.perf_counter()
    R = ref.respond(s.M, s.C, s.K, np.zeros((n, 0)), s.L_s, t, ag, stories_ref)
    print(f"reference (scipy DOP853 + events): {time.perf_counter() - tic:.1f} s, "
          f"{R['events']} events")
    d_ref = R["q"] @ s.drift_matrix.T
    scale = np.max(np.abs(d_ref))
    rec_dt = t[1] - t[0]

    print(f"\n1. Convergence, max |drift error| / max |drift| (El Centro x {args.scale}, "
          f"{T_END:.0f} s)")
    print(f"{'dt (s)':>8} {'events (mrctl)':>15} {'return map / step':>18}")
    e_ev, e_rm = [], []
    for dt in STEPS:
        r = s.respond((t, ag), dt=dt, decimate=int(round(rec_dt / dt)))
        e_ev.append(np.max(np.abs(r.drift - d_ref)) / scale)
        e_rm.append(np.max(np.abs(committed_return_map(s, t, ag, dt) - d_ref)) / scale)
        print(f"{dt:8.1e} {e_ev[-1]:15.2e} {e_rm[-1]:18.2e}")
    print(f"peak ductility: {np.round(r.ductility, 2)}")
    for name, e in (("events", e_ev), ("return map / step", e_rm)):
        orders = np.log2(np.array(e[:-1]) / np.array(e[1:]))
        print(f"observed order, {name}: {np.round(orders, 2)}")

    print("\n2. Against OpenSees (zeroLength + Steel01, Newmark, Newton), dt = 5e-4 s,")
    print("   the same stories with Rayleigh damping (2 % in modes 1 and 3; OpenSees has no")
    print("   modal damping matrix for a transient analysis)")
    try:
        import opensees_shear as osh
    except ImportError:
        print("openseespy not installed: skipped")
        return
    ray = Rayleigh(ratios=0.02, modes=(1, 3))
    k = [float(np.diag(s.K)[-1])] * n
    sr = shear_building(np.diag(s.M), k, damping=ray, stories=s.stories)
    alpha, beta = ray.coefficients(sr.M, sr.K)
    d0 = ref.respond(sr.M, sr.C, sr.K, np.zeros((n, 0)), sr.L_s, t, ag, stories_ref)["q"]
    d0 = d0 @ sr.drift_matrix.T
    dt = 5e-4
    every = int(round(rec_dt / dt))
    tic = time.perf_counter()
    d_os = osh.run(np.diag(sr.M), k, stories_ref, t, ag, dt, rayleigh=(alpha, beta))[::every]
    w_os = time.perf_counter() - tic
    best = np.inf
    for _ in range(5):
        tic = time.perf_counter()
        r0 = sr.respond((t, ag), dt=dt, decimate=every)
        best = min(best, time.perf_counter() - tic)
    steps = int(round(T_END / dt))
    sc0 = np.max(np.abs(d0))
    print(f"{'':10} {'ns/step':>10} {'error vs reference':>20}")
    print(f"{'mrctl':10} {1e9 * best / steps:10.0f} {np.max(np.abs(r0.drift - d0)) / sc0:20.2e}")
    print(f"{'OpenSees':10} {1e9 * w_os / steps:10.0f} {np.max(np.abs(d_os - d0)) / sc0:20.2e}")
    print(f"ratio OpenSees / mrctl (wall time): {w_os / best:.1f}")
    closed_loop()


def closed_loop(repeat: int = 3) -> None:
    from mrctl import simulate
    from mrctl.dampers import presets as damper_presets

    rec = records.bundled("el-centro").scaled(0.4)
    dampers = [damper_presets.six_story_damper()] * 2
    kw = dict(dt=2.5e-4, substeps=4, with_uncontrolled=False, decimate=0)
    print("\n3. Closed loop, 6-story with two dampers, passive-on, El Centro x 0.4, "
          "RK4 2.5e-4 s x 4 substeps")
    print(f"{'structure':>22} {'ns/step':>10} {'ratio':>8} {'max mu':>8} {'events':>8}")
    base = None
    for label, s in (("linear", presets.six_story()),
                     ("bilinear stories", presets.six_story_yielding()),
                     ("Bouc-Wen stories", presets.six_story_yielding(model="bouc-wen"))):
        best = np.inf
        for _ in range(repeat):
            r = simulate(s, dampers, "passive-on", rec, **kw)
            best = min(best, r.wall_s)
        per = 1e9 * best / r.steps
        base = base or per
        mu = np.max(r.peaks["ductility"]) if "ductility" in r.peaks else float("nan")
        print(f"{label:>22} {per:10.0f} {per / base:8.2f} {mu:8.2f} "
              f"{r.extra.get('events', 0):>8}")


if __name__ == "__main__":
    import sys as _sys
    from pathlib import Path as _Path

    _sys.path.insert(0, str(_Path(__file__).resolve().parent))
    from docs_fragment import documented  # --docs: the page of docs/benchmarks

    documented(main, "bench_yielding",
               "Yielding stories: the bilinear kinks, and mrctl against OpenSees")
