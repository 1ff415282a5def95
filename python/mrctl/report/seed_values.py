"""The seed's own values, transcribed from its text (Zapateiro 2009), with units.

Tables 5.2, 6.2 and 7.3 give J1, J2, J5 (dimensionless), J3 (cm), J4 (m/s^2) and J6
(N) per record and controller; Table 6.1 gives, for the 6-story building's QFT
controllers (6.20-6.21), J3 (cm), J4 (cm/s^2), J5 and J6 (N) per damper floor;
Table 7.1 the Hinf performance sqrt(||y_c||)/sqrt(||w||) (docs/seed-readings.md #12) and Table
7.2 the H2 cost 7.4. Each controller row names the ``mrctl.controllers`` names that
compute it (the first registered one is used).
"""

from __future__ import annotations

from typing import Any

__all__ = ["RECORDS", "TABLE_3_1", "TABLE_5_2", "TABLE_6_1", "TABLE_6_2", "TABLE_7_1",
           "TABLE_7_2", "TABLE_7_3", "INDEX_UNITS"]

#: Record labels of the seed -> bundled record names (each x 0.4).
RECORDS = {"El Centro": "el-centro", "Loma Prieta": "loma-prieta", "Northridge": "northridge"}

#: Units of J1..J6 in Tables 5.2, 6.2, 7.3.
INDEX_UNITS = {"J1": "", "J2": "", "J3": "cm", "J4": "m/s2", "J5": "", "J6": "N"}

#: Table 3.1: error norms (3.3-3.7) of the chapter-3 fits against the experiment,
#: 4 Hz, 3 V, one cycle (cm, s units).
TABLE_3_1 = {
    "Bingham": {"E_t": 0.4734, "E_x": 0.3052, "E_xdot": 5.6954},
    "Bouc-Wen": {"E_t": 0.0586, "E_x": 0.1205, "E_xdot": 1.1656},
    "Hyperbolic Tangent": {"E_t": 0.0620, "E_x": 0.1166, "E_xdot": 1.1785},
    "Neural Network": {"E_t": 0.0188, "E_x": 0.0508, "E_xdot": 0.2232},
}


def _rows(*rows):
    keys = ("J1", "J2", "J3", "J4", "J5", "J6")
    return {(rec, label): {"names": names, **dict(zip(keys, vals))}
            for rec, label, names, vals in rows}


#: Table 5.2: backstepping controllers (5.3), 3-story RTHT, records x 0.4.
TABLE_5_2 = _rows(
    ("El Centro", "Clipped BS.", ("clipped-backstepping",),
     (0.55, 0.28, 3.11, 3.40, 0.12, 338.71)),
    ("El Centro", "Mod. based BS.", ("model-backstepping", "model-based-backstepping"),
     (0.48, 0.31, 3.20, 3.06, 0.08, 253.42)),
    ("Loma Prieta", "Clipped BS.", ("clipped-backstepping",),
     (0.58, 0.34, 3.19, 3.27, 0.12, 288.58)),
    ("Loma Prieta", "Mod. based BS.", ("model-backstepping", "model-based-backstepping"),
     (0.48, 0.34, 3.21, 2.34, 0.09, 227.54)),
    ("Northridge", "Clipped BS.", ("clipped-backstepping",),
     (0.72, 0.38, 4.61, 4.51, 0.12, 286.87)),
    ("Northridge", "Mod. based BS.", ("model-backstepping", "model-based-backstepping"),
     (0.75, 0.41, 5.82, 3.29, 0.11, 231.07)),
)

#: Table 6.2: QFT controllers (6.3), 3-story RTHT, records x 0.4.
TABLE_6_2 = _rows(
    ("El Centro", "Clipped QFT", ("qft-clipped",), (0.67, 0.40, 3.36, 3.77, 0.12, 259.64)),
    ("El Centro", "Model based QFT", ("qft-model",), (0.62, 0.30, 2.31, 3.92, 0.11, 346.05)),
    ("Loma Prieta", "Clipped QFT", ("qft-clipped",), (0.92, 0.47, 3.38, 5.25, 0.11, 178.04)),
    ("Loma Prieta", "Model based QFT", ("qft-model",), (0.92, 0.41, 3.64, 5.47, 0.11, 283.86)),
    ("Northridge", "Clipped QFT", ("qft-clipped",), (0.73, 0.52, 6.27, 5.94, 0.11, 202.37)),
    ("Northridge", "Model based QFT", ("qft-model",), (0.64, 0.42, 4.76, 5.06, 0.11, 302.42)),
)

