"""Time one Bouc-Wen fit on one utfsm test: Rust-backed objective against pure scipy.

Both sides run the same `scipy.optimize.least_squares` (trf, bounds, forward-difference
Jacobian) from the same start in the same normalized coordinates (kappa = 1: F_h,
rho, sigma, n, c, k; tests/reference/identify_bouc_wen.py), on the first ``--window``
seconds of ``25mm0x5Hz1A.txt`` (200 Hz), with at most ``--max-nfev`` iterations. The
Rust side simulates with mrctl's Dormand-Prince (``BoucWen.simulate``), the scipy
side with ``solve_ivp`` (RK45), both at rtol 1e-8. Prints wall times, evaluations,
final E_t and the ratio of the times; also the full-test `mrctl.identify` fit time.

Run: ``python benches/bench_identify.py`` (``--window 4 --max-nfev 20`` by default).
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
from scipy.optimize import least_squares

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from reference import identify_bouc_wen as ref  # noqa: E402

from mrctl.dampers import BoucWen  # noqa: E402
from mrctl.identify import data as idd  # noqa: E402
from mrctl.identify.fit import fit  # noqa: E402

TEST = (Path(os.environ.get("MRCTL_DATA", ROOT.parent / "shared" / "data"))
        / "mr_damper" / "utfsm2022_sinusoidal" / "25mm0x5Hz1A.txt")
NAMES = ("Fh", "rho", "sigma", "n", "c", "k")


def _coords(theta):
    return dict(zip(NAMES, [np.exp(theta[0]), np.exp(theta[1]), np.exp(theta[2]), theta[3],
                            theta[4], theta[5]]))


def _rust_force(c, d):
    p = ref.physical(c)
    m = BoucWen(alpha_a=p["alpha"], alpha_b=0.0, c_a=p["c"], c_b=0.0, k_a=p["k"], k_b=0.0,
                x0=0.0, phi=p["phi"], beta=p["beta"], kappa=1.0, n=p["n"])
    return m.simulate(d.t, d.x, d.xdot, 0.0, method="dopri5", rtol=1e-8, atol=1e-12)


def _scipy_force(c, d):
    return ref.force(ref.physical(c), d.t, d.x, d.xdot, rtol=1e-8, atol=1e-12)


def run_fit(force, d, theta0, lo, hi, max_nfev):
    scale = 1.0 / (np.std(d.f) * np.sqrt(d.n))
    calls = [0]

    def resid(theta):
        calls[0] += 1
        return (force(_coords(theta), d) - d.f) * scale

    t0 = time.perf_counter()
    r = least_squares(resid, theta0, bounds=(lo, hi), method="trf", max_nfev=max_nfev,
                      diff_step=1e-6)
    wall = time.perf_counter() - t0
    return wall, calls[0], r


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--window", type=float, default=4.0, help="seconds of the test")
    ap.add_argument("--max-nfev", type=int, default=20)
    a = ap.parse_args(argv)
    full = idd.load_utfsm(TEST)
    d = full.window(0.0, a.window)
    F, X, V = np.max(np.abs(d.f)), np.max(np.abs(d.x)), np.max(np.abs(d.xdot))
    theta0 = np.array([np.log(0.3 * F), np.log(30 / X), np.log(0.6), 1.5, 0.5 * F / V, 0.0])
    lo = np.array([np.log(1e-3 * F), np.log(2 / X), np.log(0.1), 1.0, 0.0, 0.0])
    hi = np.array([np.log(10 * F), np.log(2000 / X), np.log(100.0), 4.0, 5 * F / V, 5 * F / X])
    out, per = {}, {}
    for name, force in (("rust", _rust_force), ("scipy", _scipy_force)):
        wall, calls, r = run_fit(force, d, theta0, lo, hi, a.max_nfev)
        e_t = ref.e_t(d.t, d.f, force(_coords(r.x), d))
        out[name] = wall
        per[name] = wall / calls
        print(f"{name:>5}: {wall:8.3f} s, {calls:4d} simulations "
              f"({1e3 * wall / calls:8.3f} ms each), E_t = {e_t:.4f}, status {r.status}")
    print(f"ratio scipy / rust: {out['scipy'] / out['rust']:.1f}x per fit, "
          f"{per['scipy'] / per['rust']:.0f}x per simulation (Bouc-Wen fit, {d.n} samples, "
          "same least_squares; the two runs may take different paths)")
    t0 = time.perf_counter()
    r = fit("bouc-wen", full, starts=2)
    print(f"mrctl.identify fit of the full test ({full.n} samples, 2 starts): "
          f"{time.perf_counter() - t0:.2f} s, {r.nfev} simulations, E_t = {r.E_t:.4f}")


if __name__ == "__main__":
    import sys as _sys
    from pathlib import Path as _Path

    _sys.path.insert(0, str(_Path(__file__).resolve().parent))
    from docs_fragment import documented  # --docs: the page of docs/benchmarks

    documented(main, "bench_identify",
               "Time one Bouc-Wen fit on one utfsm test: Rust-backed objective against pure scipy")
