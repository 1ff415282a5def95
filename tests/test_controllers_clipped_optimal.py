"""Clipped-optimal and modified clipped-optimal control (Dyke et al. 1996; Yoshida &
Dyke 2004): the Rust loop against the numpy reference design and law on random
measurement sequences, the LQG design's equations, the seed's comparison on the
3-story building (directions), and bad input before the run."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla
from ctl_common import (
    RECORDS,
    RTHT,
    check_direction,
    core_commands,
    first_seconds,
    random_measurements,
)
from reference import ctl_clipped_optimal as ref

import mrctl
from mrctl import controllers, structures
from mrctl.controllers import ClippedOptimal
from mrctl.controllers.lqg import lqg_design, structure_model
from mrctl.dampers import presets
from mrctl.exceptions import ParameterError, SettingError, ShapeError

STRUCTURES = {"three-story": structures.presets.three_story,
              "six-story": structures.presets.six_story}


def ref_design(s, period, **kw):
    return ref.design(np.asarray(s.M), np.asarray(s.C), np.asarray(s.K),
                      np.asarray(s.G_s), np.asarray(s.L_s, float), period, **kw)


@pytest.mark.parametrize("modified", [False, True])
@pytest.mark.parametrize("preset", sorted(STRUCTURES))
def test_commands_match_the_reference(preset, modified):
    s = STRUCTURES[preset]()
    n_d = s.n_dampers
    f_max = [900.0 + 100 * j for j in range(n_d)]
    c = ClippedOptimal(s, period=1e-3, modified=modified, f_max=f_max if modified else None,
                       r=0.5)
    m = random_measurements(s.n_dof, n_d, seed=3 + modified)
    # The measured forces the size of the desired ones, so both branches of the law run.
    m["force"] *= 1e-3 if preset == "six-story" else 1.0
    got = core_commands(c, s, m)
    want = ref.commands(ref_design(s, 1e-3, r=0.5), m, v_max=[5.0] * n_d,
                        law="modified-clipped" if modified else "clipped", f_max=f_max)
    assert np.max(np.abs(got - want)) <= 1e-9
    assert 0.05 < np.mean(got > 0) < 0.95


def test_design_solves_its_equations():
    s = structures.presets.three_story()
    d = lqg_design(s, 1e-3)
    mod = structure_model(s)
    # LQR: A^T P + P A - P B R^-1 B^T P + Q = 0 with K = R^-1 B^T P.
    P = sla.solve_continuous_are(mod.A, mod.B, d.Q, d.R)
    assert np.allclose(d.K, np.linalg.solve(d.R, mod.B.T @ P), rtol=1e-10, atol=0)
    res = mod.A.T @ P + P @ mod.A - P @ mod.B @ np.linalg.solve(d.R, mod.B.T @ P) + d.Q
    assert np.max(np.abs(res)) <= 1e-8 * np.max(np.abs(d.Q))
    # The regulated and estimated loops are stable; the compensator is stable.
    assert np.linalg.eigvals(mod.A - mod.B @ d.K).real.max() < 0
    assert np.abs(np.linalg.eigvals(d.A)).max() < 1
    # Noise-free, the estimator recovers the state of the sampled model.
    Phi = sla.expm(mod.A * 1e-3)
    rng = np.random.default_rng(0)
    z, zbar = rng.normal(size=6) * 1e-2, np.zeros(6)
    f = 0.0
    for _ in range(3000):  # 3 s: the slowest error mode decays with 0.22 s
        acc = mod.C_y @ z + mod.D_y[:, 0] * f
        zhat = zbar + d.L @ (acc - mod.C_y @ zbar - mod.D_y[:, 0] * f)
        err = np.max(np.abs(zhat - z)) / np.max(np.abs(z))
        zbar, z = Phi @ zhat, Phi @ z
    assert err <= 1e-5


@pytest.mark.parametrize("record", RECORDS)
@pytest.mark.parametrize("name", ["clipped-optimal", "modified-clipped-optimal"])
def test_seed_directions_on_the_three_story_building(name, record):
    b, d = structures.presets.three_story(), [presets.rd1005()]
    opts = {"s_f": RTHT["s_f"]} if name.startswith("modified") else {}
    c = controllers.make(name, b, d, v_max=5.0, **opts)
    assert c.name == name and c.requires == ("acc", "force")
    check_direction(c, record)


def test_modified_law_uses_the_capacity_by_default():
    b, d = structures.presets.three_story(), [presets.rd1005()]
    c = controllers.make("modified-clipped-optimal", b, d, v_max=5.0, s_f=60.0)
    want = ref.bouc_wen_capacity(d[0].params, 5.0, s_f=60.0)
    assert c.f_max[0] == pytest.approx(want, rel=1e-12)
    # By name through simulate (S_F = 1 there: f_max in physical units).
    r = mrctl.simulate(b, d, "clipped-optimal", first_seconds("el-centro", 5.0), **RTHT)
    assert r.indices["J1"] < 1


def test_bad_input_raises_before_the_run():
    b, d = structures.presets.three_story(), [presets.rd1005()]
    rec = first_seconds("el-centro", 1.0)
    for kw, err, arg in [({"r": 0.0}, ParameterError, "r"),
                         ({"r": -1.0}, ParameterError, "r"),
                         ({"q_drift": -1.0}, ParameterError, "q_drift"),
                         ({"q_drift": 0.0}, ParameterError, "q_drift"),
                         ({"Q": np.eye(5)}, ShapeError, "Q"),
                         ({"Q": -np.eye(6)}, ParameterError, "Q"),
                         ({"R": np.eye(2)}, ShapeError, "R"),
                         ({"R": [[-1.0]]}, ParameterError, "R"),
                         ({"gamma": 0.0}, ParameterError, "gamma"),
                         ({"period": 0.0}, ParameterError, "period")]:
        with pytest.raises(err) as e:
            ClippedOptimal(b, **kw)
        assert e.value.argument == arg, kw
    with pytest.raises(ParameterError) as e:
        ClippedOptimal(b, modified=True)
    assert e.value.argument == "f_max"
    with pytest.raises(ParameterError) as e:
        ClippedOptimal(b, modified=True, f_max=-1.0)
    assert e.value.argument == "f_max"
    with pytest.raises(ParameterError) as e:  # no capacity for a non-Bouc-Wen model
        controllers.make("modified-clipped-optimal", b, [presets.shear_mode_prototype_gavin()])
    assert e.value.argument == "f_max"
    c = ClippedOptimal(b)
    with pytest.raises(ParameterError):
        mrctl.simulate(b, d, c, rec, v_max=0.0, **RTHT)
    with pytest.raises(SettingError) as e:
        mrctl.simulate(b, d, c, rec, measured=("q", "qd", "force"), **RTHT)
    assert e.value.argument == "measured"
    with pytest.raises(ShapeError):  # designed for one damper, run with two
        mrctl.simulate(structures.presets.six_story(), [presets.six_story_damper()] * 2, c, rec)
