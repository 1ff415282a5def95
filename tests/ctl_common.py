"""What the controller tests of issue 4 share (tests/test_ctl_*.py): random measurement
sequences for `_core.controller_samples` (a typed controller bound to a run of the
structure's size), and the seed's comparison on the 3-story RTHT
building as a test of direction (J1, J2 < 1, J3 below the uncontrolled peak, J5
within the damper's capacity)."""

from __future__ import annotations

import numpy as np

from mrctl import _core, records, simulate, structures
from mrctl.dampers import presets

RTHT = dict(s_l=7.25, s_f=60.0)  # 4.3.4
RECORDS = ("el-centro", "loma-prieta", "northridge")
#: Seconds of each record the direction tests run (the strong motion of all three).
T_TEST = 20.0


def random_measurements(n: int, n_d: int, seed: int, k: int = 300) -> dict:
    """Smooth random motion (so observers see realistic velocities) and forces of
    either sign, at 1 ms."""
    rng = np.random.default_rng(seed)
    t = np.arange(k) * 1e-3
    q = np.cumsum(rng.normal(size=(k, n)), axis=0) * 2e-4
    return {"t": t, "q": q, "qd": np.gradient(q, t, axis=0),
            "acc": rng.normal(size=(k, n)), "ag": rng.normal(size=k),
            "vg": rng.normal(size=k) * 0.1, "xg": rng.normal(size=k) * 0.01,
            "force": rng.normal(size=(k, n_d)) * 2e3,
            "force_physical": rng.normal(size=(k, n_d)) * 40.0}


def core_commands(controller, structure, m: dict, *, v_max=5.0, s_l=7.25, s_f=60.0,
                  period=1e-3):
    n, n_d = structure.n_dof, structure.n_dampers
    return _core.controller_samples(
        controller, n=n, n_d=n_d, dt=period, v_max=[v_max] * n_d, s_l=[s_l] * n_d,
        s_f=[s_f] * n_d, d_s=np.asarray(structure.D_s, float),
        l_s=np.asarray(structure.L_s, float).tolist(), **m)


def first_seconds(name: str, T: float = T_TEST):
    rec = records.bundled(name).scaled(0.4)
    k = int(np.searchsorted(rec.t, T, side="right"))
    return np.asarray(rec.t[:k]), np.asarray(rec.acc[:k])


def capacity_index(result, damper, v_max: float, s_l: float, s_f: float, weight: float):
    """The largest J5 the damper can give over the run's own motion: at ``v_max``,
    ``|f| <= S_F [(c_a + c_b V)|x'| + (k_a + k_b V)|x - x0| + (alpha_a + alpha_b V)
    z_ss]`` with the peaks of the first-story drift and velocity over ``S_L`` and
    ``|z| <= z_ss = (kappa / (phi + beta))^(1/n)`` (phi >= beta)."""
    p = damper.params
    assert p["phi"] >= p["beta"]
    x = result.peaks["drift"][0] / s_l
    xd = result.peaks["qd"][0] / s_l
    z = (p["kappa"] / (p["phi"] + p["beta"])) ** (1.0 / p["n"])
    f = ((p["c_a"] + p["c_b"] * v_max) * xd + (p["k_a"] + p["k_b"] * v_max) * (x + abs(p["x0"]))
         + (p["alpha_a"] + p["alpha_b"] * v_max) * z)
    return s_f * f / weight


def check_direction(controller, record: str):
    """Run ``controller`` (object or name) on the first `T_TEST` s of ``record`` x 0.4
    and check the seed's directions; returns the indices."""
    b, d = structures.presets.three_story(), [presets.rd1005()]
    rec = first_seconds(record)
    unc = simulate(b, d, "uncontrolled", rec, **RTHT)
    r = simulate(b, d, controller, rec, measured=getattr(controller, "requires", None),
                 **RTHT)
    J = r.indices
    assert J["J1"] < 1 and J["J2"] < 1, J
    assert J["J3"] < unc.indices["J3"], (J, unc.indices)
    assert 0 < J["J5"] <= capacity_index(r, d[0], 5.0, RTHT["s_l"], RTHT["s_f"], b.weight), J
    return J
