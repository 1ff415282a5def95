"""What mrctl runs for each row of the seed's tables, and how each row is labelled.

Every number the report prints beside the seed's is one of:

- **as the seed**: the seed's controller and data (its printed gains, compensators and
  laws, in the units it states) in mrctl's simulation;
- **reconstruction**: a stated alternative reading that reproduces the seed's pattern
  (docs/seed-readings.md gives the reading; the row says which);
- **not reproducible**: with the reason in one sentence;

and the rows that are not the seed's (the passive baselines, mrctl's own verified LMI
design) say **not in the seed**. A row is never printed under a seed heading with a
number from a different controller.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

__all__ = ["AS_SEED", "RECONSTRUCTION", "NOT_REPRODUCIBLE", "NOT_IN_SEED", "SEED_PRINTED",
           "Reading", "TABLE_5_2", "TABLE_6_1", "TABLE_6_2", "TABLE_7_3", "TABLE_7_1",
           "TABLE_7_2", "BASELINES", "seed_gain_reconstruction"]

SEED_PRINTED = "seed (printed)"
AS_SEED = "as the seed"
RECONSTRUCTION = "reconstruction"
NOT_REPRODUCIBLE = "not reproducible"
NOT_IN_SEED = "not in the seed"

#: RTHT force scale of the 3-story test (4.3.4).
S_F = 60.0


def seed_gain_reconstruction() -> tuple[float, ...]:
    """``-S_F K`` of the seed's 7.31: the gain whose 7.29 demand reproduces Table 7.3's
    J4-J6 (``F = -S_F K y``, no division by S_F, opposite sign; docs/seed-readings.md
    #21), as the applied-force gain of `mrctl.controllers.H2Hinf`."""
    from ..lmi.presets import SEED_K

    return tuple(-S_F * float(k) for k in SEED_K.ravel())


@dataclass(frozen=True)
class Reading:
    """One mrctl row: its label, the controller (and factory options) it runs, and the
    reading in one sentence."""

    label: str
    controller: str
    note: str
    options: dict[str, Any] = field(default_factory=dict)

    @property
    def key(self) -> tuple:
        """Hashable identity of the run (controller and options)."""
        return (self.controller, tuple(sorted(self.options.items())))


def _seed7(law: str) -> list[Reading]:
    name = f"h2hinf-{law}"
    what = "7.29 (Bouc-Wen inversion)" if law == "model" else \
        "the modified clipped law (Yoshida & Dyke 2004; cap f_max, #26)"
    return [
        Reading(AS_SEED, name, f"the seed's gain 7.31 through {what}, SI (#21)",
                {"design": "seed"}),
        Reading(RECONSTRUCTION, name, "sensitivity: F = -S_F K y with the seed's 7.31 (no "
                "division by S_F, opposite sign; #21), not the seed's stated law",
                {"K": seed_gain_reconstruction()}),
        Reading(NOT_IN_SEED, name, "mrctl's verified mixed H2/Hinf design on 7.30 "
                "(`lmi.three_story_design('mixed')`), not the seed's gain",
                {"design": "mixed"}),
    ]


#: Table 5.2 (backstepping, 5.3): seed row label -> mrctl rows.
TABLE_5_2 = {
    "Clipped BS.": [Reading(AS_SEED, "clipped-backstepping", "5.42 with the clipped law 5.48")],
    "Mod. based BS.": [Reading(AS_SEED, "model-backstepping", "5.42 with the Bouc-Wen "
                               "inversion 5.49 (c_0b read c_mrb, #9)")],
}

#: Table 6.2 (QFT, 6.3).
TABLE_6_2 = {
    "Clipped QFT": [Reading(AS_SEED, "qft-clipped", "G1 (6.29), input x_r1 in m, force F_mr "
                            "with the clipped law 5.48")],
    "Model based QFT": [
        Reading(AS_SEED, "qft-model", "G2 (6.37) as printed (input m, K in kN/m), "
                "v = clip((|U_d| - alpha_mra) / alpha_mrb) (#18)"),
        Reading(RECONSTRUCTION, "qft-model", "G2 (6.37) with its input read in cm: the DC "
                "loop gain the design implies (#19)", {"input_unit": "cm"}),
    ],
}

#: Table 6.1 (6-story QFT, 6.2): the seed names no voltage law for its simulations.
TABLE_6_1 = [
    Reading(AS_SEED, "qft-model", "G1 (6.20), G2 (6.21), u_d of 6.9 inverted on |U_d| (#18)"),
    Reading(RECONSTRUCTION, "qft-clipped", "the same compensators with the clipped law on "
            "z_0 |U_d| (the seed names no law for 6.2; #18)"),
]

#: Table 7.3 (mixed H2/Hinf, 7.3).
TABLE_7_3 = {
    "H2/Hinf (Mod. Clipped Opt.)": _seed7("clipped"),
    "H2/Hinf (with MRD dyn.)": _seed7("model"),
}

#: Tables 7.1 and 7.2: column label -> mrctl rows (the uncontrolled building is itself).
TABLE_7_1 = {"Uncontrolled": [Reading(AS_SEED, "uncontrolled", "the building without the "
                                      "damper")], **TABLE_7_3}
TABLE_7_2 = dict(TABLE_7_3)

#: The passive baselines printed beside every controller table.
BASELINES = [Reading(NOT_IN_SEED, "passive-off", "baseline: 0 V"),
             Reading(NOT_IN_SEED, "passive-on", "baseline: 5 V")]
