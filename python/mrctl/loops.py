"""Damper loops study: hysteresis loops of every preset and Table 3.1-style norms.

For each damper preset (``mrctl.dampers.presets.PRESETS``) this simulates a steady
sinusoidal test at several command levels and draws its force-displacement and
force-velocity loops; for the seed's shear-mode prototype it compares the Bingham,
Bouc-Wen and hyperbolic-tangent fits of chapter 3 by the error norms 3.3-3.7 at the
seed's 4 Hz, 0.8 cm, 3 V test. The seed's experimental record is not available, so
the Bouc-Wen fit (3.1) stands in for the measurement: the norms say how far the
other fits are from it, beside the seed's own Table 3.1 values against experiment.

Run ``mrctl-loops --out DIR`` (or ``python -m mrctl.loops``).
"""

from __future__ import annotations

import argparse
import json
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .dampers import presets
from .metrics import error_norms

__all__ = ["TestCondition", "CONDITIONS", "run_loops", "table_3_1", "main"]


@dataclass(frozen=True)
class TestCondition:
    """A sinusoidal displacement test: frequency (Hz), amplitude (m), command levels."""

    freq: float
    amp: float
    commands: tuple[float, ...]
    method: str = "rk4"
    substeps: int = 1
    dt: float = 1e-4
    cycles: int = 3


#: Test per preset, from the seed's or the source paper's tests where they say one.
CONDITIONS: dict[str, TestCondition] = {
    # 3.2: 4 Hz, 0.80 cm, 0.6-4 V (Figure 3.2).
    "shear-mode-prototype-bouc-wen": TestCondition(4.0, 0.008, (0.6, 1.0, 2.0, 3.0, 4.0)),
    "bingham-prototype-3v": TestCondition(4.0, 0.008, (3.0,)),
    "gavin-prototype": TestCondition(4.0, 0.008, (0.6, 1.0, 2.0, 3.0, 4.0), method="rosenbrock"),
    # 4.3.6: 5 Hz, 0.254 cm, 0-5 V (Figure 4.11).
    "rd1005": TestCondition(5.0, 0.00254, (0.0, 1.0, 2.5, 5.0)),
    # 4.2 and 4.1: building dampers at a structural frequency and drift.
    "six-story": TestCondition(1.3, 0.005, (0.0, 0.5, 1.0, 2.0)),
    "base-isolated": TestCondition(0.5, 0.1, (0.0, 1.0, 2.0, 5.0)),
    # Spencer et al. (1997): 2.5 Hz, 1.5 cm, 0-2.25 V.
    # (z' reaches rates near 2e4 1/s: 8 RK4 substeps per 1e-4 s sample.)
    "spencer1997": TestCondition(2.5, 0.015, (0.0, 0.75, 1.5, 2.25), substeps=8),
    # RD-1097 of the suspension rig: 1.6 Hz (rig resonance), currents 0-1 A.
    "rd1097": TestCondition(1.6, 0.01, (0.0, 0.25, 0.5, 1.0)),
}
DEFAULT_CONDITION = TestCondition(2.0, 0.01, (0.0, 1.0, 2.0))

#: Seed Table 3.1 (4 Hz, 3 V, against the experiment; cm-based units).
SEED_TABLE_3_1 = {
    "Bingham": {"E_t": 0.4734, "E_x": 0.3052, "E_xdot": 5.6954},
    "Bouc-Wen": {"E_t": 0.0586, "E_x": 0.1205, "E_xdot": 1.1656},
    "Hyperbolic Tangent": {"E_t": 0.0620, "E_x": 0.1166, "E_xdot": 1.1785},
    "Neural Network": {"E_t": 0.0188, "E_x": 0.0508, "E_xdot": 0.2232},
}


def _sine(cond: TestCondition):
    w = 2 * np.pi * cond.freq
    t = np.arange(0.0, cond.cycles / cond.freq + 0.5 * cond.dt, cond.dt)
    return t, cond.amp * np.sin(w * t), cond.amp * w * np.cos(w * t)


def _last_cycle(t: np.ndarray, freq: float) -> np.ndarray:
    return t >= t[-1] - 1.0 / freq - 1e-12


