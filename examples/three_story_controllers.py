"""Every registered controller on the seed's 3-story RTHT building under El Centro, Loma
Prieta and Northridge x 0.4 (full records): J1..J6 (Table 5.1) with the seed's
directions checked (J1, J2 < 1; J3 below the uncontrolled peak; J5 within the damper's
capacity), as a printed table.

    python examples/three_story_controllers.py [--scale 0.4] [--duration 0]

RD-1005 Bouc-Wen damper (4.20-4.22), S_L = 7.25, S_F = 60, ideal actuator, RK4 at
5e-4 s; each controller designed by `mrctl.controllers.make` with its defaults
(``modified-clipped-optimal`` gets ``s_f = 60`` so its ``f_max`` is the capacity as
applied to the building). The capacity bound of J5: the damper at ``V_max`` over the
run's own peak first-story drift and velocity,
``S_F [(c_a + c_b V)|x'| + (k_a + k_b V)|x| + (alpha_a + alpha_b V) z_ss] / W``.
Controllers that cannot run on this building are skipped with the reason.
"""

from __future__ import annotations

import argparse

import mrctl
from mrctl import controllers, records, structures
from mrctl.dampers import presets
from mrctl.exceptions import MrctlError

RTHT = dict(s_l=7.25, s_f=60.0)
V_MAX = 5.0
RECORDS = ("el-centro", "loma-prieta", "northridge")
OPTIONS = {"modified-clipped-optimal": {"s_f": RTHT["s_f"]}}


def capacity_index(result, damper, weight: float) -> float:
    p = damper.params
    x, xd = result.peaks["drift"][0] / RTHT["s_l"], result.peaks["qd"][0] / RTHT["s_l"]
    z = (p["kappa"] / (p["phi"] + p["beta"])) ** (1.0 / p["n"])
    f = ((p["c_a"] + p["c_b"] * V_MAX) * xd + (p["k_a"] + p["k_b"] * V_MAX) * x
         + (p["alpha_a"] + p["alpha_b"] * V_MAX) * z)
    return RTHT["s_f"] * f / weight


def first(rec: records.Record, duration: float) -> records.Record:
    """The first ``duration`` seconds of ``rec`` (all of it for 0)."""
    if not duration:
        return rec
    n = min(rec.npts, int(round(duration / rec.dt)) + 1)
    return records.Record(rec.acc[:n], t=rec.t[:n], units="m/s2", name=rec.name,
                          provenance=f"{rec.provenance}\nfirst {duration:g} s")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scale", type=float, default=0.4)
    ap.add_argument("--duration", type=float, default=0.0,
                    help="first seconds of each record (0: the whole record)")
    args = ap.parse_args()
    b, d = structures.presets.three_story(), [presets.rd1005()]
    print(f"3-story RTHT building, records x {args.scale}, RK4 at 5e-4 s; J3 in cm, J4 in "
          "m/s^2, J6 in N; 'ok' when J1, J2 < 1, J3 < uncontrolled, J5 <= capacity")
    head = (f"{'record':12s} {'controller':26s} " + " ".join(f"{j:>8s}" for j in
                                                              ("J1", "J2", "J3", "J4", "J5",
                                                               "J6", "cap J5"))
            + "  checks")
    print(head)
    print("-" * len(head))
    skipped = {}
    for rec_name in RECORDS:
        rec = first(records.bundled(rec_name).scaled(args.scale), args.duration)
        unc = mrctl.simulate(b, d, "uncontrolled", rec, **RTHT)
        for name in controllers.names():
            if name == "uncontrolled" or name in skipped:
                continue
            try:
                c = controllers.make(name, b, d, v_max=V_MAX, **OPTIONS.get(name, {}))
                r = mrctl.simulate(b, d, c, rec, v_max=V_MAX, **RTHT)
            except (MrctlError, NotImplementedError) as e:
                skipped[name] = f"{type(e).__name__}: {e}"
                continue
            J = r.indices
            cap = capacity_index(r, d[0], b.weight)
            ok = (J["J1"] < 1 and J["J2"] < 1 and J["J3"] < unc.indices["J3"]
                  and J["J5"] <= cap)
            print(f"{rec_name:12s} {name:26s} {J['J1']:8.3f} {J['J2']:8.3f} "
                  f"{100 * J['J3']:8.3f} {J['J4']:8.3f} {J['J5']:8.4f} {J['J6']:8.2f} "
                  f"{cap:8.4f}  {'ok' if ok else 'NOT MET'}")
        print(f"{rec_name:12s} {'(uncontrolled J3, J4)':26s} {'':8s} {'':8s} "
              f"{100 * unc.indices['J3']:8.3f} {unc.indices['J4']:8.3f}")
    for name, why in skipped.items():
        print(f"skipped {name}: {why}")


if __name__ == "__main__":
    main()
