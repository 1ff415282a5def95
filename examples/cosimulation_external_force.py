"""Co-simulation at 1 kHz: the seed's 3-story RTHT building stepped by `mrctl.ClosedLoop`,
its MR damper outside the loop, as in a real-time hybrid test where the damper is a
physical specimen (here a second RD-1005 model, 4.20-4.22, stepped from Python).

Every controller period T = 1 ms the loop gives the external device what it sees (the
piston displacement x_p = x_1 / S_L and velocity) and its command v (a Lyapunov
controller, Jansen & Dyke 2000, reading the measured force); the device is advanced
over the period with its input linear from the last sample (the specimen follows the
actuator), and the force it gives back is held by the loop over the next period
(the explicit, one-step staggered scheme of real-time hybrid testing). The same run with
the damper inside the engine is the monolithic reference: at 1 kHz the two agree to
about a percent of the peaks.

    python examples/cosimulation_external_force.py [--seconds 20]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

import mrctl
from mrctl import ClosedLoop, records, structures
from mrctl.controllers import Lyapunov
from mrctl.dampers import presets
from mrctl.devices import ExternalForce

PERIOD = 1e-3  # s: 1 kHz coupling
S_L, S_F = 7.25, 60.0  # 4.3.4


class Specimen:
    """The external damper: a model advanced over each period from its own state."""

    def __init__(self, damper) -> None:
        self.damper = damper
        self.state = damper.initial_state()
        self.last = None  # (x_p, xdot_p, v) at the last sample

    def force(self, x_p: float, xdot_p: float, v: float) -> float:
        """Advance to the sample with input ``(x_p, xdot_p)`` (linear from the last one,
        the command held) and return the force there (N)."""
        if self.last is None:
            self.last = (x_p, xdot_p, v)
            return self.damper.force(self.state, x_p, xdot_p, v)
        x0, xd0, v0 = self.last
        f, states = self.damper.simulate([0.0, PERIOD], [x0, x_p], [xd0, xdot_p], [v0, v0],
                                         state0=self.state, return_states=True)
        self.state = states[-1]
        self.last = (x_p, xdot_p, v)
        return float(f[-1])


def run(record) -> dict:
    """The co-simulation and the monolithic run under ``record``; peaks and wall times."""
    b = structures.presets.three_story()
    law = Lyapunov(b, period=PERIOD)
    t0 = time.perf_counter()
    mono = mrctl.simulate(b, [presets.rd1005()], law, record, s_l=S_L, s_f=S_F,
                          with_uncontrolled=False)
    t_mono = time.perf_counter() - t0
    t0 = time.perf_counter()
    cl = ClosedLoop(b, [ExternalForce()], law, excitation=record, s_l=S_L, s_f=S_F)
    specimen = Specimen(presets.rd1005())
    out = cl.outputs
    periods = 0
    while cl.steps + cl.steps_per_period <= mono.steps:
        f = specimen.force(out.x_p[0], out.xdot_p[0], out.v[0])
        out = cl.step(force=[f])
        periods += 1
    t_co = time.perf_counter() - t0
    co = cl.result()
    return {"mono": mono, "co": co, "periods": periods, "wall_mono_s": t_mono,
            "wall_co_s": t_co,
            "drift_error": float(np.max(np.abs(co.peaks["drift"] - mono.peaks["drift"][:]))
                                 / np.max(mono.peaks["drift"])),
            "force_error": float(abs(co.peaks["force"][0] - mono.peaks["force"][0])
                                 / mono.peaks["force"][0])}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=20.0, help="of El Centro x 0.4")
    args = ap.parse_args()
    rec = records.bundled("el-centro").scaled(0.4)
    n = min(rec.npts, int(round(args.seconds / rec.dt)) + 1)
    rec = records.Record(rec.acc[:n], dt=rec.dt, units="m/s2", name=rec.name)
    r = run(rec)
    mono, co = r["mono"], r["co"]
    print(f"3-story RTHT building, RD-1005 outside the loop, Lyapunov control at "
          f"{1 / PERIOD:g} Hz, El Centro x 0.4, first {rec.t[-1]:.1f} s")
    print(f"{'':22s}{'monolithic':>12s}{'co-simulated':>14s}")
    for i in range(3):
        print(f"peak drift, floor {i + 1} (cm){100 * mono.peaks['drift'][i]:9.3f}"
              f"{100 * co.peaks['drift'][i]:14.3f}")
    print(f"peak damper force (kN) {mono.peaks['force'][0] / 1e3:9.3f}"
          f"{co.peaks['force'][0] / 1e3:14.3f}")
    print(f"J3 (cm), J5            {100 * mono.indices['J3']:9.3f}"
          f"{100 * co.indices['J3']:14.3f}   {mono.indices['J5']:.4f} / {co.indices['J5']:.4f}")
    print(f"largest peak-drift difference {100 * r['drift_error']:.2f} %, peak force "
          f"{100 * r['force_error']:.2f} %; {r['periods']} periods in {r['wall_co_s']:.1f} s "
          f"({1e6 * r['wall_co_s'] / r['periods']:.0f} us per period, the specimen's Python "
          f"included; monolithic {r['wall_mono_s']:.2f} s)")


if __name__ == "__main__":
    main()