#: Table 7.3: mixed H2/Hinf controllers (7.3), 3-story RTHT, records x 0.4.
TABLE_7_3 = _rows(
    ("El Centro", "H2/Hinf (Mod. Clipped Opt.)", ("h2hinf-clipped", "lmi-clipped"),
     (0.53, 0.34, 3.17, 3.08, 0.10, 253.31)),
    ("El Centro", "H2/Hinf (with MRD dyn.)", ("h2hinf-model", "lmi-model"),
     (1.14, 0.38, 2.64, 7.23, 0.12, 361.22)),
    ("Loma Prieta", "H2/Hinf (Mod. Clipped Opt.)", ("h2hinf-clipped", "lmi-clipped"),
     (0.58, 0.27, 3.25, 3.07, 0.11, 227.40)),
    ("Loma Prieta", "H2/Hinf (with MRD dyn.)", ("h2hinf-model", "lmi-model"),
     (0.85, 0.37, 2.21, 5.33, 0.11, 277.50)),
    ("Northridge", "H2/Hinf (Mod. Clipped Opt.)", ("h2hinf-clipped", "lmi-clipped"),
     (0.73, 0.34, 4.95, 5.53, 0.13, 241.30)),
    ("Northridge", "H2/Hinf (with MRD dyn.)", ("h2hinf-model", "lmi-model"),
     (0.85, 0.40, 3.70, 6.87, 0.13, 301.32)),
)

#: Table 6.1: 6-story building, QFT controllers 6.20-6.21 at floors 1 and 2, per record:
#: J1, J2; J3,i (cm); J4,i (cm/s^2); J5,i; J6,i (N), i = damper floor.
TABLE_6_1: dict[str, Any] = {
    # The seed does not say which voltage law ran; both of mrctl.controllers.qft.
    "names": ("qft-model", "qft-clipped"),
    "units": {"J1": "", "J2": "", "J3,1": "cm", "J3,2": "cm", "J4,1": "cm/s2",
              "J4,2": "cm/s2", "J5,1": "", "J5,2": "", "J6,1": "N", "J6,2": "N"},
    "El Centro": {"J1": 0.8185, "J2": 0.4657, "J3,1": 2.1810, "J3,2": 4.1162,
                  "J4,1": 352.6457, "J4,2": 518.1071, "J5,1": 0.0183, "J5,2": 0.0187,
                  "J6,1": 14.8913, "J6,2": 16.0763},
    "Loma Prieta": {"J1": 0.6268, "J2": 0.4131, "J3,1": 2.8493, "J3,2": 5.4729,
                    "J4,1": 427.5446, "J4,2": 658.9434, "J5,1": 0.0185, "J5,2": 0.0191,
                    "J6,1": 14.7541, "J6,2": 15.6517},
    "Northridge": {"J1": 0.8244, "J2": 0.4371, "J3,1": 2.8053, "J3,2": 5.3824,
                   "J4,1": 643.4298, "J4,2": 863.4917, "J5,1": 0.0187, "J5,2": 0.0194,
                   "J6,1": 13.1978, "J6,2": 15.3756},
}

#: Table 7.1: Hinf performance sqrt(||y_c||)/sqrt(||w||) (dimensionless as printed;
#: docs/seed-readings.md #12), gamma = 131. Columns -> controller names ("uncontrolled": no damper).
TABLE_7_1: dict[str, Any] = {
    "columns": {"Uncontrolled": ("uncontrolled",),
                "H2/Hinf (with MRD dyn.)": ("h2hinf-model", "lmi-model"),
                "H2/Hinf (Mod. Clipped Opt.)": ("h2hinf-clipped", "lmi-clipped")},
    "El Centro": (207.15, 120.14, 112.53),
    "Loma Prieta": (188.11, 103.88, 98.41),
    "Northridge": (182.42, 113.08, 110.92),
}

#: Table 7.2: H2 cost 7.4 (S_1 = S_2 = I; x in m, m/s; u in N), bound J_0 = 1.02e9.
TABLE_7_2: dict[str, Any] = {
    "columns": {"H2/Hinf (with MRD dyn.)": ("h2hinf-model", "lmi-model"),
                "H2/Hinf (Mod. Clipped Opt.)": ("h2hinf-clipped", "lmi-clipped")},
    "El Centro": (7.29e8, 4.00e8),
    "Loma Prieta": (4.24e8, 2.68e8),
    "Northridge": (5.43e8, 2.78e8),
}
