"""Jansen & Dyke's (2000) comparison of semiactive laws for MR dampers, on the seed's
buildings: every semiactive law of the package, passive-off and passive-on, and the
ideal active LQG, with J1..J6 on El Centro, Loma Prieta and Northridge, as a table.

    python examples/jansen_dyke_comparison.py [--building three|six] [--scale 0.4]
                                              [--duration 0]

Jansen, L.M. & Dyke, S.J. (2000), "Semiactive control strategies for MR dampers:
comparative study", J. Eng. Mech. 126(8): 795-803, compare, in this order: passive-off,
passive-on, Lyapunov, decentralized bang-bang, maximum energy dissipation,
clipped-optimal and modulated homogeneous friction, beside the ideal active LQG
controller they are measured against. This script keeps that order, then adds the
package's other semiactive laws (sliding mode, backstepping, QFT, H2/Hinf, the
modified clipped-optimal, the estimator-fed Lyapunov law). It is the same comparison,
not their numbers: the building, the damper, the records and the indices are the
seed's (J1..J6 of Table 5.1), and every law runs with its `mrctl.controllers.make`
defaults (Jansen & Dyke's two weightings "A" and "B" of the Lyapunov and
clipped-optimal laws are not reproduced: one default each).

Buildings: ``three``, the seed's 3-story RTHT building with the RD-1005 damper
(4.20-4.22; S_L = 7.25, S_F = 60); ``six``, the 6-story building with its two dampers
(4.12-4.14). The ideal active LQG commands an ideal force actuator
(`mrctl.devices.IdealActuator`, no force limit) in each damper's place at full scale
(S_L = S_F = 1, since its force is designed in the building's own units), with
clipped-optimal's regulator and Kalman filter (the commanded forces as the filter's
input). J6 is the RMS physical device force (the MR damper's laboratory force before
S_F on the RTHT building, the actuator's full-scale force), so compare J5 (the peak
force applied, over the weight) between the two. RK4 at 5e-4 s, V_max = 5 V.
Controllers that cannot run on the building are listed as skipped with the reason.
"""

from __future__ import annotations

import argparse

import mrctl
from mrctl import controllers, records, structures
from mrctl.dampers import presets
from mrctl.devices import IdealActuator
from mrctl.exceptions import MrctlError

V_MAX = 5.0
DT = 5e-4
RECORDS = ("el-centro", "loma-prieta", "northridge")

#: Jansen & Dyke's order (their Table 2), then the package's other semiactive laws.
JANSEN_DYKE = ("passive-off", "passive-on", "lyapunov", "bang-bang",
               "maximum-energy-dissipation", "clipped-optimal",
               "modulated-homogeneous-friction")
OTHERS = ("modified-clipped-optimal", "sliding-mode", "clipped-backstepping",
          "model-backstepping", "adaptive-backstepping", "qft-clipped", "qft-model",
          "h2hinf-clipped", "h2hinf-model", "estimated")
ACTIVE = "lqg-active"
#: Design options: the decentralized bang-bang with McClamroch & Gavin's absolute
#: kinetic energy, so that it differs from maximum energy dissipation (the relative
#: energy; with ``energy="relative"`` the two laws are the same law).
OPTIONS = {"bang-bang": {"energy": "absolute"}}
#: Laws of the registry that are not building laws here.
NOT_HERE = {"uncontrolled", "suspension-backstepping", "skyhook", "groundhook", ACTIVE}


def building(name: str):
    """``(structure, dampers, settings, options)`` of the building ``name``."""
    if name == "three":
        rtht = dict(s_l=7.25, s_f=60.0)
        return (structures.presets.three_story(), [presets.rd1005()], rtht,
                {**OPTIONS, "modified-clipped-optimal": {"s_f": rtht["s_f"]}})
    b = structures.presets.six_story()
    # The stiff Bouc-Wen z of the 6-story dampers: 2.5e-4 s steps of 4 RK4 substeps, as
    # the shipped 6-story cases (mrctl/cases/data/six-story-*.toml).
    return (b, [presets.six_story_damper() for _ in range(b.n_dampers)],
            dict(dt=2.5e-4, substeps=4), OPTIONS)


def first(rec: records.Record, duration: float) -> records.Record:
    """The first ``duration`` seconds of ``rec`` (all of it for 0)."""
    if not duration:
        return rec
    n = min(rec.npts, int(round(duration / rec.dt)) + 1)
    return records.Record(rec.acc[:n], t=rec.t[:n], units="m/s2", name=rec.name,
                          provenance=f"{rec.provenance}\nfirst {duration:g} s")


def laws() -> list[str]:
    """The semiactive laws in the comparison's order, then any other registered law."""
    rest = [n for n in controllers.names()
            if n not in NOT_HERE and n not in JANSEN_DYKE and n not in OTHERS]
    return [*JANSEN_DYKE, *[n for n in OTHERS if n in controllers.names()], *rest]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--building", choices=("three", "six"), default="three")
    ap.add_argument("--scale", type=float, default=0.4)
    ap.add_argument("--duration", type=float, default=0.0,
                    help="first seconds of each record (0: the whole record)")
    args = ap.parse_args()
    b, d, settings, options = building(args.building)
    settings = {"dt": DT, **settings}
    active = [IdealActuator() for _ in d]
    print(f"{args.building}-story building, records x {args.scale}, RK4 at "
          f"{settings['dt']:g} s ({settings.get('substeps', 1)} substeps), "
          f"V_max = {V_MAX:g} V; J1..J6 of the seed's Table 5.1 (J3 in cm, J4 in m/s^2, "
          "J6 in N)")
    head = f"{'record':12s} {'controller':32s} " + " ".join(
        f"{j:>8s}" for j in ("J1", "J2", "J3", "J4", "J5", "J6"))
    print(head)
    print("-" * len(head))
    skipped: dict[str, str] = {}
    failed: list[str] = []
    for rec_name in RECORDS:
        rec = first(records.bundled(rec_name).scaled(args.scale), args.duration)
        rows = []
        for name in laws():
            if name in skipped:
                continue
            try:
                c = controllers.make(name, b, d, v_max=V_MAX, **options.get(name, {}))
            except MrctlError as e:  # not a law of this building
                skipped[name] = f"{type(e).__name__}: {e}"
                continue
            try:
                r = mrctl.simulate(b, d, c, rec, v_max=V_MAX, **settings)
            except MrctlError as e:  # a run that stops (e.g. diverges) on this record
                failed.append(f"{rec_name} {name}: {type(e).__name__}: {e}")
                continue
            # The registry's name, or the law's own where it says more
            # ("estimated-lyapunov" for "estimated").
            own = getattr(c, "name", "")
            rows.append((own if own.startswith(name + "-") else name, r.indices))
        c = controllers.make(ACTIVE, b, active)
        # At full scale: the integration settings only, no RTHT scales.
        r = mrctl.simulate(b, active, c, rec,
                           **{k: v for k, v in settings.items() if k in ("dt", "substeps")})
        rows.append(("ideal active LQG", r.indices))
        for label, J in rows:
            print(f"{rec_name:12s} {label:32s} {J['J1']:8.3f} {J['J2']:8.3f} "
                  f"{100 * J['J3']:8.3f} {J['J4']:8.3f} {J['J5']:8.4f} {J['J6']:8.1f}")
        print()
    for name, why in skipped.items():
        print(f"skipped {name}: {why}")
    for line in failed:
        print(f"failed {line}")


if __name__ == "__main__":
    main()
