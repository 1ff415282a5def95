"""Time QFT bound computation per frequency against a brute-force gain x phase grid.

For the 3-story plant 6.26 (25 plants), the 3-story plant 6.35 (50) and the 6-story
plant 6.14 (90), at each design frequency: `mrctl.qft.bounds` (closed form, 1-deg
phase grid, 361 phases) for W_s1 and W_s3, against a brute-force evaluation of the
closed-loop magnitude of every template point on the same phases and a 0.01 dB gain
grid from -40 to 60 dB (10 001 gains), which resolves the bound to 0.01 dB. Prints ms
per frequency and the ratio. Not a test: nothing here asserts a time.

Run: ``python benches/bench_qft.py``.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import time

import numpy as np

from mrctl import qft
from mrctl.qft import presets

GAINS = np.arange(-40.0, 60.0 + 1e-9, 0.01)
PHASES = qft.default_phases(1.0)


def brute(t, kind, W):
    k = 10 ** (GAINS / 20)
    ok = np.empty((PHASES.size, GAINS.size), bool)
    for j, ph in enumerate(PHASES):
        L = (k * np.exp(1j * np.radians(ph)))[:, None] * t.relative[None, :]
        num = L if kind == "stability" else t.points[None, :]
        ok[j] = np.all(np.abs(num) <= W * np.abs(1 + L), axis=1)
    return ok


def main() -> None:
    cases = [("three-story P1 (6.26)", qft.plants.three_story_clipped(), presets.THREE_STORY_HZ,
              [("stability", 2.0), ("input", 2e-7)]),
             ("three-story P2 (6.35)", qft.plants.three_story_model(), presets.THREE_STORY_HZ,
              [("stability", 2.0), ("input", 3e-6)]),
             ("six-story P1 (6.14)", qft.plants.six_story(1), presets.SIX_STORY_HZ[:3],
              [("stability", 1.2), ("input", 3.4e-8)])]
    print(f"{'plant':24s} {'n':>3s} {'spec':>9s} {'bounds ms':>10s} {'brute ms':>10s} "
          f"{'ratio':>7s}")
    for name, plant, hz, specs in cases:
        tpl = qft.templates(plant, 2 * np.pi * np.array(hz))
        for kind, W in specs:
            tb = tf = 0.0
            for t in tpl:
                t0 = time.perf_counter()
                qft.bounds(t, spec=kind, W=W, phases_deg=PHASES)
                t1 = time.perf_counter()
                brute(t, kind, W)
                t2 = time.perf_counter()
                tb, tf = tb + (t1 - t0), tf + (t2 - t1)
            n = len(tpl)
            print(f"{name:24s} {len(plant):3d} {kind:>9s} {1e3 * tb / n:10.1f} "
                  f"{1e3 * tf / n:10.1f} "
                  f"{tf / tb:7.0f}x")


if __name__ == "__main__":
    import sys as _sys
    from pathlib import Path as _Path

    _sys.path.insert(0, str(_Path(__file__).resolve().parent))
    from docs_fragment import documented  # --docs: the page of docs/benchmarks

    documented(main, "bench_qft",
               "Time QFT bound computation per frequency against a brute-force gain x phase grid")
