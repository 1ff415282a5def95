"""Table 5.2 of the seed beside this simulation: clipped and model-based backstepping
(5.42 with 5.48 / 5.49) on the 3-story RTHT building with the RD-1005 (S_L = 7.25,
S_F = 60, ideal actuator, RK4 at 5e-4 s, h1 = 1e-3, h2 = 1e-6), El Centro, Loma Prieta and
Northridge at 0.4.

    python examples/backstepping_table52.py

J1, J2 normalized by the uncontrolled building; J3 peak first-floor drift (cm); J4 peak
first-floor absolute acceleration (m/s^2); J5 peak applied damper force / W; J6 RMS of
the physical damper force (N, docs/seed-readings.md #13). The seed's values come from a hybrid test
with the real damper: the same order of magnitude is expected, not the same digits.
"""

import mrctl
from mrctl import records, structures
from mrctl.dampers import presets

#: Table 5.2 (seed): J1, J2, J3 (cm), J4 (m/s^2), J5, J6 (N).
TABLE_5_2 = {
    ("el-centro", "clipped-backstepping"): (0.55, 0.28, 3.11, 3.40, 0.12, 338.71),
    ("el-centro", "model-backstepping"): (0.48, 0.31, 3.20, 3.06, 0.08, 253.42),
    ("loma-prieta", "clipped-backstepping"): (0.58, 0.34, 3.19, 3.27, 0.12, 288.58),
    ("loma-prieta", "model-backstepping"): (0.48, 0.34, 3.21, 2.34, 0.09, 227.54),
    ("northridge", "clipped-backstepping"): (0.72, 0.38, 4.61, 4.51, 0.12, 286.87),
    ("northridge", "model-backstepping"): (0.75, 0.41, 5.82, 3.29, 0.11, 231.07),
}
RECORDS = ("el-centro", "loma-prieta", "northridge")
CONTROLLERS = ("clipped-backstepping", "model-backstepping")
BASELINES = ("passive-off", "passive-on")


def run(structure, name, rec):
    r = mrctl.simulate(structure, [presets.rd1005()], name, records.bundled(rec).scaled(0.4),
                       s_l=7.25, s_f=60.0, decimate=50)
    J = r.indices
    return (J["J1"], J["J2"], 100 * J["J3"], J["J4"], J["J5"], J["J6"]), r


def main() -> None:
    s = structures.presets.three_story()
    head = f"{'record':12s} {'controller':22s} {'source':6s}" + "".join(
        f"{k:>8s}" for k in ("J1", "J2", "J3 cm", "J4", "J5", "J6 N"))
    print(head)
    print("-" * len(head))
    j6 = {}
    for rec in RECORDS:
        for name in (*BASELINES, *CONTROLLERS):
            ours, r = run(s, name, rec)
            if name == BASELINES[0]:
                unc = r.extra["uncontrolled"]
                print(f"{rec:12s} {'uncontrolled':22s} {'ours':6s}{1.0:8.2f}{1.0:8.2f}"
                      f"{100 * unc['J3']:8.2f}{unc['J4']:8.2f}{0.0:8.2f}{0.0:8.2f}")
            print(f"{rec:12s} {name:22s} {'ours':6s}" + "".join(f"{v:8.2f}" for v in ours))
            if name in CONTROLLERS:
                j6[rec, name] = ours[5]
                seed = TABLE_5_2[rec, name]
                print(f"{'':12s} {'':22s} {'seed':6s}" + "".join(f"{v:8.2f}" for v in seed))
        print()
    less = [rec for rec in RECORDS
            if j6[rec, "model-backstepping"] < j6[rec, "clipped-backstepping"]]
    print("J6, model-based / clipped: " + ", ".join(
        f"{rec} {j6[rec, 'model-backstepping'] / j6[rec, 'clipped-backstepping']:.2f}"
        for rec in RECORDS) + " (seed: 0.75, 0.79, 0.81)")
    if len(less) == len(RECORDS):
        print("Confirmed: the model-based law uses less control effort (J6) than the clipped "
              "law on every record.")
    else:
        print(f"Not confirmed on {sorted(set(RECORDS) - set(less))}: see the README.")


if __name__ == "__main__":
    main()