def run_loops(out: Path) -> list[dict]:
    """Simulate every preset on its test and write ``loops_<preset>.png``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = []
    for name, factory in presets.PRESETS.items():
        model = factory()
        cond = CONDITIONS.get(name, DEFAULT_CONDITION)
        t, x, xdot = _sine(cond)
        keep = _last_cycle(t, cond.freq)
        unit = "A" if model.command == "current" else "V"
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
        peaks = []
        t0 = time.perf_counter()
        for v in cond.commands:
            f = model.simulate(t, x, xdot, v, method=cond.method, substeps=cond.substeps)
            peaks.append(float(np.max(np.abs(f[keep]))))
            label = f"{v:g} {unit}"
            ax1.plot(1e3 * x[keep], f[keep], label=label)
            ax2.plot(1e3 * xdot[keep], f[keep], label=label)
        wall = time.perf_counter() - t0
        ax1.set_xlabel("displacement x (mm)")
        ax2.set_xlabel("velocity xdot (mm/s)")
        for ax in (ax1, ax2):
            ax.set_ylabel("force f (N)")
            ax.grid(True, alpha=0.3)
        ax2.legend(title="command", fontsize=8)
        fig.suptitle(f"{name} ({type(model).__name__}): {cond.freq:g} Hz, "
                     f"{1e3 * cond.amp:g} mm, method {cond.method}")
        fig.tight_layout()
        png = out / f"loops_{name}.png"
        fig.savefig(png, dpi=110)
        plt.close(fig)
        rows.append({"preset": name, "model": type(model).__name__, "png": png.name,
                     "commands": list(cond.commands), "command_unit": unit,
                     "peak_force_N": peaks, "wall_s": wall})
    return rows


def table_3_1() -> dict[str, dict[str, float]]:
    """Norms 3.3-3.7 of the prototype's fits against its Bouc-Wen fit (4 Hz, 0.8 cm, 3 V)."""
    cond = CONDITIONS["shear-mode-prototype-bouc-wen"]
    t, x, xdot = _sine(cond)
    keep = _last_cycle(t, cond.freq)
    reference = presets.get("shear-mode-prototype-bouc-wen").simulate(t, x, xdot, 3.0)
    table = {}
    for label, name in (("Bingham", "bingham-prototype-3v"),
                        ("Hyperbolic Tangent", "gavin-prototype")):
        if name not in presets.PRESETS:
            continue
        c = CONDITIONS[name]
        f = presets.get(name).simulate(t, x, xdot, 3.0, method=c.method, substeps=c.substeps)
        # Norms in the seed's units (cm, s), so they compare with Table 3.1.
        n = error_norms(t[keep], reference[keep], f[keep], 100 * x[keep], 100 * xdot[keep])
        table[label] = n.as_dict()
    return table


def _markdown(rows: list[dict], table: dict) -> str:
    lines = ["# Damper loops", "", "| preset | model | commands | peak force (N) | png |",
             "|---|---|---|---|---|"]
    for r in rows:
        cmds = ", ".join(f"{c:g}" for c in r["commands"]) + " " + r["command_unit"]
        peaks = ", ".join(f"{p:.4g}" for p in r["peak_force_N"])
        lines.append(f"| {r['preset']} | {r['model']} | {cmds} | {peaks} | {r['png']} |")
    lines += ["", "# Table 3.1: error norms at 4 Hz, 0.8 cm, 3 V (cm, s units)", "",
              "Ours: each fit against the Bouc-Wen fit (3.1), which stands in for the "
              "seed's measurement. Seed: each fit against the measurement.", "",
              "| model | E_t | E_x | E_xdot | seed E_t | seed E_x | seed E_xdot |",
              "|---|---|---|---|---|---|---|"]
    for label, seed in SEED_TABLE_3_1.items():
        ours = table.get(label)
        cells = ([f"{ours[k]:.4f}" for k in ("E_t", "E_x", "E_xdot")] if ours
                 else (["0 (reference)"] * 3 if label == "Bouc-Wen" else ["-"] * 3))
        lines.append(f"| {label} | " + " | ".join(cells) + " | "
                     + " | ".join(f"{seed[k]:.4f}" for k in ("E_t", "E_x", "E_xdot")) + " |")
    return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    """Command-line entry point: ``mrctl-loops [--out DIR]``."""
    parser = argparse.ArgumentParser(prog="mrctl-loops", description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=Path("out/loops"),
                        help="output folder (created if missing; default out/loops)")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    rows = run_loops(args.out)
    table = table_3_1()
    md = _markdown(rows, table)
    (args.out / "loops.md").write_text(md)
    (args.out / "loops.json").write_text(json.dumps({"presets": rows, "table_3_1": table,
                                                      "seed_table_3_1": SEED_TABLE_3_1},
                                                     indent=2))
    print(md)
    print(f"wrote {len(rows)} loop figures, loops.md and loops.json to {args.out} "
          f"in {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
