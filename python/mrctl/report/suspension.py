"""Report section of Figs. 5.12-5.14: the semiactive suspension rig (4.36-4.54) driven
by the eccentric wheel, upper-lever response without control (0 A) and with the
backstepping law ``suspension-backstepping`` (5.55-5.62), under the 0.75-2 Hz chirp,
at the 1.6 Hz resonance and under a frequency step (`mrctl.suspension`)."""

from __future__ import annotations

import time

import numpy as np

from . import figures
from .registry import Block, Context, Image, Table, Text, register

__all__ = ["DT", "DURATION", "tests"]

#: Sample interval and RK4 step of the rig runs (s) and their duration (s).
DT, DURATION = 1e-3, 20.0

#: Window of each test over which peaks and RMS are taken (s): the whole chirp, the
#: resonance's steady state, the 1.6 Hz part of the step after its transient.
_WINDOWS = {"chirp 0.75-2 Hz (Fig. 5.12)": (0.0, 20.0),
            "resonance 1.6 Hz (Fig. 5.13)": (8.0, 20.0),
            "frequency step 1.6 -> 0.1 Hz at 10 s (Fig. 5.14)": (5.0, 10.0)}


def tests(t: np.ndarray) -> dict[str, np.ndarray]:
    """Wheel speed (rad/s) of the three tests on the time grid ``t``."""
    from ..suspension import chirp_speed

    return {"chirp 0.75-2 Hz (Fig. 5.12)": chirp_speed(t, 0.75, 2.0),
            "resonance 1.6 Hz (Fig. 5.13)": np.full(t.size, 2 * np.pi * 1.6),
            "frequency step 1.6 -> 0.1 Hz at 10 s (Fig. 5.14)":
                2 * np.pi * np.where(t < 10.0, 1.6, 0.1)}


@register("susp", "Suspension responses (Figs. 5.12-5.14)", order=95)
def _suspension(ctx: Context) -> list[Block]:
    from ..suspension import SuspensionBackstepping, preset

    rig = preset()
    a_eq = rig.equilibrium()[1]
    t = np.arange(0.0, DURATION + DT / 2, DT)
    runs: dict[str, dict[str, dict]] = {}
    rows = []
    for test, w in tests(t).items():
        t0 = time.perf_counter()
        ctl = SuspensionBackstepping()
        runs[test] = {"without control (0 A)": rig.simulate_wheel(t, w, 0.0),
                      "backstepping (5.60)": rig.simulate_wheel(t, w, controller=ctl)}
        ctx.log.append({"case": "suspension rig (mrctl.suspension.preset)",
                        "controller": "0 A, suspension-backstepping", "record": test,
                        "scale": 1.0, "dt": DT, "steps": 2 * (t.size - 1),
                        "wall_s": time.perf_counter() - t0})
        lo, hi = _WINDOWS[test]
        sel = (t >= lo) & (t <= hi)
        off, on = runs[test].values()
        pk = [np.degrees(np.max(np.abs(r["alpha_2"][sel] - a_eq))) for r in (off, on)]
        rms = [np.degrees(np.sqrt(np.mean(r["omega_2"][sel] ** 2))) for r in (off, on)]
        rows.append([test, f"{lo:g}-{hi:g}", f"{pk[0]:.3f}", f"{pk[1]:.3f}",
                     f"{100 * (1 - pk[1] / pk[0]):.1f}", f"{rms[0]:.2f}", f"{rms[1]:.2f}",
                     f"{100 * (1 - rms[1] / rms[0]):.1f}",
                     f"{np.max(np.abs(on['f_mr'][sel])):.1f}", f"{np.max(on['i'][sel]):.2f}"])
    img = ctx.figure(figures.suspension_response(
        runs, a_eq, "Suspension rig: upper lever without and with backstepping"),
        "suspension_responses")
    return [
        Text("The INTECO rig (4.36-4.51, docs/seed-readings.md #7) with the RD-1097-01 "
             "(4.52-4.54, #8), eccentricity 2 mm, from the static equilibrium (alpha_2eq = "
             f"{a_eq:.3f} rad; seed 0.55 rad); RK4 at {DT:g} s, {DURATION:g} s per test. "
             "Without control the current is 0 A; with control, backstepping 5.60 (h_1 = 1, "
             "h_2 = 20 1/s: the seed gives no gains) with its current from inverting "
             "4.52-4.54, clipped to [0, 1 A]. The rig's masses, inertias and spring are "
             "assumed (the seed gives none, `mrctl.suspension.rig`), so the seed's plots "
             "are matched in shape, not in value; the seed prints no peaks."),
        Image(img, "Upper-lever angle and damper current (Figs. 5.12-5.14)"),
        Table(["test", "window (s)", "peak |alpha_2 - eq| 0 A (deg)",
               "peak with control (deg)", "reduction (%)", "RMS omega_2 0 A (deg/s)",
               "RMS with control (deg/s)", "reduction (%)", "peak f_mr with control (N)",
               "peak current (A)"], rows,
              caption="Peaks and RMS over each test's window; reduction 100 (1 - "
                      "controlled / 0 A) %"),
    ]
